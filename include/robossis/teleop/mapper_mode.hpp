/// @file
/// The two mapping laws of TeleopMapper (teleop/mapper.hpp) and their Python-style names.
#pragma once

#include <cstdint>
#include <string>

#include "robossis/core/check.hpp"

namespace robossis {

enum class MapperMode : std::uint8_t {
  kSo3,    ///< SO(3)-correct increments (default)
  kPaper,  ///< eq. 1-2 on [p; roll, pitch, yaw]
};

[[nodiscard]] inline const char* to_string(MapperMode m) noexcept { return m == MapperMode::kSo3 ? "so3" : "paper"; }

/// "so3" or "paper"; throws InvalidArgument otherwise.
[[nodiscard]] inline MapperMode mapper_mode_from_string(const std::string& s) {
  if (s == "so3") return MapperMode::kSo3;
  if (s == "paper") return MapperMode::kPaper;
  ROBOSSIS_THROW_UNLESS(false, "mapper mode = \"" << s << "\"; expected \"so3\" or \"paper\"");
  return MapperMode::kSo3;
}

}  // namespace robossis
