/// @file
/// The device pose TeleopMapper measures the next increment from. Re-anchoring (a clutch, a tracking jump,
/// a fault, a new registration) moves it to where the device is without moving the robot, which is what
/// makes a clutch release or a recovery jump-free. Noexcept, no heap.
#pragma once

#include "robossis/core/types.hpp"
#include "robossis/core/euler.hpp"

namespace robossis {

struct DeviceAnchor {
  Vector3d position = Vector3d::Zero();      ///< device position [m] in {D}
  Matrix3d rotation = Matrix3d::Identity();  ///< device rotation in {D}
  Vector3d rpy = Vector3d::Zero();           ///< roll-pitch-yaw of the registered rotation R_FD R R_FD^T (paper mode)

  /// Anchor at the device pose (p, R) under the registration R_FD. Ignored for non-finite input.
  void move_to(const Vector3d& p, const Matrix3d& R, const Matrix3d& R_FD) noexcept {
    if (!p.allFinite() || !R.allFinite()) return;
    position = p;
    rotation = R;
    rpy = rpy_from_rotation(Matrix3d(R_FD * R * R_FD.transpose()));
  }
};

}  // namespace robossis
