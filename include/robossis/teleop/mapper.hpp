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
/// Python: `TeleopMapper(max_linear_velocity, max_angular_velocity, scale=1.0, mode="so3" | "paper")`,
/// `mapper.reset(device_position, device_rotation, robot_position, robot_rotation)`,
/// `mapper.step(device_position, device_rotation, dt)` -> `(robot_position, robot_rotation)` (the binding
/// returns MapperOutput::robot_position and ::robot_rotation).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "robossis/core/check.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/spatial.hpp"
#include "robossis/core/types.hpp"
#include "robossis/robot/ik.hpp"
#include "robossis/robot/model.hpp"
#include "robossis/teleop/euler.hpp"

namespace robossis {

enum class MapperMode : std::uint8_t {
  kSo3,    ///< SO(3)-correct increments (default)
  kPaper,  ///< eq. 1-2 on [p; roll, pitch, yaw]
};

[[nodiscard]] inline const char* to_string(MapperMode m) noexcept { return m == MapperMode::kSo3 ? "so3" : "paper"; }

/// "so3" or "paper"; throws InvalidArgument otherwise.
[[nodiscard]] inline MapperMode mapper_mode_from_string(const std::string& s) {
  if (s == "so3") return MapperMode::kSo3;
  if (s == "paper") return MapperMode::kPaper;
  ROBOSSIS_THROW_UNLESS(false, "mapper mode = \"" << s << "\"; expected \"so3\" or \"paper\"");
  return MapperMode::kSo3;
}

enum class MapperStatus : std::uint8_t {
  kOk,             ///< the target followed the (possibly capped) increment
  kClutched,       ///< clutch engaged: target held, anchor follows the device
  kNotReset,       ///< reset() was never called: nothing to map from
  kInvalidDt,      ///< dt <= 0 or non-finite: step refused, target held
  kInvalidInput,   ///< device pose (or twist) non-finite or not a rotation, or a target that overflows: refused, held
  kGuardHeld,      ///< the target was unreachable (IK): the last reachable target is held
  kGuardBoundary,  ///< the target was unreachable: moved to the reachable boundary along the increment
  kJumpRejected,   ///< the device moved faster than the jump threshold (a tracking jump): re-anchored, held
};

[[nodiscard]] inline const char* to_string(MapperStatus s) noexcept {
  switch (s) {
    case MapperStatus::kOk: return "ok";
    case MapperStatus::kClutched: return "clutched";
    case MapperStatus::kNotReset: return "not reset";
    case MapperStatus::kInvalidDt: return "invalid dt";
    case MapperStatus::kInvalidInput: return "invalid device input";
    case MapperStatus::kGuardHeld: return "unreachable: held";
    case MapperStatus::kGuardBoundary: return "unreachable: boundary";
    case MapperStatus::kJumpRejected: return "device jump rejected";
  }
  return "?";
}

enum class WorkspaceGuardMode : std::uint8_t {
  kOff,       ///< targets are not checked
  kHold,      ///< an unreachable target is replaced by the last reachable one
  kBoundary,  ///< an unreachable target is replaced by the farthest reachable point along the increment
};

[[nodiscard]] inline const char* to_string(WorkspaceGuardMode g) noexcept {
  switch (g) {
    case WorkspaceGuardMode::kOff: return "off";
    case WorkspaceGuardMode::kHold: return "hold";
    case WorkspaceGuardMode::kBoundary: return "boundary";
  }
  return "?";
}

/// "off", "hold" or "boundary"; throws InvalidArgument otherwise.
[[nodiscard]] inline WorkspaceGuardMode workspace_guard_mode_from_string(const std::string& s) {
  if (s == "off") return WorkspaceGuardMode::kOff;
  if (s == "hold") return WorkspaceGuardMode::kHold;
  ROBOSSIS_THROW_UNLESS(s == "boundary", "guard mode = '" << s << "'; expected 'off', 'hold' or 'boundary'");
  return WorkspaceGuardMode::kBoundary;
}

/// Bits of TeleopMapper::set_locks: components in the robot frame {F} that do not move.
enum AxisLock : std::uint8_t {
  kLockNone = 0,
  kLockX = 1u << 0,
  kLockY = 1u << 1,
  kLockZ = 1u << 2,
  kLockRotX = 1u << 3,  ///< so3: axis-angle component about x of {F}; paper: alpha
  kLockRotY = 1u << 4,  ///< beta
  kLockRotZ = 1u << 5,  ///< gamma
  kLockTranslation = kLockX | kLockY | kLockZ,
  kLockRotation = kLockRotX | kLockRotY | kLockRotZ,
};

/// Result of one mapper step.
struct MapperOutput {
  Vector3d robot_position = Vector3d::Zero();      ///< target P of {M} in {F} [m]
  Matrix3d robot_rotation = Matrix3d::Identity();  ///< target R_FM
  Vector3d linear_increment = Vector3d::Zero();    ///< applied increment [m], in {F}
  Vector3d angular_increment = Vector3d::Zero();   ///< so3: applied axis-angle [rad] in {F}; paper: rpy increment
  double linear_scale = 1.0;    ///< S_v of eq. 2 (1 when below the cap)
  double angular_scale = 1.0;   ///< S_w of eq. 2
  bool linear_capped = false;   ///< S_v < 1
  bool angular_capped = false;  ///< S_w < 1
  double guard_fraction = 1.0;  ///< fraction of the increment the guard let through (1 when not triggered)
  IkStatus guard_ik = IkStatus::kOk;  ///< IK status of the refused target when the guard triggered
  MapperStatus status = MapperStatus::kNotReset;

