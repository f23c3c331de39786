/// @file
/// ForceDimensionDevice over the DHD API (dhdc.h). Only the calls listed in docs/real_sigma7.md are used; every
/// one passes the opened device id explicitly, so several devices can be driven from one process.
#include "robossis/device/force_dimension.hpp"

#include <dhdc.h>

#include <cmath>
#include <cstdio>

#include "robossis/core/check.hpp"

namespace robossis {
namespace {

// DHD device ids are `char` in the SDK's signatures.
char did(int id) noexcept { return static_cast<char>(id); }

// dhdSetWatchdog takes the watchdog as an unsigned char count of this unit [s]: 0 .. 255 ticks, 31.875 ms.
constexpr double kWatchdogTick = 125e-6;  // structure: not-a-tolerance (the SDK's watchdog unit, s)
constexpr int kWatchdogMaxTicks = 255;

}  // namespace

ForceDimensionDevice::ForceDimensionDevice(const ForceDimensionOptions& options) : options_(options) {
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  ROBOSSIS_THROW_UNLESS(non_negative(options.max_force), "max_force = " << options.max_force << " N; expected >= 0");
  ROBOSSIS_THROW_UNLESS(non_negative(options.max_torque),
                        "max_torque = " << options.max_torque << " N*m; expected >= 0");
  ROBOSSIS_THROW_UNLESS(non_negative(options.max_gripper_force),
                        "max_gripper_force = " << options.max_gripper_force << " N; expected >= 0");
  ROBOSSIS_THROW_UNLESS(non_negative(options.watchdog) && options.watchdog <= kWatchdogMaxTicks * kWatchdogTick,
                        "watchdog = " << options.watchdog << " s; expected 0 (off) .. 0.031875 s");
  ROBOSSIS_THROW_UNLESS(options.status_poll_period >= 0,
                        "status_poll_period = " << options.status_poll_period << "; expected >= 0");
  ROBOSSIS_THROW_UNLESS(options.right_hand_gripper_close_sign == 1.0 || options.right_hand_gripper_close_sign == -1.0,
                        "right_hand_gripper_close_sign = " << options.right_hand_gripper_close_sign
                                                           << "; expected -1 or +1");
  caps_.max_force = options.max_force;
  caps_.max_torque = options.max_torque;
  caps_.max_gripper_force = options.max_gripper_force;
  gripper_sign_ = options.right_hand_gripper_close_sign;
}

ForceDimensionDevice::~ForceDimensionDevice() { close(); }

DeviceResult ForceDimensionDevice::fault(FaultReason reason, const char* what) noexcept {
  state_ = DeviceState::kFault;
  fault_ = reason;
  std::snprintf(message_, sizeof message_, "%s", what);
  write_zero();
  return DeviceResult::kFault;
}

DeviceResult ForceDimensionDevice::sdk_fault(const char* call) noexcept {
  const char* sdk = dhdErrorGetLastStr();
  state_ = DeviceState::kFault;
  fault_ = FaultReason::kSdkError;
  std::snprintf(message_, sizeof message_, "%s failed: %s", call, sdk != nullptr ? sdk : "(no SDK message)");
  write_zero();
  return DeviceResult::kFault;
}

void ForceDimensionDevice::write_zero() noexcept {
  if (id_ < 0) return;
  (void)dhdSetForceAndTorqueAndGripperForce(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, did(id_));
}

DeviceResult ForceDimensionDevice::open() {
  if (state_ != DeviceState::kClosed) return DeviceResult::kOk;
  fault_ = FaultReason::kNone;
  message_[0] = '\0';
  if (options_.serial_number > 0) {
    id_ = dhdOpenSerial(options_.serial_number);
  } else if (options_.device_index >= 0) {
    id_ = dhdOpenID(did(options_.device_index));
  } else {
    id_ = dhdOpen();
  }
  if (id_ < 0) {
    id_ = -1;
    const char* sdk = dhdErrorGetLastStr();
    fault_ = FaultReason::kDisconnected;
    std::snprintf(message_, sizeof message_, "dhdOpen failed: %s", sdk != nullptr ? sdk : "(no SDK message)");
    return DeviceResult::kFault;  // stays closed: there is nothing to close
  }
  state_ = DeviceState::kDisabled;
  const char* name = dhdGetSystemName(did(id_));
  caps_.name = name != nullptr ? name : "force dimension device";
  const bool left = dhdIsLeftHanded(did(id_));
  caps_.handedness = left ? Handedness::kLeft : Handedness::kRight;
  gripper_sign_ = left ? -options_.right_hand_gripper_close_sign : options_.right_hand_gripper_close_sign;
  caps_.has_wrist = dhdHasWrist(did(id_));
  caps_.has_active_wrist = dhdHasActiveWrist(did(id_));
  caps_.has_gripper = dhdHasGripper(did(id_));
  caps_.has_active_gripper = dhdHasActiveGripper(did(id_));
  caps_.max_force = options_.max_force;
  caps_.max_torque = options_.max_torque;
  caps_.max_gripper_force = options_.max_gripper_force;
  // Forces off until asked (the SDK may come up with them on), then the limits and the watchdog.
  if (dhdEnableForce(DHD_OFF, did(id_)) < 0) return sdk_fault("dhdEnableForce(DHD_OFF)");
  if (dhdSetMaxForce(options_.max_force, did(id_)) < 0) return sdk_fault("dhdSetMaxForce");
  if (dhdSetMaxTorque(options_.max_torque, did(id_)) < 0) return sdk_fault("dhdSetMaxTorque");
  if (dhdSetMaxGripperForce(options_.max_gripper_force, did(id_)) < 0) return sdk_fault("dhdSetMaxGripperForce");
  const auto ticks = static_cast<unsigned char>(std::lround(options_.watchdog / kWatchdogTick));
  if (dhdSetWatchdog(ticks, did(id_)) < 0) return sdk_fault("dhdSetWatchdog");
  reads_ = 0;
  return DeviceResult::kOk;
}

void ForceDimensionDevice::close() {
  if (id_ < 0) {
    state_ = DeviceState::kClosed;
    return;
  }
  write_zero();
  (void)dhdEnableForce(DHD_OFF, did(id_));
  (void)dhdClose(did(id_));
  id_ = -1;
  state_ = DeviceState::kClosed;
}

DeviceResult ForceDimensionDevice::enable_forces(bool on) {
  if (state_ == DeviceState::kClosed) return DeviceResult::kNotOpen;
  if (on) write_zero();  // start from zero, never from a force left over from before the fault
  if (dhdEnableForce(on ? DHD_ON : DHD_OFF, did(id_)) < 0)
    return sdk_fault(on ? "dhdEnableForce(DHD_ON)" : "dhdEnableForce(DHD_OFF)");
  fault_ = FaultReason::kNone;
  message_[0] = '\0';
  state_ = on ? DeviceState::kEnabled : DeviceState::kDisabled;
  return DeviceResult::kOk;
}

DeviceResult ForceDimensionDevice::read(DeviceReading& out) noexcept {
  if (state_ == DeviceState::kClosed) return DeviceResult::kNotOpen;
  const char id = did(id_);
  double px = 0, py = 0, pz = 0, R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int rc = dhdGetPositionAndOrientationFrame(&px, &py, &pz, R, id);
  if (rc < 0) return sdk_fault("dhdGetPositionAndOrientationFrame");
  // DHD_TIMEGUARD: the SDK returned its cached sample; the sequence number does not advance.
  if (rc != DHD_TIMEGUARD) ++sequence_;
  double vx = 0, vy = 0, vz = 0, wx = 0, wy = 0, wz = 0;
  if (dhdGetLinearVelocity(&vx, &vy, &vz, id) < 0) return sdk_fault("dhdGetLinearVelocity");
  if (dhdGetAngularVelocityRad(&wx, &wy, &wz, id) < 0) return sdk_fault("dhdGetAngularVelocityRad");
  double d0 = 0, d1 = 0, d2 = 0, w0 = 0, w1 = 0, w2 = 0;
  if (options_.read_joint_angles) {
    if (dhdGetDeltaJointAngles(&d0, &d1, &d2, id) < 0) return sdk_fault("dhdGetDeltaJointAngles");
    if (caps_.has_wrist && dhdGetWristJointAngles(&w0, &w1, &w2, id) < 0) return sdk_fault("dhdGetWristJointAngles");
  }
  double grip = 0;
  if (caps_.has_gripper && dhdGetGripperAngleRad(&grip, id) < 0) return sdk_fault("dhdGetGripperAngleRad");
  const unsigned buttons = static_cast<unsigned>(dhdGetButtonMask(id));
  const double time = dhdGetTime();

  ++reads_;
  if (options_.status_poll_period > 0 && reads_ % static_cast<std::uint64_t>(options_.status_poll_period) == 0) {
    int status[DHD_MAX_STATUS] = {};
    if (dhdGetStatus(status, id) < 0) return sdk_fault("dhdGetStatus");
    if (!status[DHD_STATUS_CONNECTED]) return fault(FaultReason::kDisconnected, "dhdGetStatus: device not connected");
    if (status[DHD_STATUS_ERROR]) return sdk_fault("dhdGetStatus (error flag)");
    // Forces went off without being asked: find out why.
    if (state_ == DeviceState::kEnabled && !status[DHD_STATUS_FORCE]) {
      const int cause = status[DHD_STATUS_FORCEOFFCAUSE];
      if (cause == DHD_FORCEOFF_WATCHDOG) return fault(FaultReason::kWatchdog, "SDK watchdog switched the forces off");
      if (cause == DHD_FORCEOFF_USBDISCN) return fault(FaultReason::kDisconnected, "USB disconnected: forces off");
      return fault(FaultReason::kOther, "the device switched the forces off (button, velocity or software)");
    }
  }

  out.sequence = sequence_;
  out.time = time;
  out.X_DH.position = Vector3d(px, py, pz);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.X_DH.rotation(i, j) = R[i][j];  // columns: handle axes in {D}
  out.V_D.linear = Vector3d(vx, vy, vz);
  out.V_D.angular = Vector3d(wx, wy, wz);
  out.delta_joints = Vector3d(d0, d1, d2);
  out.wrist_joints = Vector3d(w0, w1, w2);
  out.gripper_angle = grip;
  out.buttons = buttons;
  out.state = state_;
  out.fault = fault_;
  if (!out.X_DH.position.allFinite() || !out.X_DH.rotation.allFinite() || !out.V_D.linear.allFinite() ||
      !out.V_D.angular.allFinite() || !std::isfinite(grip))
    return fault(FaultReason::kNonFiniteData, "the SDK returned non-finite data");
  return DeviceResult::kOk;
}

DeviceResult ForceDimensionDevice::write(const DeviceCommand& command) noexcept {
  if (state_ == DeviceState::kClosed) return DeviceResult::kNotOpen;
  if (!command.force_D.allFinite() || !command.torque_D.allFinite() || !std::isfinite(command.gripper_force) ||
      std::isnan(command.expiry))
    return DeviceResult::kRejected;  // nothing applied; the watchdog bounds how long the last force lasts
  if (state_ == DeviceState::kFault) {
    write_zero();
    return DeviceResult::kFault;
  }
  if (state_ != DeviceState::kEnabled) {
    write_zero();
    return DeviceResult::kOk;
  }
  Vector3d f = command.force_D, t = command.torque_D;
  double g = gripper_sign_ * command.gripper_force;
  if (dhdGetTime() > command.expiry) {
    ++expired_commands_;
    f.setZero();
    t.setZero();
    g = 0.0;
  }
  const int rc = dhdSetForceAndTorqueAndGripperForce(f.x(), f.y(), f.z(), t.x(), t.y(), t.z(), g, did(id_));
  if (rc < 0) return sdk_fault("dhdSetForceAndTorqueAndGripperForce");
  if (rc == DHD_MOTOR_SATURATED) ++saturated_writes_;
  return DeviceResult::kOk;
}

}  // namespace robossis
