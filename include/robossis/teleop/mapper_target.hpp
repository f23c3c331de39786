/// @file
/// The robot target X_FM of TeleopMapper and the target a fraction of an increment away from it (the
/// third pass of a step; the workspace guard bisects on that fraction). so3 mode applies the rotation
/// increment on the left, R <- exp(sigma phi) R, re-orthonormalised so that rounding does not accumulate;
/// paper mode integrates the roll-pitch-yaw angles (eq. 1). Noexcept, no heap.
#pragma once

#include <Eigen/Geometry>

#include "robossis/core/rotation.hpp"
#include "robossis/core/types.hpp"
#include "robossis/core/euler.hpp"
#include "robossis/teleop/finite_entries.hpp"
#include "robossis/teleop/mapper_increment.hpp"
#include "robossis/teleop/mapper_mode.hpp"

namespace robossis {

struct MapperTarget {
  Vector3d position = Vector3d::Zero();      ///< P of {M} in {F} [m]
  Matrix3d rotation = Matrix3d::Identity();  ///< R_FM
  Vector3d rpy = Vector3d::Zero();           ///< paper mode: the integrated roll-pitch-yaw of R_FM

  /// False for finite increments whose sum with the target overflows.
  [[nodiscard]] bool finite() const noexcept {
    return all_entries_finite(position) && all_entries_finite(rotation) && all_entries_finite(rpy);
  }
};

/// The nearest rotation to an almost-orthonormal R (through the unit quaternion).
[[nodiscard]] inline Matrix3d orthonormalized(const Matrix3d& R) noexcept {
  return Eigen::Quaterniond(R).normalized().toRotationMatrix();
}

/// The target for the fraction sigma of `inc` from `from` (so3 mode keeps from.rpy).
[[nodiscard]] inline MapperTarget target_along(const MapperTarget& from, MapperMode mode, double sigma,
                                               const MapperIncrement& inc) noexcept {
  MapperTarget to;
  to.position = from.position + sigma * inc.linear;
  if (mode == MapperMode::kSo3) {
    to.rotation = orthonormalized(so3_exp(Vector3d(sigma * inc.angular)) * from.rotation);
    to.rpy = from.rpy;
  } else {
    to.rpy = from.rpy + sigma * inc.angular;
    to.rotation = rotation_from_rpy(to.rpy);
  }
  return to;
}

}  // namespace robossis
