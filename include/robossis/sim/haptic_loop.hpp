/// @file
/// One haptic-rate cycle of the teleoperated Robossis (paper Fig. 1; Algorithm 1 lines 7-21 then
/// Algorithm 2): read the device -> mapper (eq. 1-2) -> Robossis IK -> joint drives -> FK of the driven
/// joints -> distal boxes from the achieved pose -> SAT contact and penalty force (eq. 6-7) -> back to the
/// device frame through the registration (R_FD^T) -> saturation to the device capabilities (direction
/// kept, with a status) -> write, with an expiry. HapticLoop::tick() is noexcept and allocates nothing
/// (buffers are made in the constructor); every quantity of the cycle is in the HapticSnapshot.
///
/// Safety behaviour (each tick, before anything moves; also a force rise after start and recoveries):
/// - the device read fails or reports a fault, the sequence number did not advance (stale), or the data is
///   non-finite / not a rotation: the force written is zero in that same tick, the robot target holds
///   (the drives settle on the last target) and the mapper is re-anchored when good data returns (no jump);
/// - an IK-refused target (guard off) keeps the last reachable joint targets;
/// - dt <= 0 or non-finite: nothing moves, zero force.
/// Departure from the paper: the force is rendered from the pose the driven joints actually reach (FK),
/// not from the commanded pose, and the torque of the contact can be rendered too (torque_gain, 0 by
/// default as in the paper, whose Algorithm 2 line 27 sets a force only).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "robossis/contact/penalty_force.hpp"
#include "robossis/core/check.hpp"
#include "robossis/core/pose.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/spatial.hpp"
#include "robossis/device/haptic_device.hpp"
#include "robossis/robot/fk.hpp"
#include "robossis/robot/ik.hpp"
#include "robossis/robot/model.hpp"
#include "robossis/sim/joint_drive.hpp"
#include "robossis/teleop/mapper.hpp"

namespace robossis {

enum class LoopStatus : std::uint8_t {
  kOk,
  kNotStarted,     ///< start() was not called
  kInvalidDt,      ///< dt <= 0 or non-finite
  kDeviceError,    ///< read() failed or the device is in fault
  kStaleData,      ///< the sequence number did not advance
  kNonFiniteData,  ///< NaN/Inf pose or twist, or a non-rotation
  kIkRefused,      ///< the commanded pose has no valid IK (guard off): last joint targets kept
  kFkFailed,       ///< FK of the driven joints did not converge: last achieved pose kept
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
  }
  return "?";
}

struct HapticLoopConfig {
  PenaltyParameters penalty{};           ///< k, c of eq. 6-7 (paper: 1000 N/m, 10 N s/m)
  JointDriveParameters drive{};           ///< actuator drives (DriveMode::kIdeal for a kinematic robot)
  double force_gain = 1.0;                ///< device force = gain * R_FD^T F_F
  double torque_gain = 0.0;               ///< device torque = gain * R_FD^T tau_F (0: force only, as the paper)
  double command_lifetime = 0.005;        ///< [s] expiry = sample time + lifetime
  /// [s] the force rises linearly from 0 over this time after start() and after every recovery from bad
  /// data (CHAI3D's force rise; no force step into the hand). 0: off.
  double force_rise_time = 0.1;
  int clutch_button = 0;                  ///< button that engages the clutch; -1: none
  bool start_pose_is_home = true;         ///< robot starts at the model's home pose, else at `start_pose`
  Pose start_pose{};

  void validate() const {
    (void)PenaltyParameters::checked(penalty.stiffness, penalty.damping, penalty.angular_damping);
    drive.validate();
    ROBOSSIS_THROW_UNLESS(std::isfinite(force_gain) && force_gain >= 0, "force_gain = " << force_gain << "; expected >= 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(torque_gain) && torque_gain >= 0, "torque_gain = " << torque_gain << "; expected >= 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(command_lifetime) && command_lifetime > 0,
                          "command_lifetime = " << command_lifetime << " s; expected > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(force_rise_time) && force_rise_time >= 0,
                          "force_rise_time = " << force_rise_time << " s; expected >= 0");
    ROBOSSIS_THROW_UNLESS(clutch_button >= -1 && clutch_button < 32, "clutch_button = " << clutch_button << "; expected -1..31");
  }
};

