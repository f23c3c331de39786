/// @file
/// One haptic-rate cycle of the teleoperated Robossis (paper Fig. 1; Algorithm 1 lines 7-21 then
/// Algorithm 2): read the device -> mapper (eq. 1-2) -> Robossis IK -> joint drives -> FK of the driven
/// joints -> distal boxes from the achieved pose -> SAT contact and penalty force (eq. 6-7) -> back to the
/// device frame through the registration (R_FD^T) -> [passivity controller] -> saturation to the device
/// capabilities (direction kept, with a status) -> force rise -> force-rate (slew) limit -> write, with an
/// expiry. HapticLoop::tick() is noexcept and allocates nothing (buffers are made in the constructor); every
/// quantity of the cycle is in the HapticSnapshot.
///
/// Quality layer (each configured in HapticLoopConfig and reported in the snapshot):
/// - contact: SAT axis coherence and the pop-through guard (on by default), optional Hunt-Crossley damping
///   (contact/contact_coherence.hpp); the per-pair memory is kept across ticks and reset by start();
/// - passivity controller on the device port (opt-in; loop/passivity_controller.hpp, step_delayed: the
///   observer integrates the force actually written over the handle displacement it produced);
/// - stability guard (loop/stability_guard.hpp) at construction, at start() and whenever the mapper's
///   motion scale or velocity cap changes (set_motion_scale(), or a change through mapper() detected in
///   tick): reported always, applied only with StabilityAction::kClamp, refused with kRefuse;
/// - force/torque-rate limit on what is written, after saturation and the force rise.
///
/// Safety behaviour (each tick, before anything moves; also a force rise after start and recoveries):
/// - the device read fails or reports a fault, the sequence number did not advance or went backwards
///   (stale), or the data is non-finite / not a rotation (a non-finite sample time is a device error,
///   latched like one, and no command ever expires at it): the force written is zero in that same tick,
///   the robot target holds (the drives settle on the last target) and the mapper is re-anchored when good
///   data returns (no jump);
/// - latched loop fault: a device error or fault (latch_device_faults, default on), or a sequence
///   number that has not advanced for longer than stale_timeout, latches: every tick writes zero force, the
///   robot holds, LoopStatus::kFaultLatched with the reason in snapshot.latched_fault, and it stays so when
///   the device comes back, until reenable() (not real-time) re-anchors the mapper without moving the robot.
///   A shorter freeze and non-finite data keep the automatic recovery above;
/// - force enable wait (CHAI3D): after start() and reenable(), the force rise does not begin while the
///   requested device force is above force_enable_threshold (zero is written meanwhile,
///   snapshot.force_waiting), so enabling with the hand pressed into the bone gives no force step; an
///   automatic recovery from a short glitch only rises again (no wait: the hand would sink into the bone);
/// - an IK-refused target (guard off) keeps the last reachable joint targets;
/// - dt <= 0, dt > kMaxTickDt or non-finite: nothing moves, zero force (the snapshot's command is that zero);
/// - the joint drives stop at the joint limits (snapshot.drive_limited, counters.drive_limited);
/// - these zero writes bypass the slew limit: safety beats smoothness.
/// Departure from the paper: the force is rendered from the pose the driven joints actually reach (FK),
/// not from the commanded pose, and the torque of the contact can be rendered too (torque_gain, 0 by
/// default as in the paper, whose Algorithm 2 line 27 sets a force only).
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>

#include "robossis/contact/contact_coherence.hpp"
#include "robossis/contact/penalty_force.hpp"
#include "robossis/core/check.hpp"
#include "robossis/core/pose.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/spatial.hpp"
#include "robossis/device/haptic_device.hpp"
#include "robossis/loop/joint_drive.hpp"
#include "robossis/loop/passivity_controller.hpp"
#include "robossis/loop/stability_guard.hpp"
#include "robossis/robot/fk.hpp"
#include "robossis/robot/ik.hpp"
#include "robossis/robot/model.hpp"
#include "robossis/teleop/mapper.hpp"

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

/// Inputs of the stability guard that the loop cannot know by itself (see StabilityGuardInput).
struct LoopStabilitySettings {
  /// Default kWarn: the paper's k = 1000 N/m, c = 10 N s/m at s = 0.5 already fail the sampled-data bound
  /// against the sigma.7's estimated physical damping (|B_dev| = 5 > b = 0.5 N s/m), so clamping by default
  /// would silently change the paper's force law; the loop reports it instead.
  StabilityAction action = StabilityAction::kWarn;
  double rate_hz = 1000.0;          ///< nominal loop rate for the bounds (T = 1 / rate)
  double delay = 0.0;               ///< [s] extra pure delay t_d between the sample and the force
  double physical_damping = -1.0;   ///< b [N s/m]; < 0: estimated from the device capabilities
  double safety = 0.9;              ///< clamped values are safety x the limit
  double tunnelling_fraction = 0.1; ///< v_max T must stay below this fraction of the smallest half extent

