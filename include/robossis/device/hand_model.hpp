/// @file
/// The surgeon's hand holding the handle: a mass-spring-damper pulled toward the scripted hand pose, on
/// which the device's rendered force and torque act, so the motion yields to the rendered force as a
/// real hand does (translation: m a = k (p_t - p) + b (v_t - v) + f; rotation about the handle centre:
/// I dw/dt = k_r log(R_t R^T) + b_r (w_t - w) + tau, all in {D}). Semi-implicit Euler in substeps of at most
/// max_substep. Defaults are assumptions for a relaxed grip (about 300 N/m, damping ratio ~0.8). Noexcept, no heap.
#pragma once

#include <algorithm>
#include <cmath>

#include "robossis/core/check.hpp"
#include "robossis/core/pose.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/spatial.hpp"

namespace robossis {

/// Default rotational inertia of hand and handle about the handle centre [kg*m^2] (an assumption for a
/// relaxed grip, docs/teleoperation.md).
inline constexpr double kDefaultHandInertia = 1e-3;  // structure: not-a-tolerance (physical default, kg m^2)
/// Default longest integration substep of step_hand [s]: omega_n h is about 0.03 (translation) and 0.045
/// (rotation) at the default parameters, well inside the stable range of semi-implicit Euler.
inline constexpr double kDefaultHandMaxSubstep = 1e-3;  // structure: not-a-tolerance (time step default, s)
/// Most substeps of one step_hand call: bounds its cost when dt is long against max_substep.
inline constexpr int kHandMaxSubsteps = 1000;

struct HandModelParameters {
  double mass = 0.3;                            ///< hand + handle effective mass [kg]
  double stiffness = 300.0;                     ///< grip stiffness toward the intended position [N/m]
  double damping = 15.0;                        ///< [N*s/m]
  double inertia = kDefaultHandInertia;         ///< [kg*m^2]
  double angular_stiffness = 2.0;               ///< [N*m/rad]
  double angular_damping = 0.07;                ///< [N*m*s/rad]
  double max_substep = kDefaultHandMaxSubstep;  ///< [s]

  /// Throws InvalidArgument naming the value unless all are finite, mass/inertia/stiffness/substep > 0, damping >= 0.
  void validate() const {
    ROBOSSIS_THROW_UNLESS(std::isfinite(mass) && mass > 0, "hand mass = " << mass << " kg; expected > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(inertia) && inertia > 0,
                          "hand inertia = " << inertia << " kg m^2; expected > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(stiffness) && stiffness > 0,
                          "hand stiffness = " << stiffness << " N/m; expected > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(angular_stiffness) && angular_stiffness > 0,
                          "hand angular_stiffness = " << angular_stiffness << " N m/rad; expected > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(damping) && damping >= 0,
                          "hand damping = " << damping << " N s/m; expected >= 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(angular_damping) && angular_damping >= 0,
                          "hand angular_damping = " << angular_damping << " N m s/rad; expected >= 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(max_substep) && max_substep > 0,
                          "hand max_substep = " << max_substep << " s; expected > 0");
  }
};

/// Handle state: pose X_DH and twist V_D.
struct HandState {
  Pose X_DH;
  Twist V_D;
};

/// Advance `s` by dt toward the intended pose `target` (moving with `target_twist`) under the rendered
/// force/torque on the handle (in {D}).
inline void step_hand(const HandModelParameters& p, const Pose& target, const Twist& target_twist,
                      const Vector3d& force_D, const Vector3d& torque_D, double dt, HandState& s) noexcept {
  if (!(dt > 0.0) || !std::isfinite(dt)) return;
  const int n = std::clamp(static_cast<int>(std::ceil(dt / p.max_substep)), 1, kHandMaxSubsteps);
  const double h = dt / n;
  for (int k = 0; k < n; ++k) {
    const Vector3d f =
        p.stiffness * (target.position - s.X_DH.position) + p.damping * (target_twist.linear - s.V_D.linear) + force_D;
    s.V_D.linear += (h / p.mass) * f;
    s.X_DH.position += h * s.V_D.linear;
    const Vector3d e = so3_log(Matrix3d(target.rotation * s.X_DH.rotation.transpose()));
    const Vector3d tau =
        p.angular_stiffness * e + p.angular_damping * (target_twist.angular - s.V_D.angular) + torque_D;
    s.V_D.angular += (h / p.inertia) * tau;
    s.X_DH.rotation = so3_exp(Vector3d(h * s.V_D.angular)) * s.X_DH.rotation;
  }
}

}  // namespace robossis
