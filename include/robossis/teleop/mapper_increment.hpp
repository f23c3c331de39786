/// @file
/// First pass of a TeleopMapper step: the device's motion since the anchor, expressed in the robot frame
/// {F} (registration R_FD), scaled, with the locked components zeroed. so3 mode takes the rotation as the
/// axis-angle vector log(R R_anchor^T); paper mode as the difference of registered roll-pitch-yaw angles,
/// wrapped to (-pi, pi] (eq. 1). Noexcept, no heap.
#pragma once

#include "robossis/core/rotation.hpp"
#include "robossis/core/types.hpp"
#include "robossis/teleop/device_anchor.hpp"
#include "robossis/core/euler.hpp"
#include "robossis/teleop/finite_entries.hpp"
#include "robossis/teleop/mapper_settings.hpp"

namespace robossis {

struct MapperIncrement {
  Vector3d linear = Vector3d::Zero();      ///< [m] in {F}
  Vector3d angular = Vector3d::Zero();     ///< so3: axis-angle [rad] in {F}; paper: rpy increment [rad]
  Vector3d device_rpy = Vector3d::Zero();  ///< paper mode: registered rpy of this sample (the next anchor's)

  /// False for finite poses whose scaled increment overflows.
  [[nodiscard]] bool finite() const noexcept { return all_entries_finite(linear) && all_entries_finite(angular); }
};

/// The increment from `anchor` to the device pose (p, R) under `settings`.
[[nodiscard]] inline MapperIncrement device_increment(const MapperSettings& settings, const DeviceAnchor& anchor,
                                                      const Vector3d& p, const Matrix3d& R) noexcept {
  MapperIncrement inc;
  inc.linear = settings.scale * (settings.R_FD * (p - anchor.position));
  if (settings.mode == MapperMode::kSo3) {
    inc.angular = settings.rotation_scale * (settings.R_FD * so3_log(Matrix3d(R * anchor.rotation.transpose())));
  } else {
    inc.device_rpy = rpy_from_rotation(Matrix3d(settings.R_FD * R * settings.R_FD.transpose()));
    for (int i = 0; i < 3; ++i)
      inc.angular[i] = settings.rotation_scale * wrap_to_pi(inc.device_rpy[i] - anchor.rpy[i]);
  }
  apply_locks(settings.locks, inc.linear, inc.angular);
  return inc;
}

}  // namespace robossis