  void validate() const {
    ROBOSSIS_THROW_UNLESS(std::isfinite(rate_hz) && rate_hz > 0, "stability.rate_hz = " << rate_hz << " Hz; expected > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(delay) && delay >= 0, "stability.delay = " << delay << " s; expected >= 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(physical_damping),
                          "stability.physical_damping = " << physical_damping << " N s/m; expected finite (< 0: estimated)");
    ROBOSSIS_THROW_UNLESS(std::isfinite(safety) && safety > 0 && safety <= 1,
                          "stability.safety = " << safety << "; expected 0 < safety <= 1");
    ROBOSSIS_THROW_UNLESS(std::isfinite(tunnelling_fraction) && tunnelling_fraction > 0 && tunnelling_fraction <= 1,
                          "stability.tunnelling_fraction = " << tunnelling_fraction << "; expected 0 < value <= 1");
    ROBOSSIS_THROW_UNLESS(action == StabilityAction::kWarn || action == StabilityAction::kClamp || action == StabilityAction::kRefuse,
                          "stability.action = " << static_cast<int>(action) << "; expected warn, clamp or refuse");
  }
};

/// [s] largest dt tick() accepts (a larger one is LoopStatus::kInvalidDt: nothing moves, zero force). The
/// loop runs at 1-4 kHz; 0.1 s is 100 periods at 1 kHz, far beyond any scheduling hiccup, and beyond it the
/// mapper's velocity cap and the contact force (a penetration step of v dt) no longer describe one cycle.
inline constexpr double kMaxTickDt = 0.1;

struct HapticLoopConfig {
  PenaltyParameters penalty{};           ///< k, c of eq. 6-7 (paper: 1000 N/m, 10 N s/m)
  JointDriveParameters drive{};           ///< actuator drives (DriveMode::kIdeal for a kinematic robot)
  double force_gain = 1.0;                ///< device force = gain * R_FD^T F_F
  double torque_gain = 0.0;               ///< device torque = gain * R_FD^T tau_F (0: force only, as the paper)
  double command_lifetime = 0.005;        ///< [s] expiry = sample time + lifetime
  /// [s] the force rises linearly from 0 over this time after start(), reenable() and every recovery from
  /// bad data, once the enable wait below has ended (CHAI3D's force rise; no force step into the hand). 0: off.
  double force_rise_time = 0.1;
  /// [N] force enable wait (CHAI3D's wait-for-small-force): after start() and reenable() (not after an
  /// automatic recovery) the rise begins only once |requested device force| <= this; until then zero is written
  /// (snapshot.force_waiting). 0: no wait. Default 1 N: CHAI3D uses 0.2 N for a free-space tool; ours starts
  /// with the fragment wherever the robot stands, and 1 N (1 mm into the paper's k = 1000 N/m at the hand)
  /// is a touch, not a push, while a hand resting in contact at enable (several N) is kept waiting.
  double force_enable_threshold = 1.0;
  /// [s] a sequence number that has not advanced for longer than this latches the loop fault (LoopFault::
  /// kStale; a shorter freeze zeroes those ticks and recovers on its own). Default 20 ms: 20 device periods
  /// at 1 kHz, so a late USB frame or two never latches, and below the DHD watchdog figure CHAI3D sets
  /// (~32 ms; docs/teleoperation.md, "Rendering bounds"), so the loop notices a dead link before the device
  /// does. +inf: never latches.
  double stale_timeout = 0.02;
  /// A device error or fault (read fails, DeviceState::kFault, disconnect) latches the loop fault at once
  /// (default: recovery needs an explicit re-enable). false: zero that tick, recover on good data.
  bool latch_device_faults = true;
  /// [N/s] largest change of the written force per second, |F(n) - F(n-1)| <= rate dt (after saturation
  /// and the force rise; zero-force writes on faults bypass it). 0: off. Default 4000 N/s = 4 N per 1 ms
  /// tick, about OpenHaptics' software force-impulse limit (~4 N, [OpenHaptics]): it only catches kicks.
  /// Contact at the velocity cap changes the force by at most k v dt + c v per tick (the damping step at
  /// onset): 0.05 + 0.5 N with the paper's k, c at 5 cm/s; the force rise adds at most 12 N / 0.1 s =
  /// 0.12 N per tick. So normal rendering is untouched.
  double force_rate_limit = 4000.0;
  /// [N m/s] the same for the torque. Default 70 N m/s: the force limit scaled by the sigma.7's
  /// torque / force ratio (0.2 N m / 12 N). 0: off.
  double torque_rate_limit = 70.0;
  /// Contact quality (contact/contact_coherence.hpp). Default: coherence and the pop-through guard on,
  /// Hunt-Crossley off. Coherence only acts on ticks where plain SAT's winning axis changes (else the force
  /// is bit for bit eq. 6-7) and the guard only beyond half a box deep, where plain SAT pushes the fragment
  /// through; in haptic_quality_report's sweeps they cut axis changes 602 -> 31 and normal flips 15 -> 12,
  /// and they leave the paper's force law as it is.
  ContactQualityOptions contact_quality = ContactQualityOptions::coherent();
  /// Passivity observer/controller on the device port (translation; opt-in because it changes the force
  /// whenever the observed energy goes negative).
  bool passivity_control = false;
  PassivityControllerParameters passivity{};
  LoopStabilitySettings stability{};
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
    ROBOSSIS_THROW_UNLESS(std::isfinite(force_enable_threshold) && force_enable_threshold >= 0,
                          "force_enable_threshold = " << force_enable_threshold << " N; expected >= 0 (0: no wait)");
    ROBOSSIS_THROW_UNLESS(!std::isnan(stale_timeout) && stale_timeout > 0,
                          "stale_timeout = " << stale_timeout << " s; expected > 0 (inf: never latch)");
    ROBOSSIS_THROW_UNLESS(std::isfinite(force_rate_limit) && force_rate_limit >= 0,
                          "force_rate_limit = " << force_rate_limit << " N/s; expected >= 0 (0: off)");
    ROBOSSIS_THROW_UNLESS(std::isfinite(torque_rate_limit) && torque_rate_limit >= 0,
                          "torque_rate_limit = " << torque_rate_limit << " N m/s; expected >= 0 (0: off)");
    contact_quality.validate();
    passivity.validate();
    stability.validate();
    ROBOSSIS_THROW_UNLESS(clutch_button >= -1 && clutch_button < 32, "clutch_button = " << clutch_button << "; expected -1..31");
  }
};

