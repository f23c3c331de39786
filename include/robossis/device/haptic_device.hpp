/// @file
/// The one device interface every frontend implements (a simulated Sigma.7, a real one through the Force
/// Dimension SDK, a Python class, a C plugin, a game engine's input): open/close, force enable, a
/// timestamped state snapshot, a force command with an expiry, capabilities, and a state with a fault
/// reason. Modelled on CHAI3D's cGenericHapticDevice and the DHD SDK ([CHAI3D], [FDSDK]), with explicit
/// sequence numbers, expiries and fault reasons that those lack.
///
/// Device frame {D}: right-handed, SI units, origin at the workspace centre, x toward the operator, y to
/// the operator's right, z up (Force Dimension convention, docs/sigma7_kinematics.md §3). The handle frame {H} sits at
/// the wrist-axes intersection and equals {D}'s orientation when every wrist joint is zero.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "robossis/core/check.hpp"
#include "robossis/core/handedness.hpp"
#include "robossis/core/pose.hpp"
#include "robossis/core/spatial.hpp"
#include "robossis/core/types.hpp"

namespace robossis {

enum class DeviceState : std::uint8_t {
  kClosed,    ///< not opened (or closed)
  kDisabled,  ///< open, forces off: commands are ignored (zero force)
  kEnabled,   ///< open, forces on
  kFault,     ///< a fault happened; forces are off until close/open or an explicit re-enable
};

enum class FaultReason : std::uint8_t {
  kNone,
  kDisconnected,    ///< the device (or its link) went away
  kStaleData,       ///< the sequence number stopped advancing
  kNonFiniteData,   ///< NaN/Inf in the device's data or in a command
  kCommandExpired,  ///< a command outlived its expiry; the output went to zero
  kSdkError,        ///< the vendor SDK reported an error (see fault_message())
  kWatchdog,        ///< the device's own watchdog fired
  kTiming,          ///< the loop missed its deadline beyond tolerance
  kOther,
};

[[nodiscard]] inline const char* to_string(DeviceState s) noexcept {
  switch (s) {
    case DeviceState::kClosed: return "closed";
    case DeviceState::kDisabled: return "disabled";
    case DeviceState::kEnabled: return "enabled";
    case DeviceState::kFault: return "fault";
  }
  return "?";
}

[[nodiscard]] inline const char* to_string(FaultReason r) noexcept {
  switch (r) {
    case FaultReason::kNone: return "none";
    case FaultReason::kDisconnected: return "disconnected";
    case FaultReason::kStaleData: return "stale data";
    case FaultReason::kNonFiniteData: return "non-finite data";
    case FaultReason::kCommandExpired: return "command expired";
    case FaultReason::kSdkError: return "SDK error";
    case FaultReason::kWatchdog: return "watchdog";
    case FaultReason::kTiming: return "timing";
    case FaultReason::kOther: return "other";
  }
  return "?";
}

/// What the device can render; the stiffness and damping limits are quoted at `rated_rate_hz`.
/// The defaults declare nothing, so that a device never renders what it did not state: no force, torque
/// or grip (the loop saturates its output to zero), zero stiffness and damping limits (the stability guard
/// finds no passive stiffness: it reports the configuration refused, clamps nothing to a NaN and, with
/// StabilityAction::kRefuse, the loop is not built), no wrist, gripper, buttons or workspace. A device
/// states its own limits; sigma7_capabilities() (device/sigma7_capabilities.hpp) gives the Sigma.7's.
struct DeviceCapabilities {
  std::string name = "unspecified";
  double max_force = 0.0;              ///< [N]
  double max_torque = 0.0;             ///< [N*m]
  double max_gripper_force = 0.0;      ///< [N]
  double max_linear_stiffness = 0.0;   ///< [N/m] at rated_rate_hz
  double max_angular_stiffness = 0.0;  ///< [N*m/rad]
  double max_linear_damping = 0.0;     ///< [N*s/m]
  double max_angular_damping = 0.0;    ///< [N*m*s/rad]
  /// [Hz] rate at which the stiffness/damping limits hold. Any finite rate > 0 is neutral with zero limits
  /// (the guard scales the limits by it, never divides by a limit).
  double rated_rate_hz = 1000.0;
  double workspace_radius = 0.0;  ///< [m] around the origin of {D}
  Handedness handedness = Handedness::kRight;
  bool has_wrist = false, has_active_wrist = false, has_gripper = false, has_active_gripper = false;
  int button_count = 0;

