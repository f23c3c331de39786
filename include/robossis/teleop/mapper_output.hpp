/// @file
/// The result of one TeleopMapper step (teleop/mapper.hpp): the target, the increment that was applied
/// and what capped or refused it.
#pragma once

#include "robossis/core/types.hpp"
#include "robossis/robot/ik.hpp"
#include "robossis/teleop/mapper_status.hpp"

namespace robossis {

/// Result of one mapper step.
struct MapperOutput {
  Vector3d robot_position = Vector3d::Zero();      ///< target P of {M} in {F} [m]
  Matrix3d robot_rotation = Matrix3d::Identity();  ///< target R_FM
  Vector3d linear_increment = Vector3d::Zero();    ///< applied increment [m], in {F}
  Vector3d angular_increment = Vector3d::Zero();   ///< so3: applied axis-angle [rad] in {F}; paper: rpy increment
  double linear_scale = 1.0;                       ///< S_v of eq. 2 (1 when below the cap)
  double angular_scale = 1.0;                      ///< S_w of eq. 2
  bool linear_capped = false;                      ///< S_v < 1
  bool angular_capped = false;                     ///< S_w < 1
  double guard_fraction = 1.0;        ///< fraction of the increment the guard let through (1 when not triggered)
  IkStatus guard_ik = IkStatus::kOk;  ///< IK status of the refused target when the guard triggered
  MapperStatus status = MapperStatus::kNotReset;

  [[nodiscard]] bool ok() const noexcept { return status == MapperStatus::kOk; }
  [[nodiscard]] bool refused() const noexcept {
    return status == MapperStatus::kNotReset || status == MapperStatus::kInvalidDt ||
           status == MapperStatus::kInvalidInput;
  }
  [[nodiscard]] bool guarded() const noexcept {
    return status == MapperStatus::kGuardHeld || status == MapperStatus::kGuardBoundary;
  }
};

}  // namespace robossis
