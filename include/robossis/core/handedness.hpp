/// @file
/// Which hand a device is built for. A property of any hand-held device (its capabilities say it), and of
/// the Sigma.7's grasp kinematics (the sign of an opening gripper angle), so it lives below both.
#pragma once

namespace robossis {

/// Right- or left-handed device (Force Dimension: DHD_DEVICE_SIGMA7_RIGHT = 104, _LEFT = 105).
enum class Handedness { kRight, kLeft };

[[nodiscard]] inline const char* to_string(Handedness h) noexcept {
  return h == Handedness::kRight ? "right" : "left";
}

}  // namespace robossis