/// The impedance the hand feels from the penalty law through the motion scale and the force gain,
/// k_dev = g s k and c_dev = g s c (docs/teleoperation.md, "Rendering bounds"), against half the device's
/// limits (CHAI3D's margin) scaled to the loop rate (a stiffness limit quoted at rated_rate_hz scales with
/// the rate).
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
  std::int8_t axis = -1;                  ///< winning SAT axis (0-14), -1: no contact
  bool kept = false;                      ///< coherence kept the previous axis over plain SAT's argmin
  bool guarded = false;                   ///< the pop-through guard kept the previous normal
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
  std::uint64_t force_slew_limited = 0, torque_slew_limited = 0;  ///< ticks the rate limit changed the output
  std::uint64_t coherence_kept = 0, pop_through_guarded = 0;      ///< ticks with a pair kept / guarded
  std::uint64_t passivity_damped = 0;  ///< ticks the passivity controller added damping
  std::uint64_t stability_checks = 0;  ///< runs of the stability guard (start() and every scale/cap change)
  std::uint64_t stability_warnings = 0;  ///< runs whose bounds (or the tunnelling check) did not hold
  std::uint64_t fault_latches = 0;   ///< times a loop fault latched
  std::uint64_t latched_ticks = 0;   ///< ticks spent latched (the latching tick included)
  std::uint64_t reenables = 0;       ///< successful reenable() calls
  std::uint64_t force_wait_ticks = 0;  ///< ticks the force enable wait held the force at zero
  std::uint64_t drive_limited = 0;   ///< ticks a joint drive was stopped at its joint limit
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
  std::uint8_t drive_limited = 0;      ///< bit i: joint i (q order) was stopped at its joint limit this tick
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
  bool force_slew_limited = false, torque_slew_limited = false;  ///< the rate limit changed the output
  double force_ramp = 1.0;             ///< factor of the force rise (1 once risen)
  bool force_waiting = false;          ///< the enable wait held the force at zero (request above threshold)
  // latched loop fault (cleared by reenable() only)
  bool fault_latched = false;
  LoopFault latched_fault = LoopFault::kNone;
  FaultReason latched_device_reason = FaultReason::kNone;  ///< the device's reason when it latched
  double stale_time = 0.0;             ///< [s] loop time since the last sample with a new sequence number
  // passivity controller (zeros when off)
  double passivity_energy = 0.0;       ///< observed energy E [J] into the environment (< 0: it was active)
  double passivity_dissipated = 0.0;   ///< energy the controller's damping took out since start() [J]
  double passivity_alpha = 0.0;        ///< damping added this tick [N s/m]
  PassivityStatus passivity_status = PassivityStatus::kPassive;
  // stability guard (last run) and the penalty parameters in use
  StabilityGuardResult stability{};
  TunnellingCheck tunnelling{};
  double stability_scale = 0.0;        ///< motion scale the guard checked
  bool stability_clamped = false;      ///< kClamp applied the guard's k, c
  PenaltyParameters penalty{};         ///< k, c in use (config, or clamped)
  DeviceResult write_result = DeviceResult::kNotOpen;
  LoopCounters counters{};
};

class LoopRunner;

class HapticLoop {
 public:
  /// The model and device must outlive the loop. Throws InvalidArgument for a bad config, or (stability
  /// action kRefuse) when the stability guard refuses the configuration at the mapper's scale.
  HapticLoop(const RobossisModel& model, HapticDevice& device, const TeleopMapper& mapper, const HapticLoopConfig& config = {})
      : model_(model), device_(device), mapper_(mapper), config_(config), drive_(config.drive), contact_(model.bones),
        coherence_(model.bones), passivity_(config.passivity) {
    config_.validate();
    model_.validate();
    const DeviceCapabilities caps = device_.capabilities();
    caps.validate("HapticLoop: device capabilities");
    Vector6d lower, upper;
    for (int i = 0; i < 3; ++i) {
      const Leg& leg = model_.legs[static_cast<std::size_t>(i)];
      lower[2 * i] = leg.length.lower;
      upper[2 * i] = leg.length.upper;
      lower[2 * i + 1] = leg.active.lower;
      upper[2 * i + 1] = leg.active.upper;
    }
    drive_.set_limits(lower, upper);
    ROBOSSIS_THROW_UNLESS(drive_.max_step() >= kMaxTickDt,
                          "HapticLoop: drive.linear/rotary stiffness / inertia give a largest stable step of "
                              << drive_.max_step() << " s; expected at least kMaxTickDt = " << kMaxTickDt
                              << " s (stiffness / inertia <= " << std::pow(JointDrive::kMaxSubsteps * 0.25 / kMaxTickDt, 2)
                              << " s^-2)");
    max_force_ = caps.max_force;
    max_torque_ = caps.max_torque;
    const LoopStabilitySettings& st = config_.stability;
    guard_input_.rate_hz = st.rate_hz;
    guard_input_.stiffness = config_.penalty.stiffness;
    guard_input_.damping = config_.penalty.damping;
    guard_input_.force_gain = config_.force_gain;
    guard_input_.delay = st.delay;
    guard_input_.physical_damping = st.physical_damping;
    guard_input_.capabilities = caps;  // copied once here: tick() must not copy the name string
    guard_input_.safety = st.safety;
    guard_input_.policy = StabilityPolicy::kClamp;  // always ask for the clamped values; the action decides
    penalty_ = config_.penalty;
    refused_.status = LoopStatus::kRunnerActive;
    update_guard_model_check();
    run_stability_guard_or_throw("HapticLoop");
    copy_guard_state(snap_);
  }

