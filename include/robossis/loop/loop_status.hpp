/// @file
/// Status values of the haptic loop: what a tick did (LoopStatus), why a loop fault latched (LoopFault),
/// and what the loop does when the stability guard's bounds do not hold (StabilityAction).
#pragma once

#include <cstdint>
#include <string>

#include "robossis/core/check.hpp"

namespace robossis {

enum class LoopStatus : std::uint8_t {
  kOk,
  kNotStarted,     ///< start() was not called
  kInvalidDt,      ///< dt <= 0, dt > kMaxTickDt or non-finite
  kDeviceError,    ///< read() failed, the device is in fault, or the sample time is not finite
  kStaleData,      ///< the sequence number did not advance (or went backwards)
  kNonFiniteData,  ///< NaN/Inf pose or twist, or a non-rotation
  kIkRefused,      ///< the commanded pose has no valid IK (guard off): last joint targets kept
  kFkFailed,       ///< FK of the driven joints did not converge: last achieved pose kept
  /// StabilityAction::kRefuse and the guard refuses the current motion scale (changed through mapper()):
  /// zero force until the scale is acceptable again (use set_motion_scale() to be refused at the call)
  kStabilityRefused,
  /// A latched loop fault (snapshot.latched_fault): zero force, the robot holds, until reenable()
  kFaultLatched,
  /// A LoopRunner is running this loop: a tick() from anywhere else is refused and changes nothing (the
  /// returned snapshot is not the loop's; read the runner's latest() instead)
  kRunnerActive,
};

[[nodiscard]] inline const char* to_string(LoopStatus s) noexcept {
  switch (s) {
    case LoopStatus::kOk: return "ok";
    case LoopStatus::kNotStarted: return "not started";
    case LoopStatus::kInvalidDt: return "invalid dt";
    case LoopStatus::kDeviceError: return "device error";
    case LoopStatus::kStaleData: return "stale data";
    case LoopStatus::kNonFiniteData: return "non-finite data";
    case LoopStatus::kIkRefused: return "IK refused";
    case LoopStatus::kFkFailed: return "FK failed";
    case LoopStatus::kStabilityRefused: return "stability refused";
    case LoopStatus::kFaultLatched: return "fault latched";
    case LoopStatus::kRunnerActive: return "runner active";
  }
  return "?";
}

/// Why a loop fault latched (HapticSnapshot::latched_fault). The device's own FaultReason at the latch is
/// kept next to it (latched_device_reason). Not FaultReason itself: the loop must tell a device error (a
/// read that failed without a fault state) from a device fault, and stale is the loop's own timeout.
enum class LoopFault : std::uint8_t {
  kNone,
  kStale,         ///< the sequence number did not advance for longer than stale_timeout
  kDeviceError,   ///< read() failed (e.g. not open) without the device reporting a fault
  kDeviceFault,   ///< the device reports DeviceState::kFault (reason in latched_device_reason)
  kDisconnected,  ///< the device reports FaultReason::kDisconnected
};

[[nodiscard]] inline const char* to_string(LoopFault f) noexcept {
  switch (f) {
    case LoopFault::kNone: return "none";
    case LoopFault::kStale: return "stale";
    case LoopFault::kDeviceError: return "device error";
    case LoopFault::kDeviceFault: return "device fault";
    case LoopFault::kDisconnected: return "disconnected";
  }
  return "?";
}

/// What the loop does when the stability guard's bounds do not hold (the result is always in the snapshot).
enum class StabilityAction : std::uint8_t {
  kWarn,    ///< report it (snapshot.stability, counters.stability_warnings); the configured k, c are used
  kClamp,   ///< use the guard's clamped k, c (snapshot.penalty, snapshot.stability_clamped)
  kRefuse,  ///< the constructor, start() and set_motion_scale() throw InvalidArgument naming the values
};

[[nodiscard]] inline const char* to_string(StabilityAction a) noexcept {
  switch (a) {
    case StabilityAction::kWarn: return "warn";
    case StabilityAction::kClamp: return "clamp";
    case StabilityAction::kRefuse: return "refuse";
  }
  return "?";
}

/// "warn", "clamp" or "refuse"; throws InvalidArgument otherwise.
[[nodiscard]] inline StabilityAction stability_action_from_string(const std::string& s) {
  if (s == "warn") return StabilityAction::kWarn;
  if (s == "clamp") return StabilityAction::kClamp;
  ROBOSSIS_THROW_UNLESS(s == "refuse", "stability = '" << s << "'; expected 'warn', 'clamp' or 'refuse'");
  return StabilityAction::kRefuse;
}

}  // namespace robossis
