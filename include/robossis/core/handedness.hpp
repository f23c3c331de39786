/// @file
/// Which hand a device is built for. A property of any hand-held device (its capabilities say it), and of
/// the Sigma.7's grasp kinematics (the sign of an opening gripper angle), so it lives below both.
#pragma once

#include <string>

#include "robossis/core/check.hpp"

namespace robossis {

/// Right- or left-handed device (Force Dimension: DHD_DEVICE_SIGMA7_RIGHT = 104, _LEFT = 105).
enum class Handedness { kRight, kLeft };

[[nodiscard]] inline const char* to_string(Handedness h) noexcept { return h == Handedness::kRight ? "right" : "left"; }

/// "right" or "left"; throws InvalidArgument otherwise.
[[nodiscard]] inline Handedness handedness_from_string(const std::string& s) {
  if (s == "right") return Handedness::kRight;
  ROBOSSIS_THROW_UNLESS(s == "left", "handedness = '" << s << "'; expected 'right' or 'left'");
  return Handedness::kLeft;
}

}  // namespace robossis