/// The impedance the hand feels from the penalty law through the motion scale and the force gain,
/// k_dev = g s k and c_dev = g s c (anchors.md 3.4), against half the device's limits (CHAI3D's margin),
/// the limits scaled to the loop rate (a stiffness limit quoted at rated_rate_hz scales with the rate).
struct RenderedImpedance {
  double stiffness = 0.0, damping = 0.0;          ///< [N/m], [N*s/m] at the hand
  double stiffness_limit = 0.0, damping_limit = 0.0;  ///< 0.5 x device limits at the loop rate
  [[nodiscard]] bool ok() const noexcept { return stiffness <= stiffness_limit && damping <= damping_limit; }
};

[[nodiscard]] inline RenderedImpedance rendered_impedance(const HapticLoopConfig& c, const TeleopMapper& m,
                                                          const DeviceCapabilities& caps, double rate_hz = 1000.0) noexcept {
  RenderedImpedance r;
  r.stiffness = c.force_gain * m.scale() * c.penalty.stiffness;
  r.damping = c.force_gain * m.scale() * c.penalty.damping;
  const double f = caps.rated_rate_hz > 0 ? std::min(1.0, rate_hz / caps.rated_rate_hz) : 1.0;
  r.stiffness_limit = 0.5 * caps.max_linear_stiffness * f;
  r.damping_limit = 0.5 * caps.max_linear_damping;
  return r;
}

inline constexpr int kSnapshotMaxPairs = 8;

/// One box pair of the contact, as stored in the snapshot.
struct SnapshotPair {
  std::int16_t proximal = 0, distal = 0;
  bool colliding = false;
  double depth = 0.0;                     ///< [m]
  Vector3d normal = Vector3d::Zero();     ///< proximal -> distal, {F}
  Vector3d point = Vector3d::Zero();      ///< contact point estimate, {F}
};

/// Running totals since start().
struct LoopCounters {
  std::uint64_t ticks = 0;
  std::uint64_t linear_capped = 0, angular_capped = 0, capped = 0;  ///< ticks with a velocity cap active
  std::uint64_t guard = 0;            ///< ticks the workspace guard changed the target
  std::uint64_t ik_refusals = 0;      ///< ticks with an unreachable target (guard or IK)
  std::uint64_t clutched = 0;
  std::uint64_t stale = 0, non_finite = 0, device_errors = 0, fk_failures = 0;
  std::uint64_t force_saturated = 0, torque_saturated = 0;
  std::uint64_t contact = 0;          ///< ticks with at least one pair in contact
  std::uint64_t jumps = 0;            ///< device jumps rejected by the mapper
};

/// Everything one tick computed (trivially copyable Eigen fixed-size members only).
struct HapticSnapshot {
  std::uint64_t tick = 0;
  double time = 0.0;  ///< loop time [s] (sum of dt)
  double dt = 0.0;
  LoopStatus status = LoopStatus::kNotStarted;
  // device
  DeviceReading reading{};
  DeviceResult read_result = DeviceResult::kNotOpen;
  double device_dt = 0.0;  ///< [s] between this and the previous good sample (the mapper's dt)
  // mapper
  MapperOutput mapper{};
  bool clutched = false;
  // robot
  Pose X_FM_command{};                 ///< mapper target
  IkStatus ik_status = IkStatus::kOk;
  Vector6d q_target = Vector6d::Zero();  ///< (d1, theta1, d2, theta2, d3, theta3)
  Vector6d q = Vector6d::Zero(), qd = Vector6d::Zero(), effort = Vector6d::Zero();
  std::uint8_t drive_saturated = 0;
  Pose X_FM{};                         ///< achieved (FK of the driven joints)
  Twist V_F{};                         ///< achieved twist (finite difference)
  FkStatus fk_status = FkStatus::kConverged;
  double tracking_translation = 0.0;   ///< |P_cmd - P| [m]
  double tracking_rotation = 0.0;      ///< angle of R_cmd^T R [rad]
  // contact (Algorithm 2)
  int contact_count = 0;
  double max_depth = 0.0;
  Wrench spring_F{};                   ///< eq. 6, on the distal fragment, {F}, torque about the ring centre
  Wrench wrench_F{};                   ///< eq. 7
  int pair_count = 0;                  ///< stored pairs (<= kSnapshotMaxPairs)
  std::array<SnapshotPair, kSnapshotMaxPairs> pairs{};
  // device output
  Vector3d force_D_request = Vector3d::Zero(), torque_D_request = Vector3d::Zero();  ///< before saturation
  DeviceCommand command{};             ///< what was written (saturated)
  bool force_saturated = false, torque_saturated = false;
  double force_ramp = 1.0;             ///< factor of the force rise (1 once risen)
  DeviceResult write_result = DeviceResult::kNotOpen;
  LoopCounters counters{};
};

