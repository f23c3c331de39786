/// @file
/// Stage 1 of the haptic loop: the sample gate. Reads the device once per tick and decides whether the
/// loop may act on the sample: a read that fails or reports a fault (a device error), a non-finite sample
/// time (a device error too: nothing it reports can be timed), a sequence number that did not advance or
/// went backwards (stale), or a non-finite pose, twist or non-rotation. A rejected sample means zero force
/// and a holding robot for that tick; the first accepted one after it is flagged as a recovery (the
/// mapper re-anchors there, the force rises again).
/// Latch: a device error or fault (latch_device_faults), or a sequence number frozen for longer than
/// stale_timeout, latches a loop fault that only reset() clears (HapticLoop::reenable, start); while
/// latched every sample is rejected but the sequence number is still followed, so that a re-enable can
/// tell a fresh sample. Noexcept, no heap.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "robossis/core/rotation.hpp"
#include "robossis/device/haptic_device.hpp"
#include "robossis/loop/haptic_loop_config.hpp"
#include "robossis/loop/haptic_snapshot.hpp"
#include "robossis/loop/loop_status.hpp"
#include "robossis/teleop/mapper_input.hpp"

namespace robossis {

/// A sample the loop can use: finite time, and a pose and twist the mapper accepts (finite, a rotation), so
/// that the motion stage need not check an accepted sample again.
[[nodiscard]] inline bool is_valid_sample(const DeviceReading& r) noexcept {
  return std::isfinite(r.time) && is_valid_mapper_input(r.X_DH.position, r.X_DH.rotation, &r.V_D);
}

class SampleGate {
 public:
  explicit SampleGate(const HapticLoopConfig& config) noexcept
      : stale_timeout_(config.stale_timeout), latch_device_faults_(config.latch_device_faults) {}

  /// Start over from `first`, a valid sample just read (result `read_result`): nothing latched, nothing
  /// stale, the next sample must be newer than this one.
  void reset(const DeviceReading& first, DeviceResult read_result, SampleGateResult& out) noexcept {
    last_sequence_ = first.sequence;
    last_time_ = first.time;
    stale_time_ = 0.0;
    latched_ = false;
    latched_fault_ = LoopFault::kNone;
    latched_reason_ = FaultReason::kNone;
    last_rejected_ = false;
    out.reading = first;
    out.read_result = read_result;
    out.stale_time = 0.0;
    out.fault_latched = false;
    out.latched_fault = LoopFault::kNone;
    out.latched_device_reason = FaultReason::kNone;
    out.fault_latched_now = false;
    out.sample_status = LoopStatus::kOk;
    out.sample_accepted = false;
    out.sample_recovered = false;
  }

  /// Read one sample and judge it; dt [s] is the loop's period (the stale timer).
  const SampleGateResult& tick(HapticDevice& device, double dt, SampleGateResult& out) noexcept {
    DeviceReading r;
    out.read_result = device.read(r);
    const bool answered = out.read_result == DeviceResult::kOk && r.state != DeviceState::kFault;
    // Summed per tick (not a difference of loop times) so that its rounding does not grow with the session.
    stale_time_ = answered && r.sequence > last_sequence_ ? 0.0 : stale_time_ + dt;
    out.stale_time = stale_time_;
    const bool was_latched = latched_;
    LoopStatus problem = LoopStatus::kOk;
    if (latched_) {
      if (answered) last_sequence_ = std::max(last_sequence_, r.sequence);
    } else {
      problem = judge(device, r, answered, out.read_result);
    }
    const bool accepted = !latched_ && problem == LoopStatus::kOk;
    out.reading = r;
    out.sample_status = problem;
    out.fault_latched = latched_;
    out.latched_fault = latched_fault_;
    out.latched_device_reason = latched_reason_;
    out.fault_latched_now = latched_ && !was_latched;
    out.sample_accepted = accepted;
    out.sample_recovered = accepted && last_rejected_;
    last_rejected_ = !accepted;
    if (accepted) {
      out.device_dt = r.time - last_time_;
      last_sequence_ = r.sequence;
      last_time_ = r.time;
    }
    return out;
  }

  /// The device time of the last sample that had one: a zero command expires at once, never at NaN.
  [[nodiscard]] double latest_finite_time(const SampleGateResult& last) const noexcept {
    return std::isfinite(last.reading.time) ? last.reading.time : last_time_;
  }
  [[nodiscard]] bool latched() const noexcept { return latched_; }
  [[nodiscard]] LoopFault latched_fault() const noexcept { return latched_fault_; }
  [[nodiscard]] std::uint64_t last_sequence() const noexcept { return last_sequence_; }

 private:
  // The checks of an unlatched loop, in order; may latch. Returns the sample's problem (kOk: none).
  LoopStatus judge(const HapticDevice& device, const DeviceReading& r, bool answered,
                   DeviceResult read_result) noexcept {
    if (!answered) {
      if (latch_device_faults_) {
        const FaultReason why = r.fault != FaultReason::kNone ? r.fault : device.fault_reason();
        const bool fault = read_result == DeviceResult::kFault || r.state == DeviceState::kFault;
        latch(why == FaultReason::kDisconnected ? LoopFault::kDisconnected
              : fault                           ? LoopFault::kDeviceFault
                                                : LoopFault::kDeviceError,
              why);
      }
      return LoopStatus::kDeviceError;
    }
    if (!std::isfinite(r.time)) {
      // The device clock is not a number: nothing it reports can be timed (mapper dt, command expiry), so
      // it is a device fault, not bad data of one sample.
      last_sequence_ = std::max(last_sequence_, r.sequence);
      if (latch_device_faults_) latch(LoopFault::kDeviceFault, FaultReason::kNonFiniteData);
      return LoopStatus::kDeviceError;
    }
    if (r.sequence <= last_sequence_) {
      // Not advanced, or gone backwards (an old sample replayed, or a device that restarted its counter:
      // start() again): no fresh data either way. 1 ns of slack: a timeout of a whole number of periods
      // latches on the first tick past it, not one early from the rounding of the sum.
      if (stale_time_ > stale_timeout_ + kStaleTimeSlack) latch(LoopFault::kStale, FaultReason::kStaleData);
      return LoopStatus::kStaleData;
    }
    if (!is_valid_sample(r)) {
      last_sequence_ = r.sequence;  // it did advance: a freeze right after is stale, not a new sample
      return LoopStatus::kNonFiniteData;
    }
    return LoopStatus::kOk;
  }
  void latch(LoopFault why, FaultReason device_reason) noexcept {
    latched_ = true;
    latched_fault_ = why;
    latched_reason_ = device_reason;
  }

  double stale_timeout_;
  bool latch_device_faults_;
  std::uint64_t last_sequence_ = 0;
  double last_time_ = 0.0;   // device time of the last accepted sample
  double stale_time_ = 0.0;  // [s] loop time since the sequence number last advanced
  bool latched_ = false;
  LoopFault latched_fault_ = LoopFault::kNone;
  FaultReason latched_reason_ = FaultReason::kNone;
  bool last_rejected_ = false;  // the last sample was rejected: the next accepted one is a recovery
};

}  // namespace robossis
