/// @file
/// Incremental, velocity-capped leader -> follower mapping: the sigma.7 handle pose in {D} drives the
/// Robossis moving-ring target X_FM (paper section V.A, eq. 1-2, Algorithm 1 lines 8-16).
///
/// Two modes:
/// - `MapperMode::kPaper`: eq. 1-2 exactly. x in R^6 = [p; alpha, beta, gamma] (roll-pitch-yaw of
///   teleop/euler.hpp), x_RSR(t) = x_RSR(t-1) + (x_HC(t) - x_HC(t-1)) * S, with S = [S_v, S_w],
///   S_v = Max_v / |v| if |v| > Max_v else 1 (the same for w), applied to the linear and the angular
///   increment. |v|, |w| are the norms of the device twist when one is given (Algorithm 1 line 9), else of
///   the increments over dt. The Euler increment is wrapped to (-pi, pi]. Euler-angle differences are not
///   rotations: the robot's rotation increment depends on where the device is, and near beta = +-90 deg
///   it blows up (that is the paper's law, kept for comparison).
/// - `MapperMode::kSo3` (default): the rotation increment dR = R_t R_{t-1}^T (in {D}) as an axis-angle
///   vector phi = log(dR), registered, scaled, capped to Max_w dt and applied on the left,
///   R_robot <- exp(phi) R_robot; translation as eq. 1. Frame-invariant and free of gimbal lock.
/// Both: the increments are expressed in the robot frame by the registration R_FD (v_F = R_FD v_D), multiplied
/// by the motion scale (translation) and the rotation scale, per-axis locks zero components in {F}, and the caps
/// apply to the resulting robot speed (departure for scale != 1: the paper has no separate scale and caps
/// the device speed; with scale = 1 the two agree).
///
/// Clutch: while engaged the target holds and the device anchor follows the device, so releasing it
/// causes no jump. Workspace guard: a target whose IK status is not ok is never returned; the mapper holds
/// the last reachable target (kHold) or moves to the boundary point along the increment (kBoundary,
/// bisection on the fraction of the increment) and says so in the status.
///
/// A step runs as passes, each in its own header: the input check (teleop/mapper_input.hpp), the device
/// increment since the anchor (mapper_increment.hpp, device_anchor.hpp), its velocity cap (velocity_cap.hpp),
/// the target it leads to (mapper_target.hpp) and the workspace guard (workspace_guard.hpp); the settings and
/// the checks of their setters are in mapper_settings.hpp.
///
/// Python: `TeleopMapper(max_linear_velocity, max_angular_velocity, scale=1.0, mode="so3" | "paper")`,
/// `mapper.reset(device_position, device_rotation, robot_position, robot_rotation)`,
/// `mapper.step(device_position, device_rotation, dt)` -> `(robot_position, robot_rotation)` (the binding
/// returns MapperOutput::robot_position and ::robot_rotation).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "robossis/core/check.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/spatial.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"
#include "robossis/robot/ik.hpp"
#include "robossis/robot/model.hpp"
#include "robossis/teleop/device_anchor.hpp"
#include "robossis/core/euler.hpp"
#include "robossis/teleop/mapper_increment.hpp"
#include "robossis/teleop/mapper_input.hpp"
#include "robossis/teleop/mapper_mode.hpp"
#include "robossis/teleop/mapper_output.hpp"
#include "robossis/teleop/mapper_settings.hpp"
#include "robossis/teleop/mapper_status.hpp"
#include "robossis/teleop/mapper_target.hpp"
#include "robossis/teleop/velocity_cap.hpp"
#include "robossis/teleop/workspace_guard.hpp"