  [[nodiscard]] bool ok() const noexcept { return status == MapperStatus::kOk; }
  [[nodiscard]] bool refused() const noexcept {
    return status == MapperStatus::kNotReset || status == MapperStatus::kInvalidDt || status == MapperStatus::kInvalidInput;
  }
  [[nodiscard]] bool guarded() const noexcept {
    return status == MapperStatus::kGuardHeld || status == MapperStatus::kGuardBoundary;
  }
};

/// Largest motion scale and rotation scale of TeleopMapper. A scale beyond it would turn sensor noise of the
/// device (micrometres) into robot jumps, and keeps scale * increment far from overflow.
inline constexpr double kTeleopMaxScale = 1e3;

class TeleopMapper {
 public:
  /// Caps [m/s], [rad/s] > 0 (may be +inf: no cap), motion scale in (0, kTeleopMaxScale]. Throws
  /// InvalidArgument otherwise.
  TeleopMapper(double max_linear_velocity, double max_angular_velocity, double scale = 1.0,
               MapperMode mode = MapperMode::kSo3) {
    set_max_velocities(max_linear_velocity, max_angular_velocity);
    set_scale(scale);
    mode_ = mode;
  }
  /// Python-style mode name: "so3" or "paper".
  TeleopMapper(double max_linear_velocity, double max_angular_velocity, double scale, const std::string& mode)
      : TeleopMapper(max_linear_velocity, max_angular_velocity, scale, mapper_mode_from_string(mode)) {}

  // ---- configuration (API boundary: throws InvalidArgument) ------------------------------------------------
  void set_max_velocities(double max_linear_velocity, double max_angular_velocity) {
    ROBOSSIS_THROW_UNLESS(max_linear_velocity > 0 && !std::isnan(max_linear_velocity),
                          "max_linear_velocity = " << max_linear_velocity << " m/s; expected > 0 (inf: no cap)");
    ROBOSSIS_THROW_UNLESS(max_angular_velocity > 0 && !std::isnan(max_angular_velocity),
                          "max_angular_velocity = " << max_angular_velocity << " rad/s; expected > 0 (inf: no cap)");
    max_v_ = max_linear_velocity;
    max_w_ = max_angular_velocity;
  }
  /// Motion scale of the translation: robot increment = scale * registered device increment. Changing it
  /// never moves the robot (the mapping is incremental).
  void set_scale(double scale) {
    ROBOSSIS_THROW_UNLESS(std::isfinite(scale) && scale > 0 && scale <= kTeleopMaxScale,
                          "scale = " << scale << "; expected 0 < scale <= " << kTeleopMaxScale);
    scale_ = scale;
  }
  /// Scale of the rotation increment (default 1: the surgeon's rotations are reproduced 1:1), at most
  /// kTeleopMaxScale.
  void set_rotation_scale(double scale) {
    ROBOSSIS_THROW_UNLESS(std::isfinite(scale) && scale > 0 && scale <= kTeleopMaxScale,
                          "rotation_scale = " << scale << "; expected 0 < rotation_scale <= " << kTeleopMaxScale);
    rotation_scale_ = scale;
  }
  /// Switching modes never moves the robot: the paper-mode angles are re-read from the current poses.
  void set_mode(MapperMode mode) noexcept {
    mode_ = mode;
    robot_rpy_ = rpy_from_rotation(robot_rotation_);
    if (reset_) reanchor(prev_device_position_, prev_device_rotation_);
  }
  /// Registration R_FD: device directions in the robot frame (v_F = R_FD v_D). Forces go back with R_FD^T.
  void set_registration(const Matrix3d& R_FD) {
    validate_rotation(R_FD, "registration R_FD");
    R_FD_ = R_FD;
    if (reset_) reanchor(prev_device_position_, prev_device_rotation_);  // paper mode keeps registered rpy
  }
  /// Reject band (docs/teleoperation.md, "Rendering bounds"): a device increment faster than `speed` [m/s,
  /// device side] is taken as a discontinuity (tracking jump, resume after a dropout): the robot holds and
  /// the mapper re-anchors (kJumpRejected). Default +inf (off).
  void set_jump_threshold(double speed) {
    ROBOSSIS_THROW_UNLESS(speed > 0 && !std::isnan(speed), "jump threshold = " << speed << " m/s; expected > 0 (inf: off)");
    jump_speed_ = speed;
  }
  [[nodiscard]] double jump_threshold() const noexcept { return jump_speed_; }
  /// Bit mask of AxisLock values (components in {F}).
  void set_locks(std::uint8_t mask) noexcept { locks_ = static_cast<std::uint8_t>(mask & 0x3F); }
  /// Workspace guard with the robot's IK (the model is copied). kOff disables it.
  void set_workspace_guard(const RobossisModel& model, WorkspaceGuardMode mode) {
    model.validate();
    guard_model_ = model;
    guard_ = mode;
    ++guard_version_;
  }
  void disable_workspace_guard() noexcept { guard_ = WorkspaceGuardMode::kOff; }