  /// Throws InvalidArgument naming the field (prefixed by `where`) unless the force/torque limits are
  /// finite and >= 0 (the loop saturates to them: a NaN or negative one would send NaN forces), the
  /// stiffness/damping limits and the workspace radius are >= 0 (inf: unlimited), rated_rate_hz > 0 and
  /// button_count in 0..32.
  void validate(const char* where = "DeviceCapabilities") const {
    const struct {
      const char* name;
      double value;
      const char* unit;
    } finite_fields[] = {{"max_force", max_force, "N"},
                         {"max_torque", max_torque, "N m"},
                         {"max_gripper_force", max_gripper_force, "N"}};
    for (const auto& f : finite_fields) {
      ROBOSSIS_THROW_UNLESS(std::isfinite(f.value) && f.value >= 0.0, where << ": " << f.name << " = " << f.value << " "
                                                                            << f.unit
                                                                            << "; expected a finite value >= 0");
    }
    const struct {
      const char* name;
      double value;
      const char* unit;
    } limit_fields[] = {{"max_linear_stiffness", max_linear_stiffness, "N/m"},
                        {"max_angular_stiffness", max_angular_stiffness, "N m/rad"},
                        {"max_linear_damping", max_linear_damping, "N s/m"},
                        {"max_angular_damping", max_angular_damping, "N m s/rad"},
                        {"workspace_radius", workspace_radius, "m"}};
    for (const auto& f : limit_fields) {
      ROBOSSIS_THROW_UNLESS(f.value >= 0.0, where << ": " << f.name << " = " << f.value << " " << f.unit
                                                  << "; expected >= 0 (inf: unlimited)");
    }
    ROBOSSIS_THROW_UNLESS(std::isfinite(rated_rate_hz) && rated_rate_hz > 0.0,
                          where << ": rated_rate_hz = " << rated_rate_hz << " Hz; expected a finite value > 0");
    ROBOSSIS_THROW_UNLESS(button_count >= 0 && button_count <= 32,
                          where << ": button_count = " << button_count << "; expected 0..32");
  }
};

/// One timestamped reading of the device.
struct DeviceReading {
  std::uint64_t sequence = 0;                ///< advances by >= 1 for every new sample; stale if it does not
  double time = 0.0;                         ///< [s] device clock of the sample
  Pose X_DH;                                 ///< handle pose in the device frame
  Twist V_D;                                 ///< handle twist [v; w] in {D} (v of the handle origin)
  Vector3d delta_joints = Vector3d::Zero();  ///< [rad] delta motor angles (SDK joint indices 0-2)
  Vector3d wrist_joints = Vector3d::Zero();  ///< [rad] wrist angles (SDK indices 3-5)
  double gripper_angle = 0.0;                ///< [rad], signed by handedness (SDK index 6)
  std::uint32_t buttons = 0;                 ///< bit i = button i pressed
  DeviceState state = DeviceState::kClosed;
  FaultReason fault = FaultReason::kNone;

  [[nodiscard]] bool button(int i) const noexcept { return (buttons >> i) & 1u; }
};

/// A force command. The device must apply zero once its clock passes `expiry`.
struct DeviceCommand {
  Vector3d force_D = Vector3d::Zero();   ///< [N] on the handle, in {D}
  Vector3d torque_D = Vector3d::Zero();  ///< [N*m] about the handle origin, in {D}
  double gripper_force = 0.0;            ///< [N], positive closes (the SDK sign is the adapter's job)
  double expiry = 0.0;                   ///< [s] device clock after which this command is void
};

enum class DeviceResult : std::uint8_t {
  kOk,
  kNotOpen,   ///< the call needs an open device
  kRejected,  ///< the input was invalid (e.g. non-finite command); nothing was applied
  kFault,     ///< the device is in fault; see fault_reason()
};

/// Abstract device. The real-time calls (read, write, state, fault_reason) are noexcept and must not
/// allocate or block; implementations report problems through DeviceResult and the fault reason.
class HapticDevice {
 public:
  virtual ~HapticDevice() = default;

  [[nodiscard]] virtual DeviceCapabilities capabilities() const = 0;
  virtual DeviceResult open() = 0;
  virtual void close() = 0;
  /// Forces on/off. Enabling also clears a fault (an explicit re-enable), if the device allows it.
  virtual DeviceResult enable_forces(bool on) = 0;

  virtual DeviceResult read(DeviceReading& out) noexcept = 0;
  virtual DeviceResult write(const DeviceCommand& command) noexcept = 0;
  [[nodiscard]] virtual DeviceState state() const noexcept = 0;
  [[nodiscard]] virtual FaultReason fault_reason() const noexcept = 0;
  /// Human-readable detail of the last fault (e.g. the SDK's message); empty if none.
  [[nodiscard]] virtual const char* fault_message() const noexcept { return ""; }
};

/// A device that reports the origin and ignores commands: for frontends that only watch.
class NullDevice final : public HapticDevice {
 public:
  [[nodiscard]] DeviceCapabilities capabilities() const override {
    DeviceCapabilities c;  // declares nothing: renders no force
    c.name = "null";
    return c;
  }
  DeviceResult open() override {
    state_ = DeviceState::kDisabled;
    return DeviceResult::kOk;
  }
  void close() override { state_ = DeviceState::kClosed; }
  DeviceResult enable_forces(bool on) override {
    if (state_ == DeviceState::kClosed) return DeviceResult::kNotOpen;
    state_ = on ? DeviceState::kEnabled : DeviceState::kDisabled;
    return DeviceResult::kOk;
  }
  DeviceResult read(DeviceReading& out) noexcept override {
    if (state_ == DeviceState::kClosed) return DeviceResult::kNotOpen;
    out = DeviceReading{};
    out.sequence = ++sequence_;
    out.state = state_;
    return DeviceResult::kOk;
  }
  DeviceResult write(const DeviceCommand&) noexcept override {
    return state_ == DeviceState::kClosed ? DeviceResult::kNotOpen : DeviceResult::kOk;
  }
  [[nodiscard]] DeviceState state() const noexcept override { return state_; }
  [[nodiscard]] FaultReason fault_reason() const noexcept override { return FaultReason::kNone; }

 private:
  DeviceState state_ = DeviceState::kClosed;
  std::uint64_t sequence_ = 0;
};

}  // namespace robossis
