/// @file
/// ForceDimensionDevice: a real Sigma.7 (or any DHD device) behind the HapticDevice interface, over the
/// Force Dimension SDK's DHD calls ([FDSDK]; docs/sigma7_kinematics.md §9). Built into robossis::force_dimension
/// only with -DROBOSSIS_WITH_FORCE_DIMENSION=ON and the SDK found under FD_SDK_DIR (docs/real_sigma7.md).
/// This header does not include the SDK's dhdc.h.
///
/// What the adapter does with the SDK:
/// - open(): dhdOpenID(index) or dhdOpenSerial(serial) (or dhdOpen() for the first device), reads the
///   identity (name, handedness, wrist/gripper flags), sets the force/torque/gripper limits
///   (dhdSetMaxForce/MaxTorque/MaxGripperForce) and the watchdog (dhdSetWatchdog, 125 us units), forces off.
/// - enable_forces(): dhdEnableForce(DHD_ON/DHD_OFF) (the Sigma.7 needs it programmatically).
/// - read(): dhdGetPositionAndOrientationFrame, dhdGetLinearVelocity, dhdGetAngularVelocityRad,
///   dhdGetDeltaJointAngles, dhdGetWristJointAngles, dhdGetGripperAngleRad, dhdGetButtonMask, dhdGetTime,
///   and every `status_poll_period` reads dhdGetStatus (a watchdog or other force-off becomes a fault).
/// - write(): dhdSetForceAndTorqueAndGripperForce in {D}, SI units, with the gripper force's sign chosen by
///   the handedness (DeviceCommand: positive closes). An expired command or a disabled device writes zero.
///   DHD_MOTOR_SATURATED is not an error: it is counted (saturated_writes()).
/// - Any SDK call returning < 0: fault kSdkError with dhdErrorGetLastStr() as fault_message(), and a zero
///   force is written at once (best effort). Re-enable (enable_forces(true)) or close/open to recover.
/// Between writes the device keeps the last force: the SDK watchdog (enabled by default) is what zeroes it
/// if the host stops writing, which is how DeviceCommand::expiry is honoured between cycles.
#pragma once

#include <cstdint>

#include "robossis/device/haptic_device.hpp"
#include "robossis/device/sigma7_capabilities.hpp"

namespace robossis {

struct ForceDimensionOptions {
  /// Which device: a serial number (> 0) wins over an index (>= 0); both negative: the first device.
  int serial_number = -1;
  int device_index = -1;
  double max_force = sigma7_capabilities().max_force;    ///< [N] dhdSetMaxForce (12 N, CHAI3D's Sigma.7 limit)
  double max_torque = sigma7_capabilities().max_torque;  ///< [N*m] dhdSetMaxTorque (0.2 N m)
  double max_gripper_force = sigma7_capabilities().max_gripper_force;  ///< [N] dhdSetMaxGripperForce (8 N)
  /// [s] SDK watchdog: forces drop if no command arrives within it. 0 disables (not recommended).
  double watchdog = 0.005;
  /// Read the delta and wrist joint angles every read (two more SDK calls).
  bool read_joint_angles = true;
  /// Poll dhdGetStatus every this many reads (0: never).
  int status_poll_period = 1;
  /// SDK gripper force for a positive (closing) DeviceCommand::gripper_force on a right-handed device:
  /// -1 (the SDK's positive gripper force opens a right-handed gripper, flipped on a left-handed one,
  /// docs/sigma7_kinematics.md §3). Verify on the device (docs/real_sigma7.md) before relying on it.
  double right_hand_gripper_close_sign = -1.0;
};

class ForceDimensionDevice final : public HapticDevice {
 public:
  /// Throws InvalidArgument for negative or non-finite limits / watchdog, or a period < 0. Does not open.
  explicit ForceDimensionDevice(const ForceDimensionOptions& options = {});
  ~ForceDimensionDevice() override;
  ForceDimensionDevice(const ForceDimensionDevice&) = delete;
  ForceDimensionDevice& operator=(const ForceDimensionDevice&) = delete;

  /// After open(): the identity reported by the SDK; before: the Sigma.7 defaults with the option limits.
  [[nodiscard]] DeviceCapabilities capabilities() const override { return caps_; }
  DeviceResult open() override;
  void close() override;
  DeviceResult enable_forces(bool on) override;
  DeviceResult read(DeviceReading& out) noexcept override;
  DeviceResult write(const DeviceCommand& command) noexcept override;
  [[nodiscard]] DeviceState state() const noexcept override { return state_; }
  [[nodiscard]] FaultReason fault_reason() const noexcept override { return fault_; }
  [[nodiscard]] const char* fault_message() const noexcept override { return message_; }

  /// The SDK's device id (dhdOpen* return value), -1 when closed.
  [[nodiscard]] int device_id() const noexcept { return id_; }
  /// Writes the SDK reported as saturated (DHD_MOTOR_SATURATED): the force was limited by the device.
  [[nodiscard]] std::uint64_t saturated_writes() const noexcept { return saturated_writes_; }
  /// Writes whose command had expired (zero was written instead).
  [[nodiscard]] std::uint64_t expired_commands() const noexcept { return expired_commands_; }
  /// The gripper sign in use: -1 or +1 times right_hand_gripper_close_sign, by handedness.
  [[nodiscard]] double gripper_sign() const noexcept { return gripper_sign_; }

 private:
  DeviceResult sdk_fault(const char* call) noexcept;  ///< fault from the SDK's last error; zero force
  DeviceResult fault(FaultReason reason, const char* what) noexcept;
  void write_zero() noexcept;

  ForceDimensionOptions options_;
  DeviceCapabilities caps_ = sigma7_capabilities();  // the SDK's identity replaces name, hand, wrist, gripper
  int id_ = -1;
  DeviceState state_ = DeviceState::kClosed;
  FaultReason fault_ = FaultReason::kNone;
  char message_[256] = {};
  double gripper_sign_ = -1.0;
  std::uint64_t sequence_ = 0, reads_ = 0, saturated_writes_ = 0, expired_commands_ = 0;
};

}  // namespace robossis