class HapticLoop {
 public:
  /// The model and device must outlive the loop. Throws InvalidArgument for a bad config.
  HapticLoop(const RobossisModel& model, HapticDevice& device, const TeleopMapper& mapper, const HapticLoopConfig& config = {})
      : model_(model), device_(device), mapper_(mapper), config_(config), drive_(config.drive), contact_(model.bones) {
    config_.validate();
    model_.validate();
    const DeviceCapabilities caps = device_.capabilities();
    max_force_ = caps.max_force;
    max_torque_ = caps.max_torque;
    update_guard_model_check();
  }

  /// Open the device if needed, enable forces, read a first sample and anchor the mapper there with the
  /// robot at its start pose. Throws InvalidArgument if the device gives no valid sample or the start pose
  /// is unreachable. Not real-time.
  void start() {
    if (device_.state() == DeviceState::kClosed) (void)device_.open();
    const DeviceResult e = device_.enable_forces(true);
    ROBOSSIS_THROW_UNLESS(e == DeviceResult::kOk, "HapticLoop::start: enable_forces failed (device state "
                                                      << to_string(device_.state()) << ", fault "
                                                      << to_string(device_.fault_reason()) << ")");
    DeviceReading r;
    const DeviceResult rr = device_.read(r);
    ROBOSSIS_THROW_UNLESS(rr == DeviceResult::kOk && valid(r), "HapticLoop::start: no valid first device sample");
    const Pose X0 = config_.start_pose_is_home ? model_.home() : config_.start_pose;
    ik(model_, X0.position, X0.rotation, ik_);
    ROBOSSIS_THROW_UNLESS(ik_.ok(), "HapticLoop::start: start pose [" << X0.position.transpose()
                                                                       << "] m is not reachable (IK " << to_string(ik_.status) << ")");
    mapper_.set_clutch(false);
    mapper_.reset(r.X_DH.position, r.X_DH.rotation, X0.position, X0.rotation);
    drive_.reset(ik_.q());
    psi_ = ik_.passive_angles;
    snap_ = HapticSnapshot{};
    snap_.reading = r;
    snap_.read_result = rr;
    snap_.X_FM_command = X0;
    snap_.X_FM = X0;
    snap_.q_target = ik_.q();
    snap_.q = ik_.q();
    snap_.status = LoopStatus::kOk;
    counters_ = LoopCounters{};
    last_sequence_ = r.sequence;
    last_time_ = r.time;
    time_ = 0.0;
    good_since_ = 0.0;
    reanchor_ = false;
    started_ = true;
    write_zero(r.time);
  }