  /// Anchor the mapping: the robot target becomes (robot_position, robot_rotation) and the device's next
  /// increments are measured from (device_position, device_rotation). Throws InvalidArgument on non-finite
  /// input, non-rotations, or (guard on) an unreachable robot pose.
  void reset(const Vector3d& device_position, const Matrix3d& device_rotation, const Vector3d& robot_position,
             const Matrix3d& robot_rotation) {
    ROBOSSIS_THROW_UNLESS(device_position.allFinite(), "device_position = [" << device_position.transpose()
                                                                             << "]; expected finite values in m");
    ROBOSSIS_THROW_UNLESS(robot_position.allFinite(), "robot_position = [" << robot_position.transpose()
                                                                           << "]; expected finite values in m");
    validate_rotation(device_rotation, "device_rotation", kPoseInputRotationTolerance);
    validate_rotation(robot_rotation, "robot_rotation", kPoseInputRotationTolerance);
    if (guard_ != WorkspaceGuardMode::kOff) {
      const IkResult r = ik(guard_model_, robot_position, robot_rotation);
      ROBOSSIS_THROW_UNLESS(r.ok(), "robot pose at reset (position [" << robot_position.transpose()
                                                                    << "] m) is not reachable: IK " << to_string(r.status)
                                                                    << "; expected a reachable pose with the guard on");
    }
    robot_position_ = robot_position;
    robot_rotation_ = orthonormalized(robot_rotation);
    robot_rpy_ = rpy_from_rotation(robot_rotation_);
    reset_ = true;
    reanchor(device_position, device_rotation);
  }

  /// Measure the next increment from this device pose without moving the robot (after a clutch, a fault,
  /// a dropout). Ignored for non-finite input.
  void reanchor(const Vector3d& device_position, const Matrix3d& device_rotation) noexcept {
    if (!device_position.allFinite() || !device_rotation.allFinite()) return;
    prev_device_position_ = device_position;
    prev_device_rotation_ = device_rotation;
    prev_device_rpy_ = rpy_from_rotation(Matrix3d(R_FD_ * device_rotation * R_FD_.transpose()));
  }

  /// Clutch: engaged -> the robot holds, the anchor follows the device.
  void set_clutch(bool engaged) noexcept { clutch_ = engaged; }
  [[nodiscard]] bool clutched() const noexcept { return clutch_; }

  /// One step from the device pose; velocities are the increments over dt. Noexcept, no heap.
  MapperOutput step(const Vector3d& device_position, const Matrix3d& device_rotation, double dt) noexcept {
    return step_impl(device_position, device_rotation, nullptr, dt);
  }
  /// Same with the device twist V_D (paper mode takes |v|, |w| from it, Algorithm 1 line 9; so3 mode caps
  /// the increments themselves and only checks that the twist is finite).
  MapperOutput step(const Vector3d& device_position, const Matrix3d& device_rotation, const Twist& device_twist,
                    double dt) noexcept {
    return step_impl(device_position, device_rotation, &device_twist, dt);
  }