  /// Open the device if needed, enable forces, read a first sample and anchor the mapper there with the
  /// robot at its start pose. Throws InvalidArgument if the device gives no valid sample or the start pose
  /// is unreachable, or (kRefuse) if the stability guard refuses. Not real-time.
  void start() {
    require_no_runner("HapticLoop::start");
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
    counters_ = LoopCounters{};
    run_stability_guard_or_throw("HapticLoop::start");
    mapper_.set_clutch(false);
    mapper_.reset(r.X_DH.position, r.X_DH.rotation, X0.position, X0.rotation);
    drive_.reset(ik_.q());
    psi_ = ik_.passive_angles;
    coherence_.reset();
    passivity_.reset();
    pc_position_ = r.X_DH.position;
    pc_observable_ = true;
    snap_ = HapticSnapshot{};
    snap_.reading = r;
    snap_.read_result = rr;
    snap_.X_FM_command = X0;
    snap_.X_FM = X0;
    snap_.q_target = ik_.q();
    snap_.q = ik_.q();
    snap_.status = LoopStatus::kOk;
    last_sequence_ = r.sequence;
    last_time_ = r.time;
    time_ = 0.0;
    good_since_ = 0.0;
    stale_for_ = 0.0;
    reanchor_ = false;
    latched_ = false;
    latched_fault_ = LoopFault::kNone;
    latched_reason_ = FaultReason::kNone;
    waiting_ = config_.force_enable_threshold > 0.0;
    started_ = true;
    snap_.write_result = write_zero(r.time);
    snap_.command = last_written_;
    copy_guard_state(snap_);
    snap_.counters = counters_;
  }

  /// One cycle of dt in (0, kMaxTickDt] seconds. Noexcept, no heap allocation. While a LoopRunner runs this
  /// loop it is refused (LoopStatus::kRunnerActive, nothing changes).
  const HapticSnapshot& tick(double dt) noexcept {
    if (runner_active_.load(std::memory_order_acquire)) return refused_;  // never written: no race between callers
    return step(dt);
  }

  /// True while a LoopRunner runs this loop (tick, start, reenable and set_motion_scale are refused).
  [[nodiscard]] bool runner_active() const noexcept { return runner_active_.load(std::memory_order_acquire); }