namespace robossis {

class TeleopMapper {
 public:
  /// Caps [m/s], [rad/s] > 0 (may be +inf: no cap), motion scale in (0, kTeleopMaxScale]. Throws
  /// InvalidArgument otherwise.
  TeleopMapper(double max_linear_velocity, double max_angular_velocity, double scale = 1.0,
               MapperMode mode = MapperMode::kSo3) {
    set_max_velocities(max_linear_velocity, max_angular_velocity);
    set_scale(scale);
    settings_.mode = mode;
  }
  /// Python-style mode name: "so3" or "paper".
  TeleopMapper(double max_linear_velocity, double max_angular_velocity, double scale, const std::string& mode)
      : TeleopMapper(max_linear_velocity, max_angular_velocity, scale, mapper_mode_from_string(mode)) {}

  // ---- configuration (API boundary: throws InvalidArgument) ------------------------------------------------
  void set_max_velocities(double max_linear_velocity, double max_angular_velocity) {
    validate_max_velocities(max_linear_velocity, max_angular_velocity);
    settings_.max_linear_velocity = max_linear_velocity;
    settings_.max_angular_velocity = max_angular_velocity;
  }
  /// Motion scale of the translation: robot increment = scale * registered device increment. Changing it
  /// never moves the robot (the mapping is incremental).
  void set_scale(double scale) {
    validate_mapper_scale(scale, "scale");
    settings_.scale = scale;
  }
  /// Scale of the rotation increment (default 1: the surgeon's rotations are reproduced 1:1), at most
  /// kTeleopMaxScale.
  void set_rotation_scale(double scale) {
    validate_mapper_scale(scale, "rotation_scale");
    settings_.rotation_scale = scale;
  }
  /// Switching modes never moves the robot: the paper-mode angles are re-read from the current poses.
  void set_mode(MapperMode mode) noexcept {
    settings_.mode = mode;
    robot_.rpy = rpy_from_rotation(robot_.rotation);
    if (reset_) reanchor(anchor_.position, anchor_.rotation);
  }
  /// Registration R_FD: device directions in the robot frame (v_F = R_FD v_D). Forces go back with R_FD^T.
  void set_registration(const Matrix3d& R_FD) {
    validate_rotation(R_FD, "registration R_FD");
    settings_.R_FD = R_FD;
    if (reset_) reanchor(anchor_.position, anchor_.rotation);  // paper mode keeps registered rpy
  }
  /// Reject band (docs/teleoperation.md, "Rendering bounds"): a device increment faster than `speed` [m/s,
  /// device side] is taken as a discontinuity (tracking jump, resume after a dropout): the robot holds and
  /// the mapper re-anchors (kJumpRejected). Default +inf (off).
  void set_jump_threshold(double speed) {
    validate_jump_threshold(speed);
    settings_.jump_speed = speed;
  }
  [[nodiscard]] double jump_threshold() const noexcept { return settings_.jump_speed; }
  /// Bit mask of AxisLock values (components in {F}).
  void set_locks(std::uint8_t mask) noexcept {
    settings_.locks = static_cast<std::uint8_t>(mask & (kLockTranslation | kLockRotation));
  }
  /// Workspace guard with the robot's IK (the model is copied). kOff disables it.
  void set_workspace_guard(const RobossisModel& model, WorkspaceGuardMode mode) { guard_.set(model, mode); }
  void disable_workspace_guard() noexcept { guard_.disable(); }

  /// Anchor the mapping: the robot target becomes (robot_position, robot_rotation) and the device's next
  /// increments are measured from (device_position, device_rotation). Throws InvalidArgument on non-finite
  /// input, non-rotations, or (guard on) an unreachable robot pose.
  void reset(const Vector3d& device_position, const Matrix3d& device_rotation, const Vector3d& robot_position,
             const Matrix3d& robot_rotation) {
    ROBOSSIS_THROW_UNLESS(device_position.allFinite(),
                          "device_position = [" << device_position.transpose() << "]; expected finite values in m");
    ROBOSSIS_THROW_UNLESS(robot_position.allFinite(),
                          "robot_position = [" << robot_position.transpose() << "]; expected finite values in m");
    validate_rotation(device_rotation, "device_rotation", kPoseInputRotationTolerance);
    validate_rotation(robot_rotation, "robot_rotation", kPoseInputRotationTolerance);
    if (guard_.on()) {
      const IkResult r = ik(guard_.model(), robot_position, robot_rotation);
      ROBOSSIS_THROW_UNLESS(r.ok(), "robot pose at reset (position ["
                                        << robot_position.transpose() << "] m) is not reachable: IK "
                                        << to_string(r.status) << "; expected a reachable pose with the guard on");
    }
    robot_.position = robot_position;
    robot_.rotation = orthonormalized(robot_rotation);
    robot_.rpy = rpy_from_rotation(robot_.rotation);
    reset_ = true;
    reanchor(device_position, device_rotation);
  }