  // ---- state -----------------------------------------------------------------------------------------------
  [[nodiscard]] const Vector3d& robot_position() const noexcept { return robot_position_; }
  [[nodiscard]] const Matrix3d& robot_rotation() const noexcept { return robot_rotation_; }
  [[nodiscard]] const Matrix3d& registration() const noexcept { return R_FD_; }
  [[nodiscard]] double scale() const noexcept { return scale_; }
  [[nodiscard]] double rotation_scale() const noexcept { return rotation_scale_; }
  [[nodiscard]] double max_linear_velocity() const noexcept { return max_v_; }
  [[nodiscard]] double max_angular_velocity() const noexcept { return max_w_; }
  [[nodiscard]] MapperMode mode() const noexcept { return mode_; }
  [[nodiscard]] std::uint8_t locks() const noexcept { return locks_; }
  [[nodiscard]] WorkspaceGuardMode workspace_guard() const noexcept { return guard_; }
  /// The model the guard checks against (meaningful when workspace_guard() != kOff).
  [[nodiscard]] const RobossisModel& guard_model() const noexcept { return guard_model_; }
  /// Incremented by every set_workspace_guard (lets a caller cache facts about guard_model()).
  [[nodiscard]] std::uint64_t guard_version() const noexcept { return guard_version_; }
  [[nodiscard]] bool is_reset() const noexcept { return reset_; }
  /// The guard's IK of the target returned by the last step(), or nullptr when the guard is off or the
  /// target was not the one checked last (saves the caller a second IK).
  [[nodiscard]] const IkResult* last_target_ik() const noexcept { return guard_ik_valid_ ? &guard_ik_ : nullptr; }
  /// Device force [N] / torque [N*m] for a robot-frame one: R_FD^T f_F.
  [[nodiscard]] Vector3d to_device(const Vector3d& v_F) const noexcept { return R_FD_.transpose() * v_F; }
  [[nodiscard]] Vector3d to_robot(const Vector3d& v_D) const noexcept { return R_FD_ * v_D; }

 private:
  static Matrix3d orthonormalized(const Matrix3d& R) noexcept {
    return Eigen::Quaterniond(R).normalized().toRotationMatrix();
  }
  void apply_locks(Vector3d& lin, Vector3d& ang) const noexcept {
    for (int i = 0; i < 3; ++i) {
      if (locks_ & (1u << i)) lin[i] = 0.0;
      if (locks_ & (1u << (i + 3))) ang[i] = 0.0;
    }
  }
  static double cap_factor(double speed, double max) noexcept { return speed > max ? max / speed : 1.0; }

  // Candidate target for the fraction sigma of the increment.
  void candidate(double sigma, const Vector3d& dp, const Vector3d& dang, Vector3d& P, Matrix3d& R,
                 Vector3d& rpy) const noexcept {
    P = robot_position_ + sigma * dp;
    if (mode_ == MapperMode::kSo3) {
      R = orthonormalized(so3_exp(Vector3d(sigma * dang)) * robot_rotation_);
    } else {
      rpy = robot_rpy_ + sigma * dang;
      R = rotation_from_rpy(rpy);
    }
  }