 private:
  friend class LoopRunner;
  const HapticSnapshot& step(double dt) noexcept {
    HapticSnapshot& s = snap_;
    s.dt = dt;
    s.force_saturated = s.torque_saturated = false;
    s.force_slew_limited = s.torque_slew_limited = false;
    s.force_waiting = false;
    s.force_D_request.setZero();
    s.torque_D_request.setZero();
    s.passivity_alpha = 0.0;
    s.passivity_status = PassivityStatus::kPassive;
    if (!started_) {
      s.status = LoopStatus::kNotStarted;
      return s;
    }
    if (!(dt > 0.0) || !(dt <= kMaxTickDt)) {
      s.status = LoopStatus::kInvalidDt;
      s.write_result = write_zero(last_finite_time());
      s.command = last_written_;  // what reached the device, not the previous tick's force
      return s;
    }
    ++s.tick;
    ++counters_.ticks;
    time_ += dt;
    s.time = time_;
    // The scale (or the cap) was changed through mapper(): re-run the guard (a few flops, no heap).
    if (mapper_.scale() != guard_input_.motion_scale || mapper_.max_linear_velocity() != guard_v_max_) {
      (void)run_stability_guard();
    }

    // 1. device (Algorithm 1 lines 8-9)
    DeviceReading r;
    s.read_result = device_.read(r);
    LoopStatus status = LoopStatus::kOk;
    bool good = true;
    const bool answered = s.read_result == DeviceResult::kOk && r.state != DeviceState::kFault;
    // Summed per tick (not a difference of loop times) so that its rounding does not grow with the session.
    stale_for_ = answered && r.sequence > last_sequence_ ? 0.0 : stale_for_ + dt;
    s.stale_time = stale_for_;
    if (latched_) {
      // Only reenable() clears it; the sequence is still followed so that reenable() can tell a fresh sample.
      good = false;
      if (answered) last_sequence_ = std::max(last_sequence_, r.sequence);
    } else if (!answered) {
      status = LoopStatus::kDeviceError;
      ++counters_.device_errors;
      good = false;
      if (config_.latch_device_faults) {
        const FaultReason why = r.fault != FaultReason::kNone ? r.fault : device_.fault_reason();
        const bool fault = s.read_result == DeviceResult::kFault || r.state == DeviceState::kFault;
        latch(why == FaultReason::kDisconnected ? LoopFault::kDisconnected : fault ? LoopFault::kDeviceFault : LoopFault::kDeviceError,
              why);
      }
    } else if (!std::isfinite(r.time)) {
      // The device clock is not a number: nothing it reports can be timed (mapper dt, command expiry), so
      // it is a device fault, not bad data of one sample.
      status = LoopStatus::kDeviceError;
      ++counters_.device_errors;
      good = false;
      last_sequence_ = std::max(last_sequence_, r.sequence);
      if (config_.latch_device_faults) latch(LoopFault::kDeviceFault, FaultReason::kNonFiniteData);
    } else if (r.sequence <= last_sequence_) {
      // Not advanced, or gone backwards (an old sample replayed, or a device that restarted its counter:
      // start() again): no fresh data either way.
      status = LoopStatus::kStaleData;
      ++counters_.stale;
      good = false;
      // 1 ns of slack: a timeout of a whole number of periods latches on the first tick past it, not one early
      // from the rounding of the sum.
      if (stale_for_ > config_.stale_timeout + 1e-9) latch(LoopFault::kStale, FaultReason::kStaleData);
    } else if (!valid(r)) {
      status = LoopStatus::kNonFiniteData;
      ++counters_.non_finite;
      last_sequence_ = r.sequence;  // it did advance: a freeze right after is stale, not a new sample
      good = false;
    }
    if (latched_) {
      status = LoopStatus::kFaultLatched;
      ++counters_.latched_ticks;
    }
    s.fault_latched = latched_;
    s.latched_fault = latched_fault_;
    s.latched_device_reason = latched_reason_;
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
        // No enable wait after an automatic recovery (only after start() and reenable()): a glitch of a
        // few ticks while the hand presses into the bone must not take the force away for as long as the
        // hand keeps pressing (the hand would sink into the bone); the rise alone re-applies it.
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
    s.drive_limited = js.limited;
    if (js.limited != 0) ++counters_.drive_limited;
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

    // 5. contact and force (Algorithm 2, eq. 6-7) with the quality options; the per-pair axis memory
    // carries over from the last tick (with all options off this is compute_bone_contact bit for bit).
    compute_bone_contact(model_.bones, penalty_, config_.contact_quality, s.X_FM, s.V_F, contact_, coherence_);
    s.contact_count = static_cast<int>(contact_.contact_count);
    s.max_depth = contact_.max_depth;
    s.spring_F = contact_.spring_F;
    s.wrench_F = contact_.wrench_F;
    s.pair_count = static_cast<int>(std::min<std::size_t>(contact_.pairs.size(), kSnapshotMaxPairs));
    bool kept = false, guarded = false;
    for (const PairCoherence& pc : coherence_.pairs) {
      kept = kept || pc.kept;
      guarded = guarded || pc.guarded;
    }
    for (int i = 0; i < s.pair_count; ++i) {
      const PairContact& pc = contact_.pairs[static_cast<std::size_t>(i)];
      const PairCoherence& ps = coherence_.pairs[static_cast<std::size_t>(i)];
      SnapshotPair& sp = s.pairs[static_cast<std::size_t>(i)];
      sp.proximal = static_cast<std::int16_t>(pc.proximal);
      sp.distal = static_cast<std::int16_t>(pc.distal);
      sp.colliding = pc.contact.colliding;
      sp.depth = pc.contact.depth;
      sp.normal = pc.contact.normal;
      sp.point = pc.contact.point;
      sp.axis = static_cast<std::int8_t>(pc.contact.colliding ? pc.contact.axis : -1);
      sp.kept = ps.kept;
      sp.guarded = ps.guarded;
    }
    if (s.contact_count > 0) ++counters_.contact;
    if (kept) ++counters_.coherence_kept;
    if (guarded) ++counters_.pop_through_guarded;

    // 6. back to the device, [passivity controller], saturate, force rise, slew limit, write (line 27)
    DeviceCommand c;
    if (good) {
      s.force_D_request = config_.force_gain * mapper_.to_device(contact_.wrench_F.force);
      s.torque_D_request = config_.torque_gain * mapper_.to_device(contact_.wrench_F.torque);
      if (stability_blocked_) {
        if (status == LoopStatus::kOk) status = LoopStatus::kStabilityRefused;  // zero force
      } else if (s.force_D_request.allFinite() && s.torque_D_request.allFinite()) {
        c.force_D = s.force_D_request;
        c.torque_D = s.torque_D_request;
        if (config_.passivity_control) {
          // Energy of the last interval: the force written then, over the handle motion since (one tick of
          // delay). Not observable right after bad data (the interval that ended in a bad sample is lost).
          const Vector3d applied = pc_observable_ ? last_written_.force_D : Vector3d::Zero();
          const Vector3d moved = pc_observable_ ? Vector3d(r.X_DH.position - pc_position_) : Vector3d::Zero();
          const PassivityOutput po = passivity_.step_delayed(applied, moved, c.force_D, r.V_D.linear, dt);
          c.force_D = po.force;
          s.passivity_alpha = po.alpha;
          s.passivity_status = po.status;
          if (po.alpha > 0.0) ++counters_.passivity_damped;
        }
        s.force_saturated = saturate(c.force_D, max_force_);
        s.torque_saturated = saturate(c.torque_D, max_torque_);
      } else {  // cannot happen for finite poses; never a NaN to the device, and never silently
        if (status == LoopStatus::kOk) status = LoopStatus::kNonFiniteData;
        ++counters_.non_finite;
      }
      pc_position_ = r.X_DH.position;
      pc_observable_ = true;
      // Enable wait: while the request is above the threshold the rise start moves along with the loop
      // time, so the rise runs from the last zero tick (!(<=): a NaN request keeps waiting).
      if (waiting_) {
        if (!(s.force_D_request.norm() <= config_.force_enable_threshold)) {
          good_since_ = time_;
          s.force_waiting = true;
          ++counters_.force_wait_ticks;
        } else {
          waiting_ = false;
        }
      }
      s.force_ramp = s.force_waiting ? 0.0
                     : config_.force_rise_time > 0 ? std::min(1.0, (time_ - good_since_) / config_.force_rise_time)
                                                   : 1.0;
      c.force_D *= s.force_ramp;
      c.torque_D *= s.force_ramp;
      // Slew limit last, from what was written last tick: the bound |dF| <= rate dt holds on the output
      // (a straight step toward a saturated target stays within the saturation ball).
      if (config_.force_rate_limit > 0)
        s.force_slew_limited = slew(c.force_D, last_written_.force_D, config_.force_rate_limit * dt);
      if (config_.torque_rate_limit > 0)
        s.torque_slew_limited = slew(c.torque_D, last_written_.torque_D, config_.torque_rate_limit * dt);
      c.expiry = r.time + config_.command_lifetime;
    } else {
      // Zero at once, not slewed down: safety beats smoothness (a stale or NaN sample means the force is
      // no longer grounded in where the hand is).
      c.expiry = last_finite_time();  // zero force; expires at once
      s.force_ramp = 0.0;
      pc_observable_ = false;
    }
    if (s.force_saturated) ++counters_.force_saturated;
    if (s.torque_saturated) ++counters_.torque_saturated;
    if (s.force_slew_limited) ++counters_.force_slew_limited;
    if (s.torque_slew_limited) ++counters_.torque_slew_limited;
    s.command = c;
    s.write_result = device_.write(c);
    last_written_ = c;
    s.passivity_energy = passivity_.energy();
    s.passivity_dissipated = passivity_.dissipated();
    copy_guard_state(s);
    s.status = status;
    s.counters = counters_;
    return s;
  }

