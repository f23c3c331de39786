/// @file
/// A simulated sigma.7 implementing HapticDevice (device/haptic_device.hpp) with the Sigma7Model: the
/// surgeon's hand (device/hand_model.hpp) follows a DeviceScript (device/device_script.hpp) and the
/// rendered force acts on it. Every reading is kinematically consistent as on the real device: the handle
/// pose is turned into the 7 joint angles by joints_from_state and the reported pose is state_from_joints of
/// those angles (sigma7/device_state.hpp), so pose and joints agree to rounding. The handle stays inside the
/// workspace sphere of the capabilities and inside the joint limits (it stops at the last valid pose, like
/// the mechanical stops).
///
/// Clock: the device has its own clock. With `auto_advance` (default) every read() first advances the
/// simulation by `sample_period` (times 1 + jitter u, u uniform in [-1, 1] when timing jitter is injected),
/// so a loop that reads once per tick runs the device at its rate; otherwise call advance(dt).
/// Force output: the last accepted command, saturated to the capabilities (direction kept), while forces are
/// enabled and the device clock has not passed the command's expiry (then zero, counted in expired_ticks()).
///
/// Fault injection: kFreeze (reads repeat the last sample and sequence number: stale data), kDisconnect
/// (read fails, state kFault with FaultReason::kDisconnected until clear_fault() and enable_forces(true)),
/// kNonFinite (the reported pose and twist are NaN, status ok: the worst case for the caller to catch),
/// and timing jitter of the sample intervals. read/write/advance are noexcept and heap-free.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include "robossis/core/check.hpp"
#include "robossis/core/norm_limits.hpp"
#include "robossis/device/device_script.hpp"
#include "robossis/device/hand_model.hpp"
#include "robossis/device/haptic_device.hpp"
#include "robossis/device/sigma7_capabilities.hpp"
#include "robossis/sigma7/device_state.hpp"
#include "robossis/sigma7/model.hpp"

namespace robossis {

enum class SimulatedFault : std::uint8_t {
  kNone,
  kFreeze,      ///< stale: the same sample and sequence number again
  kDisconnect,  ///< the link is gone: read() fails
  kNonFinite,   ///< NaN pose and twist in the readings
};

[[nodiscard]] inline const char* to_string(SimulatedFault f) noexcept {
  switch (f) {
    case SimulatedFault::kNone: return "none";
    case SimulatedFault::kFreeze: return "freeze";
    case SimulatedFault::kDisconnect: return "disconnect";
    case SimulatedFault::kNonFinite: return "nan";
  }
  return "?";
}

/// "none", "freeze", "disconnect" or "nan" (also "non_finite"); throws InvalidArgument otherwise.
[[nodiscard]] inline SimulatedFault simulated_fault_from_string(const std::string& s) {
  if (s == "none") return SimulatedFault::kNone;
  if (s == "freeze") return SimulatedFault::kFreeze;
  if (s == "disconnect") return SimulatedFault::kDisconnect;
  ROBOSSIS_THROW_UNLESS(s == "nan" || s == "non_finite",
                        "fault = '" << s << "'; expected 'none', 'freeze', 'disconnect' or 'nan'");
  return SimulatedFault::kNonFinite;
}

struct SimulatedSigma7Options {
  double sample_period = 0.001;  ///< [s] advance per read() when auto_advance
  bool auto_advance = true;
  bool hand_model = true;  ///< false: the handle follows the script exactly (forces ignored)
  HandModelParameters hand{};
  DeviceCapabilities capabilities = sigma7_capabilities();
  std::uint64_t seed = 0x5eed;  ///< for the timing jitter
};

/// Largest timing jitter of SimulatedSigma7 (fraction of the sample period): every interval stays at least a
/// tenth of the period, so simulated time always advances.
inline constexpr double kMaxTimingJitter = 0.9;

class SimulatedSigma7 final : public HapticDevice {
 public:
  /// Throws InvalidArgument for a null script, a bad period, hand parameters, capabilities or model.
  SimulatedSigma7(const Sigma7Model& model, std::shared_ptr<const DeviceScript> script,
                  SimulatedSigma7Options options = {})
      : model_(model), script_(std::move(script)), opt_(std::move(options)), rng_(opt_.seed) {
    ROBOSSIS_THROW_UNLESS(script_ != nullptr, "SimulatedSigma7: script is null; expected a DeviceScript");
    ROBOSSIS_THROW_UNLESS(std::isfinite(opt_.sample_period) && opt_.sample_period > 0,
                          "sample_period = " << opt_.sample_period << " s; expected > 0");
    opt_.hand.validate();
    opt_.capabilities.validate("SimulatedSigma7: capabilities");
    model_.validate();
    max_force_ = opt_.capabilities.max_force;
    max_torque_ = opt_.capabilities.max_torque;
    max_gripper_ = opt_.capabilities.max_gripper_force;
    radius_ = opt_.capabilities.workspace_radius;
    reset_hand();
  }