  /// Measure the next increment from this device pose without moving the robot (after a clutch, a fault,
  /// a dropout). Ignored for non-finite input.
  void reanchor(const Vector3d& device_position, const Matrix3d& device_rotation) noexcept {
    anchor_.move_to(device_position, device_rotation, settings_.R_FD);
  }

  /// Clutch: engaged -> the robot holds, the anchor follows the device.
  void set_clutch(bool engaged) noexcept { clutch_ = engaged; }
  [[nodiscard]] bool clutched() const noexcept { return clutch_; }

  /// One step from the device pose; velocities are the increments over dt. Noexcept, no heap.
  MapperOutput step(const Vector3d& device_position, const Matrix3d& device_rotation, double dt) noexcept {
    MapperOutput out;
    step_impl(device_position, device_rotation, nullptr, dt, InputCheck::kCheck, out);
    return out;
  }
  /// Same with the device twist V_D (paper mode takes |v|, |w| from it, Algorithm 1 line 9; so3 mode caps
  /// the increments themselves and only checks that the twist is finite).
  MapperOutput step(const Vector3d& device_position, const Matrix3d& device_rotation, const Twist& device_twist,
                    double dt) noexcept {
    MapperOutput out;
    step_impl(device_position, device_rotation, &device_twist, dt, InputCheck::kCheck, out);
    return out;
  }
  /// The step with the twist for a sample the caller has already checked (is_valid_mapper_input is true:
  /// the haptic loop's sample gate checks every sample it accepts), written into `out`: the same result
  /// without checking the sample a second time at the haptic rate. Noexcept, no heap.
  void step_checked_input(const Vector3d& device_position, const Matrix3d& device_rotation, const Twist& device_twist,
                          double dt, MapperOutput& out) noexcept {
    step_impl(device_position, device_rotation, &device_twist, dt, InputCheck::kAlreadyChecked, out);
  }

  // ---- state -----------------------------------------------------------------------------------------------
  [[nodiscard]] const Vector3d& robot_position() const noexcept { return robot_.position; }
  [[nodiscard]] const Matrix3d& robot_rotation() const noexcept { return robot_.rotation; }
  [[nodiscard]] const Matrix3d& registration() const noexcept { return settings_.R_FD; }
  [[nodiscard]] double scale() const noexcept { return settings_.scale; }
  [[nodiscard]] double rotation_scale() const noexcept { return settings_.rotation_scale; }
  [[nodiscard]] double max_linear_velocity() const noexcept { return settings_.max_linear_velocity; }
  [[nodiscard]] double max_angular_velocity() const noexcept { return settings_.max_angular_velocity; }
  [[nodiscard]] MapperMode mode() const noexcept { return settings_.mode; }
  [[nodiscard]] std::uint8_t locks() const noexcept { return settings_.locks; }
  [[nodiscard]] const MapperSettings& settings() const noexcept { return settings_; }
  [[nodiscard]] WorkspaceGuardMode workspace_guard() const noexcept { return guard_.mode(); }
  /// The model the guard checks against (meaningful when workspace_guard() != kOff).
  [[nodiscard]] const RobossisModel& guard_model() const noexcept { return guard_.model(); }
  /// Incremented by every set_workspace_guard (lets a caller cache facts about guard_model()).
  [[nodiscard]] std::uint64_t guard_version() const noexcept { return guard_.version(); }
  [[nodiscard]] bool is_reset() const noexcept { return reset_; }
  /// The guard's IK of the target returned by the last step(), or nullptr when the guard is off or the
  /// target was not the one checked last (saves the caller a second IK).
  [[nodiscard]] const IkResult* last_target_ik() const noexcept { return guard_.accepted_target_ik(); }
  /// Device force [N] / torque [N*m] for a robot-frame one: R_FD^T f_F.
  [[nodiscard]] Vector3d to_device(const Vector3d& v_F) const noexcept { return settings_.R_FD.transpose() * v_F; }
  [[nodiscard]] Vector3d to_robot(const Vector3d& v_D) const noexcept { return settings_.R_FD * v_D; }