 public:
  /// Change the mapper's motion scale and re-run the stability guard at once. Not real-time. Throws
  /// InvalidArgument for a bad scale, or (StabilityAction::kRefuse) for a scale the guard refuses, naming
  /// the values; then the previous scale is kept. A scale set through mapper() is detected by the next
  /// tick() instead (which cannot throw: under kRefuse it writes zero force, LoopStatus::kStabilityRefused).
  const StabilityGuardResult& set_motion_scale(double scale) {
    require_no_runner("HapticLoop::set_motion_scale");
    const double old = mapper_.scale();
    mapper_.set_scale(scale);
    if (!run_stability_guard() && config_.stability.action == StabilityAction::kRefuse) {
      const StabilityGuardResult bad = stability_;
      mapper_.set_scale(old);
      (void)run_stability_guard();
      ROBOSSIS_THROW_UNLESS(false, "HapticLoop::set_motion_scale: scale = "
                                       << scale << " refused by the stability guard (hand stiffness " << bad.hand_stiffness
                                       << " N/m, limit " << bad.stiffness_limit << "; passivity margin " << bad.passivity_margin
                                       << " N s/m, expected > 0); scale kept at " << old);
    }
    copy_guard_state(snap_);
    snap_.counters = counters_;
    return stability_;
  }