  /// One cycle. Noexcept, no heap allocation.
  const HapticSnapshot& tick(double dt) noexcept {
    HapticSnapshot& s = snap_;
    s.dt = dt;
    s.force_saturated = s.torque_saturated = false;
    s.force_D_request.setZero();
    s.torque_D_request.setZero();
    if (!started_) {
      s.status = LoopStatus::kNotStarted;
      return s;
    }
    if (!(dt > 0.0) || !std::isfinite(dt)) {
      s.status = LoopStatus::kInvalidDt;
      s.write_result = write_zero(s.reading.time);
      return s;
    }
    ++s.tick;
    ++counters_.ticks;
    time_ += dt;
    s.time = time_;

    // 1. device (Algorithm 1 lines 8-9)
    DeviceReading r;
    s.read_result = device_.read(r);
    LoopStatus status = LoopStatus::kOk;
    bool good = true;
    if (s.read_result != DeviceResult::kOk || r.state == DeviceState::kFault) {
      status = LoopStatus::kDeviceError;
      ++counters_.device_errors;
      good = false;
    } else if (r.sequence == last_sequence_) {
      status = LoopStatus::kStaleData;
      ++counters_.stale;
      good = false;
    } else if (!valid(r)) {
      status = LoopStatus::kNonFiniteData;
      ++counters_.non_finite;
      good = false;
    }
    s.reading = r;
    s.mapper.status = MapperStatus::kOk;
    s.mapper.linear_capped = s.mapper.angular_capped = false;
    if (good) {
      // 2. mapper (eq. 1-2, lines 10-16)
      const double ddt = r.time - last_time_;
      s.device_dt = ddt;
      last_sequence_ = r.sequence;
      last_time_ = r.time;
      if (reanchor_) {
        mapper_.reanchor(r.X_DH.position, r.X_DH.rotation);
        reanchor_ = false;
        good_since_ = time_;
        s.mapper = MapperOutput{};
        s.mapper.robot_position = mapper_.robot_position();
        s.mapper.robot_rotation = mapper_.robot_rotation();
        s.mapper.status = MapperStatus::kOk;
      } else {
        mapper_.set_clutch(config_.clutch_button >= 0 && r.button(config_.clutch_button));
        s.mapper = mapper_.step(r.X_DH.position, r.X_DH.rotation, r.V_D, ddt);
      }
      s.clutched = mapper_.clutched();
      if (s.clutched) ++counters_.clutched;
      if (s.mapper.linear_capped) ++counters_.linear_capped;
      if (s.mapper.angular_capped) ++counters_.angular_capped;
      if (s.mapper.linear_capped || s.mapper.angular_capped) ++counters_.capped;
      if (s.mapper.status == MapperStatus::kJumpRejected) ++counters_.jumps;
      if (s.mapper.guarded()) {
        ++counters_.guard;
        ++counters_.ik_refusals;
      }
      s.X_FM_command = {s.mapper.robot_position, s.mapper.robot_rotation};
      // 3. IK (line 17)
      if (!s.mapper.refused()) {
        // The guard already solved the IK of this very target when it accepted it (same model).
        if (mapper_.guard_version() != guard_version_) update_guard_model_check();
        const IkResult* g = mapper_.last_target_ik();
        if (g != nullptr && guard_model_is_ours_) {
          ik_ = *g;
        } else {
          ik(model_, s.X_FM_command.position, s.X_FM_command.rotation, ik_);
        }
        s.ik_status = ik_.status;
        if (ik_.ok()) {
          s.q_target = ik_.q();
        } else {
          status = LoopStatus::kIkRefused;
          ++counters_.ik_refusals;
        }
      }
    } else {
      reanchor_ = true;  // hold; re-anchor on the next good sample
    }

    // 4. drives (lines 18-19) and FK of the driven joints
    drive_.step(s.q_target, dt);
    const JointDriveState& js = drive_.state();
    s.q = js.q;
    s.qd = js.qd;
    s.effort = js.effort;
    s.drive_saturated = js.saturated;
    const Vector3d lengths(js.q[0], js.q[2], js.q[4]), angles(js.q[1], js.q[3], js.q[5]);
    fk(model_, lengths, angles, psi_, fk_);
    s.fk_status = fk_.status;
    const Pose X_prev = s.X_FM;
    if (fk_.status == FkStatus::kConverged || fk_.status == FkStatus::kJointLimit) {
      psi_ = fk_.passive_angles;
      s.X_FM = fk_.pose();
    } else {
      if (status == LoopStatus::kOk) status = LoopStatus::kFkFailed;
      ++counters_.fk_failures;
    }
    s.V_F.linear = (s.X_FM.position - X_prev.position) / dt;
    s.V_F.angular = so3_log(Matrix3d(s.X_FM.rotation * X_prev.rotation.transpose())) / dt;
    s.tracking_translation = (s.X_FM_command.position - s.X_FM.position).norm();
    s.tracking_rotation = so3_log(Matrix3d(s.X_FM_command.rotation.transpose() * s.X_FM.rotation)).norm();

    // 5. contact and force (Algorithm 2, eq. 6-7)
    compute_bone_contact(model_.bones, config_.penalty, s.X_FM, s.V_F, contact_);
    s.contact_count = static_cast<int>(contact_.contact_count);
    s.max_depth = contact_.max_depth;
    s.spring_F = contact_.spring_F;
    s.wrench_F = contact_.wrench_F;
    s.pair_count = static_cast<int>(std::min<std::size_t>(contact_.pairs.size(), kSnapshotMaxPairs));
    for (int i = 0; i < s.pair_count; ++i) {
      const PairContact& pc = contact_.pairs[static_cast<std::size_t>(i)];
      SnapshotPair& sp = s.pairs[static_cast<std::size_t>(i)];
      sp.proximal = static_cast<std::int16_t>(pc.proximal);
      sp.distal = static_cast<std::int16_t>(pc.distal);
      sp.colliding = pc.contact.colliding;
      sp.depth = pc.contact.depth;
      sp.normal = pc.contact.normal;
      sp.point = pc.contact.point;
    }
    if (s.contact_count > 0) ++counters_.contact;

    // 6. back to the device, saturate, write (line 27)
    DeviceCommand c;
    if (good) {
      s.force_D_request = config_.force_gain * mapper_.to_device(contact_.wrench_F.force);
      s.torque_D_request = config_.torque_gain * mapper_.to_device(contact_.wrench_F.torque);
      if (s.force_D_request.allFinite() && s.torque_D_request.allFinite()) {
        c.force_D = s.force_D_request;
        c.torque_D = s.torque_D_request;
        s.force_saturated = saturate(c.force_D, max_force_);
        s.torque_saturated = saturate(c.torque_D, max_torque_);
      }
      s.force_ramp = config_.force_rise_time > 0 ? std::min(1.0, (time_ - good_since_) / config_.force_rise_time) : 1.0;
      c.force_D *= s.force_ramp;
      c.torque_D *= s.force_ramp;
      c.expiry = r.time + config_.command_lifetime;
    } else {
      c.expiry = s.reading.time;  // zero force; expires at once
      s.force_ramp = 0.0;
    }
    if (s.force_saturated) ++counters_.force_saturated;
    if (s.torque_saturated) ++counters_.torque_saturated;
    s.command = c;
    s.write_result = device_.write(c);
    s.status = status;
    s.counters = counters_;
    return s;
  }

