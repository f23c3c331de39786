/// @file
/// sigma.7 grasp (7th DoF): gripper angle <-> gap and handedness. Implements docs/sigma7_kinematics.md §3, §8
/// (gripper angle positive on right-hand devices, negative on left-hand ones, growing in magnitude as the
/// gripper opens; dhdGetGripperAngleRad / dhdGetGripperGap, §9).
///
/// Model (assumed): the finger tip turns about the grasp axis at radius L_g; the gap is the chord between the
/// closed (angle 0) and the current tip position, gap = 2 L_g sin(h q / 2), h = +1 right, −1 left. The default
/// L_g = 0.048 m makes the 30° CHAI3D maximum angle give the ~25 mm datasheet grasp (docs/sigma7_kinematics.md §8).
/// Noexcept, no heap.
#pragma once

#include <algorithm>
#include <cmath>

#include "robossis/core/check.hpp"
#include "robossis/core/handedness.hpp"
#include "robossis/core/types.hpp"
#include "robossis/core/non_deduced.hpp"
#include "robossis/core/units.hpp"

namespace robossis {

/// +1 for right-hand devices, −1 for left-hand ones: the sign of an opening gripper angle.
template <class S>
[[nodiscard]] constexpr S gripper_sign(Handedness h) noexcept {
  return h == Handedness::kRight ? S(1) : S(-1);
}

/// Default largest |gripper angle|, 30 deg ([CHAI3D] in docs/references.md) [rad].
inline constexpr double kDefaultGraspMaxOpening = 30.0 * kDegree;

template <class S>
struct GraspGeometryT {
  S finger_radius = S(0.048);                  ///< L_g [m], grasp axis to finger tip (assumption)
  S max_opening = S(kDefaultGraspMaxOpening);  ///< largest |angle| [rad]

  /// Throws InvalidArgument unless L_g > 0 and 0 < max_opening < π.
  void validate() const {
    ROBOSSIS_THROW_UNLESS(std::isfinite(finger_radius) && finger_radius > S(0),
                          "grasp finger radius L_g = " << finger_radius << " m; expected finite and > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(max_opening) && max_opening > S(0) && max_opening < S(kPi),
                          "grasp max opening = " << max_opening << " rad; expected in (0, pi)");
  }
};

using GraspGeometry = GraspGeometryT<double>;

/// Gap [m] for a signed gripper angle [rad]. Negative when the angle has the wrong sign for the hand.
template <class S>
[[nodiscard]] S grasp_gap(const GraspGeometryT<S>& g, Handedness h, NonDeduced<S> angle) noexcept {
  return S(2) * g.finger_radius * std::sin(gripper_sign<S>(h) * angle / S(2));
}

/// Signed gripper angle [rad] for a gap [m]; the gap is clamped to [−2 L_g, 2 L_g] so the result is finite.
template <class S>
[[nodiscard]] S grasp_angle(const GraspGeometryT<S>& g, Handedness h, NonDeduced<S> gap) noexcept {
  const S u = std::clamp(gap / (S(2) * g.finger_radius), S(-1), S(1));
  return gripper_sign<S>(h) * S(2) * std::asin(u);
}

/// d(gap)/d(angle) [m/rad]: maps a gripper force [N] to a gripper joint torque, τ_g = (d gap / d q) f_g.
template <class S>
[[nodiscard]] S grasp_gap_derivative(const GraspGeometryT<S>& g, Handedness h, NonDeduced<S> angle) noexcept {
  return gripper_sign<S>(h) * g.finger_radius * std::cos(gripper_sign<S>(h) * angle / S(2));
}

}  // namespace robossis