  /// Clear a latched loop fault (recovery needs an explicit re-enable). Not real-time: call it
  /// between ticks (not while a LoopRunner runs the loop). Enables the device forces if they are not on
  /// (this clears a device-level fault where the device allows it), reads one sample, which must be valid
  /// and newer than the last one a tick saw, and re-anchors the mapper there: the robot target stays where
  /// it held. Then the force enable wait and the force rise start again, from zero. Without a latch it does
  /// the same (a deliberate re-enable). If the driven joints give no pose (FK failed), the robot is put back
  /// at rest at its last achieved pose, the mapper's target with it. Throws InvalidArgument naming the
  /// latched reason and what is still wrong (a LoopRunner runs the loop, enable refused, read failed,
  /// device in fault, sequence not advancing, non-finite data or time, no IK at the last achieved pose);
  /// then the latch stays.
  void reenable() {
    require_no_runner("HapticLoop::reenable");
    ROBOSSIS_THROW_UNLESS(started_, "HapticLoop::reenable: the loop was not started; expected start() first");
    const char* latched = latched_ ? to_string(latched_fault_) : "none";
    if (device_.state() != DeviceState::kEnabled) {
      const DeviceResult e = device_.enable_forces(true);
      ROBOSSIS_THROW_UNLESS(e == DeviceResult::kOk, "HapticLoop::reenable: latched fault '"
                                                        << latched << "'; enable_forces failed (device state "
                                                        << to_string(device_.state()) << ", fault "
                                                        << to_string(device_.fault_reason()) << "); expected a working device");
    }
    DeviceReading r;
    const DeviceResult rr = device_.read(r);
    ROBOSSIS_THROW_UNLESS(rr == DeviceResult::kOk && r.state != DeviceState::kFault,
                          "HapticLoop::reenable: latched fault '" << latched << "'; the device read failed (state "
                                                                  << to_string(device_.state()) << ", fault "
                                                                  << to_string(device_.fault_reason())
                                                                  << "); expected a valid fresh sample");
    ROBOSSIS_THROW_UNLESS(r.sequence > last_sequence_, "HapticLoop::reenable: latched fault '"
                                                           << latched << "'; the device is still stale (sequence " << r.sequence
                                                           << " did not advance past " << last_sequence_
                                                           << "); expected a fresh sample with a larger sequence number "
                                                              "(start() again if the device restarted its counter)");
    ROBOSSIS_THROW_UNLESS(std::isfinite(r.time), "HapticLoop::reenable: latched fault '"
                                                     << latched << "'; the device sample time = " << r.time
                                                     << " s; expected a finite device clock");
    ROBOSSIS_THROW_UNLESS(valid(r), "HapticLoop::reenable: latched fault '"
                                        << latched << "'; the device sample is non-finite or not a rotation; expected a valid sample");
    // The driven joints must give a pose: after an FK failure the robot is put back (at rest) where it was
    // last achieved, and the mapper's target with it; if even that has no IK, only start() can recover.
    const bool robot_ok = drive_.state().q.allFinite() && drive_.state().qd.allFinite() &&
                          (snap_.fk_status == FkStatus::kConverged || snap_.fk_status == FkStatus::kJointLimit);
    if (!robot_ok) {
      const Pose X = snap_.X_FM;
      ik(model_, X.position, X.rotation, ik_);
      ROBOSSIS_THROW_UNLESS(ik_.ok(), "HapticLoop::reenable: latched fault '"
                                          << latched << "'; FK " << to_string(snap_.fk_status)
                                          << " and the last achieved pose [" << X.position.transpose() << "] m has no IK ("
                                          << to_string(ik_.status) << "); expected start() to restart from the start pose");
      mapper_.reset(r.X_DH.position, r.X_DH.rotation, X.position, X.rotation);
      drive_.reset(ik_.q());
      psi_ = ik_.passive_angles;
      snap_.q_target = ik_.q();
      snap_.q = ik_.q();
      snap_.qd.setZero();
      snap_.X_FM_command = X;
      snap_.fk_status = FkStatus::kConverged;
    }
    mapper_.reanchor(r.X_DH.position, r.X_DH.rotation);  // the robot target is not touched
    reanchor_ = false;
    last_sequence_ = r.sequence;
    last_time_ = r.time;
    stale_for_ = 0.0;
    latched_ = false;
    latched_fault_ = LoopFault::kNone;
    latched_reason_ = FaultReason::kNone;
    good_since_ = time_;
    waiting_ = config_.force_enable_threshold > 0.0;
    pc_position_ = r.X_DH.position;
    pc_observable_ = true;
    ++counters_.reenables;
    snap_.reading = r;
    snap_.read_result = rr;
    snap_.status = LoopStatus::kOk;
    snap_.fault_latched = false;
    snap_.latched_fault = LoopFault::kNone;
    snap_.latched_device_reason = FaultReason::kNone;
    snap_.stale_time = 0.0;
    snap_.force_ramp = 0.0;
    snap_.counters = counters_;
  }
  [[nodiscard]] bool fault_latched() const noexcept { return latched_; }
  [[nodiscard]] LoopFault latched_fault() const noexcept { return latched_fault_; }

  [[nodiscard]] const HapticSnapshot& snapshot() const noexcept { return snap_; }
  [[nodiscard]] TeleopMapper& mapper() noexcept { return mapper_; }
  [[nodiscard]] const TeleopMapper& mapper() const noexcept { return mapper_; }
  [[nodiscard]] const HapticLoopConfig& config() const noexcept { return config_; }
  [[nodiscard]] const RobossisModel& model() const noexcept { return model_; }
  [[nodiscard]] HapticDevice& device() noexcept { return device_; }
  [[nodiscard]] const BoneContactData& contact() const noexcept { return contact_; }
  [[nodiscard]] bool started() const noexcept { return started_; }
  /// Last stability-guard result and tunnelling check (also in every snapshot).
  [[nodiscard]] const StabilityGuardResult& stability() const noexcept { return stability_; }
  [[nodiscard]] const TunnellingCheck& tunnelling() const noexcept { return tunnelling_; }
  /// Penalty parameters in use (the config's, or the guard's clamp under StabilityAction::kClamp).
  [[nodiscard]] const PenaltyParameters& penalty() const noexcept { return penalty_; }
  [[nodiscard]] const PassivityController& passivity_controller() const noexcept { return passivity_; }