  [[nodiscard]] DeviceCapabilities capabilities() const override { return opt_.capabilities; }
  DeviceResult open() override {
    if (fault_ == SimulatedFault::kDisconnect) return enter_fault(FaultReason::kDisconnected);
    if (state_ == DeviceState::kClosed) {
      state_ = DeviceState::kDisabled;
      reason_ = FaultReason::kNone;
    }
    return DeviceResult::kOk;
  }
  void close() override {
    state_ = DeviceState::kClosed;
    command_ = DeviceCommand{};
  }
  DeviceResult enable_forces(bool on) override {
    if (state_ == DeviceState::kClosed) return DeviceResult::kNotOpen;
    if (fault_ == SimulatedFault::kDisconnect) return enter_fault(FaultReason::kDisconnected);
    state_ = on ? DeviceState::kEnabled : DeviceState::kDisabled;
    reason_ = FaultReason::kNone;
    if (!on) command_ = DeviceCommand{};
    return DeviceResult::kOk;
  }

  DeviceResult read(DeviceReading& out) noexcept override {
    if (state_ == DeviceState::kClosed) return DeviceResult::kNotOpen;
    if (opt_.auto_advance) advance(sample_interval());
    if (fault_ == SimulatedFault::kDisconnect) {
      enter_fault(FaultReason::kDisconnected);
      out.state = state_;
      out.fault = reason_;
      return DeviceResult::kFault;
    }
    if (fault_ == SimulatedFault::kFreeze && sequence_ > 0) {
      out = last_;
      return DeviceResult::kOk;
    }
    DeviceReading& r = last_;
    r.sequence = ++sequence_;
    r.time = time_;
    r.X_DH = reported_;
    r.V_D = hand_.V_D;
    r.delta_joints = joints_.head<3>();
    r.wrist_joints = joints_.segment<3>(3);
    r.gripper_angle = joints_[6];
    r.buttons = buttons_;
    r.state = state_;
    r.fault = reason_;
    if (fault_ == SimulatedFault::kNonFinite) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      r.X_DH.position.setConstant(nan);
      r.X_DH.rotation.setConstant(nan);
      r.V_D.linear.setConstant(nan);
      r.V_D.angular.setConstant(nan);
    }
    out = r;
    return DeviceResult::kOk;
  }

  DeviceResult write(const DeviceCommand& c) noexcept override {
    if (state_ == DeviceState::kClosed) return DeviceResult::kNotOpen;
    if (state_ == DeviceState::kFault) return DeviceResult::kFault;
    if (!c.force_D.allFinite() || !c.torque_D.allFinite() || !std::isfinite(c.gripper_force) ||
        !std::isfinite(c.expiry)) {
      ++rejected_;
      return DeviceResult::kRejected;  // nothing applied; the previous command runs out at its expiry
    }
    command_ = c;
    return DeviceResult::kOk;
  }
  [[nodiscard]] DeviceState state() const noexcept override { return state_; }
  [[nodiscard]] FaultReason fault_reason() const noexcept override { return reason_; }
  [[nodiscard]] const char* fault_message() const noexcept override {
    return reason_ == FaultReason::kDisconnected ? "simulated disconnect" : "";
  }

  /// Advance the device clock and the hand by dt [s] under the current output. Noexcept, no heap.
  void advance(double dt) noexcept {
    if (!(dt > 0.0) || !std::isfinite(dt)) return;
    applied_force_.setZero();
    applied_torque_.setZero();
    if (state_ == DeviceState::kEnabled) {
      if (time_ <= command_.expiry) {
        applied_force_ = command_.force_D;
        applied_torque_ = command_.torque_D;
        force_saturated_ = saturate_norm(applied_force_, max_force_);
        torque_saturated_ = saturate_norm(applied_torque_, max_torque_);
      } else if (command_.expiry > 0.0 || command_.force_D.squaredNorm() > 0.0) {
        ++expired_ticks_;
      }
    }
    time_ += dt;
    ScriptSample target;
    script_->sample(time_, target);
    buttons_ = target.buttons;
    const double gripper = target.gripper_angle;
    if (opt_.hand_model) {
      // Intended velocity: backward difference of the script over this step.
      Twist Vt;
      Vt.linear = (target.X_DH.position - target_.position) / dt;
      Vt.angular = so3_log(Matrix3d(target.X_DH.rotation * target_.rotation.transpose())) / dt;
      target_ = target.X_DH;
      step_hand(opt_.hand, target.X_DH, Vt, applied_force_, applied_torque_, dt, hand_);
    } else {
      const Pose prev = hand_.X_DH;
      hand_.X_DH = target.X_DH;
      hand_.V_D.linear = (hand_.X_DH.position - prev.position) / dt;
      hand_.V_D.angular = so3_log(Matrix3d(hand_.X_DH.rotation * prev.rotation.transpose())) / dt;
    }
    constrain(gripper);
  }

