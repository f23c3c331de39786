/// @file
/// What one TeleopMapper step did with the device sample (teleop/mapper.hpp).
#pragma once

#include <cstdint>

namespace robossis {

enum class MapperStatus : std::uint8_t {
  kOk,             ///< the target followed the (possibly capped) increment
  kClutched,       ///< clutch engaged: target held, anchor follows the device
  kNotReset,       ///< reset() was never called: nothing to map from
  kInvalidDt,      ///< dt <= 0 or non-finite: step refused, target held
  kInvalidInput,   ///< device pose (or twist) non-finite or not a rotation, or a target that overflows: refused, held
  kGuardHeld,      ///< the target was unreachable (IK): the last reachable target is held
  kGuardBoundary,  ///< the target was unreachable: moved to the reachable boundary along the increment
  kJumpRejected,   ///< the device moved faster than the jump threshold (a tracking jump): re-anchored, held
};

[[nodiscard]] inline const char* to_string(MapperStatus s) noexcept {
  switch (s) {
    case MapperStatus::kOk: return "ok";
    case MapperStatus::kClutched: return "clutched";
    case MapperStatus::kNotReset: return "not reset";
    case MapperStatus::kInvalidDt: return "invalid dt";
    case MapperStatus::kInvalidInput: return "invalid device input";
    case MapperStatus::kGuardHeld: return "unreachable: held";
    case MapperStatus::kGuardBoundary: return "unreachable: boundary";
    case MapperStatus::kJumpRejected: return "device jump rejected";
  }
  return "?";
}

}  // namespace robossis