 private:
  enum class InputCheck : bool { kCheck, kAlreadyChecked };

  // A step in passes: refuse what cannot be mapped; hold on a clutch or a jump (re-anchored); the device
  // increment; its velocity cap (eq. 2); the target it leads to; the workspace guard; commit.
  void step_impl(const Vector3d& p, const Matrix3d& R, const Twist* twist, double dt, InputCheck check,
                 MapperOutput& out) noexcept {
    guard_.forget_target();
    out = MapperOutput{};
    out.robot_position = robot_.position;
    out.robot_rotation = robot_.rotation;
    out.status = refusal(p, R, twist, dt, check);
    if (out.status != MapperStatus::kOk) return;
    if (clutch_ || is_jump(p, dt)) {
      reanchor(p, R);
      out.status = clutch_ ? MapperStatus::kClutched : MapperStatus::kJumpRejected;
      return;
    }
    MapperIncrement inc = device_increment(settings_, anchor_, p, R);
    if (!inc.finite()) {  // finite poses whose scaled increment overflows (found by fuzz_mapper)
      out.status = MapperStatus::kInvalidInput;
      return;
    }
    cap_increment(settings_, twist, dt, inc, out);
    MapperTarget target = target_along(robot_, settings_.mode, 1.0, inc);
    if (!target.finite()) {  // finite increments whose sum with the target overflows
      out.status = MapperStatus::kInvalidInput;
      return;
    }
    out.status = MapperStatus::kOk;
    guard_.limit(robot_, settings_.mode, inc, target, out);
    commit(p, R, inc, target, out);
  }
  // kOk, or why the sample cannot be mapped at all (the target holds).
  MapperStatus refusal(const Vector3d& p, const Matrix3d& R, const Twist* twist, double dt,
                       InputCheck check) const noexcept {
    if (!reset_) return MapperStatus::kNotReset;
    if (!(dt > 0.0) || !std::isfinite(dt)) return MapperStatus::kInvalidDt;
    if (check == InputCheck::kCheck && !is_valid_mapper_input(p, R, twist)) return MapperStatus::kInvalidInput;
    return MapperStatus::kOk;
  }
  // A device increment faster than the jump threshold: a tracking jump, not a motion.
  bool is_jump(const Vector3d& p, double dt) const noexcept {
    return (p - anchor_.position).norm() > settings_.jump_speed * dt;
  }
  // The target becomes the robot's, the sample the next anchor (so3 mode does not need the angles:
  // set_mode re-reads them).
  void commit(const Vector3d& p, const Matrix3d& R, const MapperIncrement& inc, const MapperTarget& target,
              MapperOutput& out) noexcept {
    robot_.position = target.position;
    robot_.rotation = target.rotation;
    anchor_.position = p;
    anchor_.rotation = R;
    if (settings_.mode == MapperMode::kPaper) {
      robot_.rpy = target.rpy;
      anchor_.rpy = inc.device_rpy;
    }
    out.robot_position = robot_.position;
    out.robot_rotation = robot_.rotation;
    out.linear_increment = inc.linear;
    out.angular_increment = inc.angular;
  }

  MapperSettings settings_{};
  WorkspaceGuard guard_{};
  bool reset_ = false, clutch_ = false;
  MapperTarget robot_{};   // the target the last step returned
  DeviceAnchor anchor_{};  // where the next increment is measured from
};

}  // namespace robossis