  [[nodiscard]] const HapticSnapshot& snapshot() const noexcept { return snap_; }
  [[nodiscard]] TeleopMapper& mapper() noexcept { return mapper_; }
  [[nodiscard]] const TeleopMapper& mapper() const noexcept { return mapper_; }
  [[nodiscard]] const HapticLoopConfig& config() const noexcept { return config_; }
  [[nodiscard]] const RobossisModel& model() const noexcept { return model_; }
  [[nodiscard]] HapticDevice& device() noexcept { return device_; }
  [[nodiscard]] const BoneContactData& contact() const noexcept { return contact_; }
  [[nodiscard]] bool started() const noexcept { return started_; }

 private:
  void update_guard_model_check() noexcept {
    guard_version_ = mapper_.guard_version();
    guard_model_is_ours_ = same_legs(mapper_.guard_model(), model_);
  }
  static bool same_legs(const RobossisModel& a, const RobossisModel& b) noexcept {
    for (std::size_t i = 0; i < 3; ++i) {
      const Leg& x = a.legs[i];
      const Leg& y = b.legs[i];
      if (x.base_anchor != y.base_anchor || x.platform_anchor != y.platform_anchor || x.frame != y.frame ||
          x.socket_rotation != y.socket_rotation || x.length.lower != y.length.lower || x.length.upper != y.length.upper ||
          x.active.lower != y.active.lower || x.active.upper != y.active.upper || x.passive.lower != y.passive.lower ||
          x.passive.upper != y.passive.upper || x.cone_limit != y.cone_limit)
        return false;
    }
    return true;
  }
  static bool valid(const DeviceReading& r) noexcept {
    return r.X_DH.position.allFinite() && is_rotation(r.X_DH.rotation, 1e-6) && r.V_D.is_finite();
  }
  static bool saturate(Vector3d& v, double max) noexcept {
    const double n = v.norm();
    if (n > max) {
      v *= max / n;
      return true;
    }
    return false;
  }
  DeviceResult write_zero(double time) noexcept {
    DeviceCommand c;
    c.expiry = time;
    return device_.write(c);
  }

  const RobossisModel& model_;
  HapticDevice& device_;
  TeleopMapper mapper_;
  HapticLoopConfig config_;
  JointDrive drive_;
  BoneContactData contact_;
  IkResult ik_{};
  FkResult fk_{};
  Vector3d psi_ = Vector3d::Zero();
  HapticSnapshot snap_{};
  LoopCounters counters_{};
  double max_force_ = 0.0, max_torque_ = 0.0;
  std::uint64_t last_sequence_ = 0, guard_version_ = 0;
  double last_time_ = 0.0, time_ = 0.0, good_since_ = 0.0;
  bool reanchor_ = false, started_ = false, guard_model_is_ours_ = false;
};

}  // namespace robossis
