/// @file
/// A set of muscle-tendon units spanning the fracture, and the wrench they put on the distal fragment.
/// Built at load time (it allocates); `muscle_wrench` reads it without allocating or throwing, once per tick.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "robossis/core/check.hpp"
#include "robossis/tissue/muscle_path.hpp"
#include "robossis/tissue/muscle_tendon.hpp"

namespace robossis {

/// One unit: its architecture, its path and where its numbers come from.
struct Muscle {
  MuscleParameters parameters;
  std::vector<PathPoint> path;  ///< at least two points, on both fragments
  std::string source;           ///< the published model or paper the parameters are taken from
};

/// The muscles, their curve constants and the resting activation.
struct MuscleSet {
  MuscleCurveParameters curves;
  std::vector<Muscle> muscles;
  /// Activation of every unit when none is given per unit. 0 by default: under general anaesthesia with
  /// relaxation the fibres are passive, so the load is passive stretch (docs/muscles.md).
  double resting_activation = 0.0;

  /// Throws InvalidArgument naming the muscle and the field: curve constants, parameters, a path of at
  /// least two finite points with at least one on each fragment (a unit that does not span the fracture
  /// cannot load it), unique names, resting activation in [0, 1].
  void validate() const {
    curves.validate("muscle set curves");
    ROBOSSIS_THROW_UNLESS(valid_activation(resting_activation),
                          "muscle set: resting_activation = " << resting_activation << "; expected a value in [0, 1]");
    for (std::size_t i = 0; i < muscles.size(); ++i) {
      const Muscle& m = muscles[i];
      m.parameters.validate();
      const std::string& name = m.parameters.name;
      for (std::size_t j = 0; j < i; ++j) {
        ROBOSSIS_THROW_UNLESS(muscles[j].parameters.name != name,
                              "muscle '" << name << "': the name appears twice; expected unique names");
      }
      ROBOSSIS_THROW_UNLESS(m.path.size() >= 2,
                            "muscle '" << name << "': path has " << m.path.size() << " points; expected at least 2");
      bool proximal = false, distal = false;
      for (std::size_t k = 0; k < m.path.size(); ++k) {
        ROBOSSIS_THROW_UNLESS(m.path[k].position.allFinite(), "muscle '" << name << "': path point " << k << " = ["
                                                                         << m.path[k].position.transpose()
                                                                         << "] is not finite; expected metres");
        (m.path[k].body == MuscleBody::kProximal ? proximal : distal) = true;
      }
      ROBOSSIS_THROW_UNLESS(proximal && distal, "muscle '" << name << "': every path point is on the "
                                                           << (proximal ? "proximal" : "distal")
                                                           << " fragment; expected points on both (the unit must "
                                                              "span the fracture to load it)");
    }
  }

  /// Index of the muscle named `name`, or size() if there is none.
  [[nodiscard]] std::size_t find(const std::string& name) const noexcept {
    for (std::size_t i = 0; i < muscles.size(); ++i) {
      if (muscles[i].parameters.name == name) return i;
    }
    return muscles.size();
  }
};

/// The muscles' wrench on the distal fragment for one pose and twist.
struct MuscleWrenchResult {
  Wrench wrench_F;  ///< on the distal fragment, in {F}, torque about the origin of {M}
  /// kInvalidInput if any unit's input was invalid (its force is 0), else kOverstretched if any unit was.
  MuscleStatus status = MuscleStatus::kOk;
  std::size_t slack_count = 0;          ///< units shorter than their tendon slack length
  std::size_t overstretched_count = 0;  ///< units beyond kMaxNormalizedFiberLength
  double peak_tension = 0.0;            ///< the largest unit tension [N]
};

/// Sums every unit's rigid-tendon tension along its path into the wrench on the distal fragment at X_FM
/// moving with V_FM ([velocity of the origin of {M}; angular velocity], in {F}). `activations` gives one
/// value per unit, or is null for the set's resting activation. `states` (null, or one per unit) receives
/// each unit's state. A non-finite pose or twist gives kInvalidInput and a zero wrench.
[[nodiscard]] inline MuscleWrenchResult muscle_wrench(const MuscleSet& set, const Pose& X_FM, const Twist& V_FM,
                                                      const double* activations = nullptr,
                                                      MuscleTendonState* states = nullptr) noexcept {
  MuscleWrenchResult out;
  if (!X_FM.is_finite() || !V_FM.is_finite()) {
    out.status = MuscleStatus::kInvalidInput;
    return out;
  }
  for (std::size_t i = 0; i < set.muscles.size(); ++i) {
    const Muscle& m = set.muscles[i];
    const PathLength L = path_length(m.path.data(), m.path.size(), X_FM, V_FM);
    const double a = activations != nullptr ? activations[i] : set.resting_activation;
    const MuscleTendonState s = rigid_tendon_state(m.parameters, set.curves, L.length, L.velocity, a);
    if (states != nullptr) states[i] = s;
    if (s.status == MuscleStatus::kInvalidInput) {
      out.status = MuscleStatus::kInvalidInput;
      continue;
    }
    if (s.status == MuscleStatus::kSlack) ++out.slack_count;
    if (s.status == MuscleStatus::kOverstretched) {
      ++out.overstretched_count;
      if (out.status == MuscleStatus::kOk) out.status = MuscleStatus::kOverstretched;
    }
    if (s.tendon_force > out.peak_tension) out.peak_tension = s.tendon_force;
    if (s.tendon_force > 0.0) add_path_wrench(m.path.data(), m.path.size(), X_FM, s.tendon_force, out.wrench_F);
  }
  return out;
}

/// The set with each unit's optimal fibre length and tendon slack length scaled by L(X_adapted) /
/// L(X_anatomical), so that at X_adapted every unit sits where it sat at the anatomical pose. Models a
/// fracture left displaced long enough for the muscles to shorten to it (the rest lengths the reduction
/// force is most sensitive to; docs/muscles.md). Throws InvalidArgument for a non-finite pose or a path
/// that has zero length at either pose.
[[nodiscard]] inline MuscleSet adapted_to_pose(const MuscleSet& set, const Pose& X_FM_anatomical,
                                               const Pose& X_FM_adapted) {
  ROBOSSIS_THROW_UNLESS(X_FM_anatomical.is_finite() && X_FM_adapted.is_finite(),
                        "adapted_to_pose: a pose is not finite; expected finite poses of {M} in {F}");
  MuscleSet out = set;
  const Twist still;
  for (Muscle& m : out.muscles) {
    const double l_anatomical = path_length(m.path.data(), m.path.size(), X_FM_anatomical, still).length;
    const double l_adapted = path_length(m.path.data(), m.path.size(), X_FM_adapted, still).length;
    ROBOSSIS_THROW_UNLESS(l_anatomical > 0.0 && l_adapted > 0.0, "adapted_to_pose: muscle '"
                                                                     << m.parameters.name << "' has path length "
                                                                     << l_anatomical << " m (anatomical) and "
                                                                     << l_adapted << " m (adapted); expected both > 0");
    const double scale = l_adapted / l_anatomical;
    m.parameters.optimal_fiber_length *= scale;
    m.parameters.tendon_slack_length *= scale;
  }
  return out;
}

}  // namespace robossis