  MapperOutput step_impl(const Vector3d& p, const Matrix3d& R, const Twist* twist, double dt) noexcept {
    guard_ik_valid_ = false;
    MapperOutput out;
    out.robot_position = robot_position_;
    out.robot_rotation = robot_rotation_;
    if (!reset_) return out;  // kNotReset
    if (!(dt > 0.0) || !std::isfinite(dt)) {
      out.status = MapperStatus::kInvalidDt;
      return out;
    }
    if (!p.allFinite() || !is_rotation(R, kPoseInputRotationTolerance) || (twist != nullptr && !twist->is_finite())) {
      out.status = MapperStatus::kInvalidInput;
      return out;
    }
    if (clutch_) {
      reanchor(p, R);
      out.status = MapperStatus::kClutched;
      return out;
    }
    if ((p - prev_device_position_).norm() > jump_speed_ * dt) {
      reanchor(p, R);
      out.status = MapperStatus::kJumpRejected;
      return out;
    }
    Vector3d dp = scale_ * (R_FD_ * (p - prev_device_position_));
    Vector3d dang;
    Vector3d device_rpy = Vector3d::Zero();
    if (mode_ == MapperMode::kSo3) {
      dang = rotation_scale_ * (R_FD_ * so3_log(Matrix3d(R * prev_device_rotation_.transpose())));
    } else {
      device_rpy = rpy_from_rotation(Matrix3d(R_FD_ * R * R_FD_.transpose()));
      for (int i = 0; i < 3; ++i) dang[i] = rotation_scale_ * wrap_to_pi(device_rpy[i] - prev_device_rpy_[i]);
    }
    apply_locks(dp, dang);
    if (!dp.allFinite() || !dang.allFinite()) {  // finite poses whose scaled increment overflows (found by fuzz_mapper)
      out.status = MapperStatus::kInvalidInput;
      return out;
    }
    // Eq. 2: speeds of the (scaled) motion; paper mode reads them from the device twist when given.
    double v = dp.norm() / dt, w = dang.norm() / dt;
    if (mode_ == MapperMode::kPaper && twist != nullptr) {
      v = scale_ * twist->linear.norm();
      w = rotation_scale_ * twist->angular.norm();
    }
    out.linear_scale = cap_factor(v, max_v_);
    out.angular_scale = cap_factor(w, max_w_);
    out.linear_capped = out.linear_scale < 1.0;
    out.angular_capped = out.angular_scale < 1.0;
    dp *= out.linear_scale;
    dang *= out.angular_scale;

    Vector3d P, rpy = robot_rpy_;
    Matrix3d Rt;
    candidate(1.0, dp, dang, P, Rt, rpy);
    if (!P.allFinite() || !Rt.allFinite() || !rpy.allFinite()) {  // finite increments whose sum with the target overflows
      out.status = MapperStatus::kInvalidInput;
      return out;
    }
    out.status = MapperStatus::kOk;
    guard_ik_valid_ = false;
    if (guard_ != WorkspaceGuardMode::kOff) {
      IkResult& r = guard_ik_;
      ik(guard_model_, P, Rt, r);
      guard_ik_valid_ = r.ok();  // the IK of the returned target, reusable by the caller
      if (!r.ok()) {
        out.guard_ik = r.status;
        double lo = 0.0, hi = 1.0;
        if (guard_ == WorkspaceGuardMode::kBoundary) {
          for (int it = 0; it < 30; ++it) {  // the previous target (sigma = 0) is reachable by invariant
            const double mid = 0.5 * (lo + hi);
            Vector3d Pm, rpym;
            Matrix3d Rm;
            candidate(mid, dp, dang, Pm, Rm, rpym);
            ik(guard_model_, Pm, Rm, r);
            (r.ok() ? lo : hi) = mid;
          }
        }
        out.guard_fraction = lo;
        out.status = lo > 0.0 ? MapperStatus::kGuardBoundary : MapperStatus::kGuardHeld;
        if (lo > 0.0) {
          candidate(lo, dp, dang, P, Rt, rpy);
        } else {  // hold exactly (no re-orthonormalisation drift)
          P = robot_position_;
          Rt = robot_rotation_;
          rpy = robot_rpy_;
        }
        dp *= lo;
        dang *= lo;
      }
    }
    robot_position_ = P;
    robot_rotation_ = Rt;
    prev_device_position_ = p;
    prev_device_rotation_ = R;
    if (mode_ == MapperMode::kPaper) {  // so3 mode does not need the angles (set_mode re-reads them)
      robot_rpy_ = rpy;
      prev_device_rpy_ = device_rpy;
    }
    out.robot_position = robot_position_;
    out.robot_rotation = robot_rotation_;
    out.linear_increment = dp;
    out.angular_increment = dang;
    return out;
  }

  double max_v_ = 0.0, max_w_ = 0.0, scale_ = 1.0, rotation_scale_ = 1.0;
  double jump_speed_ = std::numeric_limits<double>::infinity();
  MapperMode mode_ = MapperMode::kSo3;
  Matrix3d R_FD_ = Matrix3d::Identity();
  std::uint8_t locks_ = kLockNone;
  WorkspaceGuardMode guard_ = WorkspaceGuardMode::kOff;
  RobossisModel guard_model_{};
  IkResult guard_ik_{};
  bool guard_ik_valid_ = false;
  std::uint64_t guard_version_ = 0;
  bool reset_ = false, clutch_ = false;
  Vector3d robot_position_ = Vector3d::Zero();
  Matrix3d robot_rotation_ = Matrix3d::Identity();
  Vector3d robot_rpy_ = Vector3d::Zero();
  Vector3d prev_device_position_ = Vector3d::Zero();
  Matrix3d prev_device_rotation_ = Matrix3d::Identity();
  Vector3d prev_device_rpy_ = Vector3d::Zero();
};

}  // namespace robossis
