/// @file
/// CallbackDevice: a robossis::HapticDevice whose hardware side is a struct of C callbacks
/// (robossis_device_callbacks, c_api.h), so a C#, Unreal or Rust frontend implements the device interface
/// without C++. Internal to the C library.
#pragma once

#include "robossis/c_api.h"
#include "robossis/device/haptic_device.hpp"

namespace robossis::c_api_detail {

class CallbackDevice final : public HapticDevice {
 public:
  /// `cb.read` and `cb.write` must be non-null (checked by the C entry point).
  CallbackDevice(const robossis_device_callbacks& cb, const DeviceCapabilities& caps) : cb_(cb), caps_(caps) {}
  ~CallbackDevice() override { close(); }

  [[nodiscard]] DeviceCapabilities capabilities() const override { return caps_; }
  DeviceResult open() override;
  void close() override;
  DeviceResult enable_forces(bool on) override;
  DeviceResult read(DeviceReading& out) noexcept override;
  DeviceResult write(const DeviceCommand& command) noexcept override;
  [[nodiscard]] DeviceState state() const noexcept override { return state_; }
  [[nodiscard]] FaultReason fault_reason() const noexcept override { return fault_; }
  [[nodiscard]] const char* fault_message() const noexcept override { return message_; }

 private:
  /// Enter the fault state; reason and message from the frontend's callbacks (or `fallback`).
  DeviceResult fail(FaultReason fallback, const char* what) noexcept;

  robossis_device_callbacks cb_;
  DeviceCapabilities caps_;
  DeviceState state_ = DeviceState::kClosed;
  FaultReason fault_ = FaultReason::kNone;
  char message_[256] = {};  // fixed storage: faults happen on the haptic-rate path
};

}  // namespace robossis::c_api_detail