  // ---- fault injection and introspection -------------------------------------------------------------------
  void inject_fault(SimulatedFault f) noexcept { fault_ = f; }
  /// The link is back; after a disconnect the state stays kFault until enable_forces(true).
  void clear_fault() noexcept { fault_ = SimulatedFault::kNone; }
  [[nodiscard]] SimulatedFault injected_fault() const noexcept { return fault_; }
  /// Timing jitter: sample intervals vary by +-fraction of sample_period (uniform), fraction in
  /// [0, kMaxTimingJitter].
  void set_timing_jitter(double fraction) noexcept {
    jitter_ = std::isfinite(fraction) ? std::clamp(fraction, 0.0, kMaxTimingJitter) : 0.0;
  }
  [[nodiscard]] double time() const noexcept { return time_; }
  [[nodiscard]] const HandState& hand() const noexcept { return hand_; }
  [[nodiscard]] const Vector3d& applied_force() const noexcept { return applied_force_; }
  [[nodiscard]] const Vector3d& applied_torque() const noexcept { return applied_torque_; }
  [[nodiscard]] bool force_saturated() const noexcept { return force_saturated_; }
  [[nodiscard]] const DeviceCommand& last_command() const noexcept { return command_; }
  [[nodiscard]] long expired_ticks() const noexcept { return expired_ticks_; }
  [[nodiscard]] long rejected_commands() const noexcept { return rejected_; }
  [[nodiscard]] const Sigma7Joints& joints() const noexcept { return joints_; }
  [[nodiscard]] const Sigma7Model& model() const noexcept { return model_; }
  [[nodiscard]] const DeviceScript& script() const noexcept { return *script_; }

 private:
  void reset_hand() {
    ScriptSample s0;
    script_->sample(0.0, s0);
    hand_.X_DH = s0.X_DH;
    hand_.V_D = Twist{};
    target_ = s0.X_DH;
    const Sigma7JointsResult j = joints_from_state(model_, hand_.X_DH, s0.gripper_angle);
    ROBOSSIS_THROW_UNLESS(j.ok() && hand_.X_DH.position.norm() <= radius_,
                          "SimulatedSigma7: the script's start pose (position ["
                              << hand_.X_DH.position.transpose() << "] m) is outside the device workspace");
    joints_ = j.joints;
    reported_ = state_from_joints(model_, joints_).state.pose;
    buttons_ = s0.buttons;
  }
  // Keep the handle inside the workspace sphere and the joint limits; report FK of the joints.
  void constrain(double gripper) noexcept {
    Vector3d& p = hand_.X_DH.position;
    const double n = p.norm();
    if (n > radius_) {
      const Vector3d u = p / n;
      p = radius_ * u;
      const double vn = hand_.V_D.linear.dot(u);
      if (vn > 0) hand_.V_D.linear -= vn * u;
    }
    hand_.X_DH.rotation = Eigen::Quaterniond(hand_.X_DH.rotation).normalized().toRotationMatrix();
    const Sigma7JointsResult j = joints_from_state(model_, hand_.X_DH, gripper);
    if (j.ok()) {
      joints_ = j.joints;
    } else {  // mechanical stop: back to the last valid configuration, at rest
      hand_.V_D = Twist{};
    }
    const Sigma7StateResult s = state_from_joints(model_, joints_);
    if (s.ok()) reported_ = s.state.pose;
    hand_.X_DH = reported_;
  }
  double sample_interval() noexcept {
    if (jitter_ <= 0.0) return opt_.sample_period;
    rng_ += 0x9E3779B97F4A7C15ull;  // splitmix64
    std::uint64_t z = rng_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    const double u = static_cast<double>(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;  // 53 bits / 2^53: [-1, 1)
    return opt_.sample_period * (1.0 + jitter_ * u);
  }
  DeviceResult enter_fault(FaultReason r) noexcept {
    if (state_ != DeviceState::kClosed) state_ = DeviceState::kFault;
    reason_ = r;
    command_ = DeviceCommand{};
    return DeviceResult::kFault;
  }

  Sigma7Model model_;
  std::shared_ptr<const DeviceScript> script_;
  SimulatedSigma7Options opt_;
  double max_force_ = 0, max_torque_ = 0, max_gripper_ = 0, radius_ = 0;
  std::uint64_t rng_;
  double jitter_ = 0.0;
  DeviceState state_ = DeviceState::kClosed;
  FaultReason reason_ = FaultReason::kNone;
  SimulatedFault fault_ = SimulatedFault::kNone;
  HandState hand_{};
  Pose target_{};  // last scripted pose
  Pose reported_{};
  Sigma7Joints joints_ = Sigma7Joints::Zero();
  std::uint32_t buttons_ = 0;
  double time_ = 0.0;
  std::uint64_t sequence_ = 0;
  DeviceReading last_{};
  DeviceCommand command_{};
  Vector3d applied_force_ = Vector3d::Zero(), applied_torque_ = Vector3d::Zero();
  bool force_saturated_ = false, torque_saturated_ = false;
  long expired_ticks_ = 0, rejected_ = 0;
};

}  // namespace robossis
