#include "callback_device.hpp"

#include <cmath>
#include <cstdio>

namespace robossis::c_api_detail {
namespace {

bool all_finite(const double* v, int n) noexcept {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

FaultReason to_fault(int r) noexcept {
  if (r < ROBOSSIS_FAULT_NONE || r > ROBOSSIS_FAULT_OTHER || r == ROBOSSIS_FAULT_NONE) return FaultReason::kOther;
  return static_cast<FaultReason>(r);
}

}  // namespace

DeviceResult CallbackDevice::fail(FaultReason fallback, const char* what) noexcept {
  state_ = DeviceState::kFault;
  fault_ = cb_.fault_reason != nullptr ? to_fault(cb_.fault_reason(cb_.user)) : fallback;
  const char* detail = cb_.fault_message != nullptr ? cb_.fault_message(cb_.user) : nullptr;
  std::snprintf(message_, sizeof message_, "%s%s%s", what, detail != nullptr && *detail ? ": " : "",
                detail != nullptr ? detail : "");
  return DeviceResult::kFault;
}

DeviceResult CallbackDevice::open() {
  if (state_ != DeviceState::kClosed) return DeviceResult::kOk;
  fault_ = FaultReason::kNone;
  message_[0] = '\0';
  const int r = cb_.open != nullptr ? cb_.open(cb_.user) : ROBOSSIS_DEVICE_RESULT_OK;
  if (r != ROBOSSIS_DEVICE_RESULT_OK) {
    fail(FaultReason::kDisconnected, "open callback failed");
    state_ = DeviceState::kClosed;  // nothing to close: report the reason, stay closed
    return DeviceResult::kFault;
  }
  state_ = DeviceState::kDisabled;
  return DeviceResult::kOk;
}

void CallbackDevice::close() {
  if (state_ == DeviceState::kClosed) return;
  // Forces may be on in the fault state too: switch them off before closing.
  if (state_ != DeviceState::kDisabled && cb_.enable_forces != nullptr) cb_.enable_forces(cb_.user, 0);
  if (cb_.close != nullptr) cb_.close(cb_.user);
  state_ = DeviceState::kClosed;
}

DeviceResult CallbackDevice::enable_forces(bool on) {
  if (state_ == DeviceState::kClosed) return DeviceResult::kNotOpen;
  const int r = cb_.enable_forces != nullptr ? cb_.enable_forces(cb_.user, on ? 1 : 0) : ROBOSSIS_DEVICE_RESULT_OK;
  if (r != ROBOSSIS_DEVICE_RESULT_OK) return fail(FaultReason::kOther, "enable_forces callback failed");
  // An explicit re-enable clears a fault (HapticDevice contract).
  fault_ = FaultReason::kNone;
  message_[0] = '\0';
  state_ = on ? DeviceState::kEnabled : DeviceState::kDisabled;
  return DeviceResult::kOk;
}

DeviceResult CallbackDevice::read(DeviceReading& out) noexcept {
  if (state_ == DeviceState::kClosed) return DeviceResult::kNotOpen;
  robossis_device_reading r{};
  const int rc = cb_.read(cb_.user, &r);
  if (rc != ROBOSSIS_DEVICE_RESULT_OK) return fail(FaultReason::kDisconnected, "read callback failed");
  if (!std::isfinite(r.time) || !all_finite(r.position, 3) || !all_finite(r.rotation, 9) || !all_finite(r.twist, 6) ||
      !all_finite(r.delta_joints, 3) || !all_finite(r.wrist_joints, 3) || !std::isfinite(r.gripper_angle)) {
    state_ = DeviceState::kFault;
    fault_ = FaultReason::kNonFiniteData;
    std::snprintf(message_, sizeof message_, "read callback returned non-finite data");
    return DeviceResult::kFault;
  }
  out.sequence = r.sequence;
  out.time = r.time;
  out.X_DH.position = Vector3d(r.position[0], r.position[1], r.position[2]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.X_DH.rotation(i, j) = r.rotation[3 * i + j];
  out.V_D.linear = Vector3d(r.twist[0], r.twist[1], r.twist[2]);
  out.V_D.angular = Vector3d(r.twist[3], r.twist[4], r.twist[5]);
  out.delta_joints = Vector3d(r.delta_joints[0], r.delta_joints[1], r.delta_joints[2]);
  out.wrist_joints = Vector3d(r.wrist_joints[0], r.wrist_joints[1], r.wrist_joints[2]);
  out.gripper_angle = r.gripper_angle;
  out.buttons = r.buttons;
  out.state = state_;
  out.fault = fault_;
  return state_ == DeviceState::kFault ? DeviceResult::kFault : DeviceResult::kOk;
}

DeviceResult CallbackDevice::write(const DeviceCommand& command) noexcept {
  if (state_ == DeviceState::kClosed) return DeviceResult::kNotOpen;
  if (!command.force_D.allFinite() || !command.torque_D.allFinite() || !std::isfinite(command.gripper_force) ||
      std::isnan(command.expiry))
    return DeviceResult::kRejected;
  robossis_device_command c{};
  c.expiry = command.expiry;
  // Disabled or in fault: the device gets an explicit zero (never a stale force).
  if (state_ == DeviceState::kEnabled) {
    for (int i = 0; i < 3; ++i) {
      c.force_D[i] = command.force_D[i];
      c.torque_D[i] = command.torque_D[i];
    }
    c.gripper_force = command.gripper_force;
  }
  const int rc = cb_.write(cb_.user, &c);
  if (state_ == DeviceState::kFault) return DeviceResult::kFault;
  if (rc != ROBOSSIS_DEVICE_RESULT_OK) {
    const DeviceResult r = fail(FaultReason::kOther, "write callback failed");
    robossis_device_command zero{};
    cb_.write(cb_.user, &zero);
    return r;
  }
  return DeviceResult::kOk;
}

}  // namespace robossis::c_api_detail