 private:
  // Runs the guard and the tunnelling check for the mapper's current scale and cap; applies the action.
  // Returns false when a bound does not hold. Noexcept, no heap (guard_input_ is prepared once).
  bool run_stability_guard() noexcept {
    guard_input_.motion_scale = mapper_.scale();
    guard_v_max_ = mapper_.max_linear_velocity();
    ++counters_.stability_checks;
    if (config_.force_gain > 0.0) {
      stability_ = evaluate_stability(guard_input_);
    } else {  // nothing is rendered: nothing to bound
      stability_ = StabilityGuardResult{};
      stability_.stiffness = guard_input_.stiffness;
      stability_.damping = guard_input_.damping;
    }
    tunnelling_ = evaluate_tunnelling(model_.bones, guard_v_max_, config_.stability.rate_hz, config_.stability.tunnelling_fraction);
    const bool ok = stability_.status == StabilityStatus::kOk && tunnelling_.ok;
    if (!ok) ++counters_.stability_warnings;
    penalty_ = config_.penalty;
    stability_clamped_ = false;
    if (config_.stability.action == StabilityAction::kClamp && stability_.status == StabilityStatus::kClamped) {
      penalty_.stiffness = stability_.stiffness;
      penalty_.damping = stability_.damping;
      stability_clamped_ = true;
    }
    stability_blocked_ = config_.stability.action == StabilityAction::kRefuse && !ok;
    return ok;
  }
  void run_stability_guard_or_throw(const char* where) {
    if (run_stability_guard() || config_.stability.action != StabilityAction::kRefuse) return;
    const StabilityGuardResult& r = stability_;
    ROBOSSIS_THROW_UNLESS(false, where << ": the stability guard refuses the configuration (stability.action = refuse): "
                                       << "motion scale " << guard_input_.motion_scale << ", hand stiffness "
                                       << r.hand_stiffness << " N/m (limit " << r.stiffness_limit << "), hand damping "
                                       << r.hand_damping << " N s/m (limit " << r.damping_limit << "), passivity margin "
                                       << r.passivity_margin << " N s/m (expected > 0); tunnelling step " << tunnelling_.step
                                       << " m vs " << config_.stability.tunnelling_fraction << " x smallest half extent "
                                       << tunnelling_.smallest_half_extent << " m");
  }
  void copy_guard_state(HapticSnapshot& s) const noexcept {
    s.stability = stability_;
    s.tunnelling = tunnelling_;
    s.stability_scale = guard_input_.motion_scale;
    s.stability_clamped = stability_clamped_;
    s.penalty = penalty_;
  }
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
  void require_no_runner(const char* where) const {
    ROBOSSIS_THROW_UNLESS(!runner_active(), where << ": a LoopRunner is running this loop; expected it stopped first");
  }
  // The device time of the last sample that had one (a zero command expires at once, never at NaN).
  [[nodiscard]] double last_finite_time() const noexcept {
    return std::isfinite(snap_.reading.time) ? snap_.reading.time : last_time_;
  }
  static bool valid(const DeviceReading& r) noexcept {
    return std::isfinite(r.time) && r.X_DH.position.allFinite() && is_rotation(r.X_DH.rotation, 1e-6) && r.V_D.is_finite();
  }
  static bool saturate(Vector3d& v, double max) noexcept {
    const double n = v.norm();
    if (n > max) {
      v *= max / n;
      return true;
    }
    return false;
  }
  // |v - prev| <= max_step, moving from prev straight toward v. Returns true when it limited.
  static bool slew(Vector3d& v, const Vector3d& prev, double max_step) noexcept {
    const Vector3d d = v - prev;
    const double n = d.norm();
    if (n > max_step) {
      v = prev + (max_step / n) * d;
      return true;
    }
    return false;
  }
  void latch(LoopFault why, FaultReason device_reason) noexcept {
    latched_ = true;
    latched_fault_ = why;
    latched_reason_ = device_reason;
    ++counters_.fault_latches;
  }
  DeviceResult write_zero(double time) noexcept {
    DeviceCommand c;
    c.expiry = time;
    last_written_ = c;
    return device_.write(c);
  }

  const RobossisModel& model_;
  HapticDevice& device_;
  TeleopMapper mapper_;
  HapticLoopConfig config_;
  JointDrive drive_;
  BoneContactData contact_;
  ContactCoherenceState coherence_;
  PassivityController passivity_;
  StabilityGuardInput guard_input_{};
  StabilityGuardResult stability_{};
  TunnellingCheck tunnelling_{};
  PenaltyParameters penalty_{};
  DeviceCommand last_written_{};
  Vector3d pc_position_ = Vector3d::Zero();  // handle position at the last good sample (passivity observer)
  IkResult ik_{};
  FkResult fk_{};
  Vector3d psi_ = Vector3d::Zero();
  HapticSnapshot snap_{};
  HapticSnapshot refused_{};  // what tick() returns while a LoopRunner runs the loop (set once, constructor)
  std::atomic<bool> runner_active_{false};  // set and cleared by LoopRunner (start/stop)
  LoopCounters counters_{};
  double max_force_ = 0.0, max_torque_ = 0.0, guard_v_max_ = 0.0;
  std::uint64_t last_sequence_ = 0, guard_version_ = 0;
  double last_time_ = 0.0, time_ = 0.0, good_since_ = 0.0, stale_for_ = 0.0;
  LoopFault latched_fault_ = LoopFault::kNone;
  FaultReason latched_reason_ = FaultReason::kNone;
  bool reanchor_ = false, started_ = false, guard_model_is_ours_ = false, latched_ = false, waiting_ = false;
  bool stability_clamped_ = false, stability_blocked_ = false, pc_observable_ = false;
};

}  // namespace robossis
