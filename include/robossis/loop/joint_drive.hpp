/// @file
/// Actuator drives of the simulated Robossis: the six active joints q = (d1, theta1, d2, theta2, d3, theta3)
/// (IkResult::q() order) pulled toward their IK targets. Paper Algorithm 1 lines 2-5 and 18-19: Unreal's
/// linear/angular position drives with stiffness, damping and a maximum force. Each joint is a PD drive on
/// an inertia with a saturated effort,
///   u = clamp(k (q_t - q) + b (qd_t - qd), -u_max, u_max),   m qdd = u,
/// integrated by semi-implicit Euler in substeps with omega_n h <= 0.25 (stable for any accepted dt: up to
/// JointDrive::kMaxSubsteps substeps, beyond which step() refuses the dt). Optional joint limits (set_limits;
/// the HapticLoop sets the model's) are hard stops: a joint that reaches one stops there (q clamped, qd = 0)
/// and is flagged in JointDriveState::limited, so the drives never leave the joint ranges. The target
/// velocity qd_t is the finite difference of the targets when `velocity_feedforward` (a departure: Unreal's
/// drive uses qd_t = 0, which lags by b v / k; turn it off to reproduce that). kIdeal mode puts the joints on
/// their targets (kinematic robot). Defaults are assumptions (no actuator data is published); the effort
/// limits default to the URDF ratings (500 N, 50 N m). Noexcept, no heap.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "robossis/core/check.hpp"
#include "robossis/core/types.hpp"
#include "robossis/robot/model.hpp"

namespace robossis {

/// One actuator's drive (SI: linear joints in m, N, kg; rotary in rad, N*m, kg*m^2).
struct ActuatorDrive {
  double stiffness = 0.0;   ///< k [N/m] or [N*m/rad]
  double damping = 0.0;     ///< b [N*s/m] or [N*m*s/rad]
  double max_effort = 0.0;  ///< u_max [N] or [N*m]
  double inertia = 0.0;     ///< m [kg] or [kg*m^2]

  void validate(const char* what) const {
    ROBOSSIS_THROW_UNLESS(std::isfinite(stiffness) && stiffness > 0,
                          what << " stiffness = " << stiffness << "; expected > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(damping) && damping >= 0,
                          what << " damping = " << damping << "; expected >= 0");
    ROBOSSIS_THROW_UNLESS(max_effort > 0 && !std::isnan(max_effort),
                          what << " max_effort = " << max_effort << "; expected > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(inertia) && inertia > 0, what << " inertia = " << inertia << "; expected > 0");
  }
};

enum class DriveMode : std::uint8_t {
  kDynamic,  ///< PD drives on inertias with saturation
  kIdeal,    ///< joints equal their targets (kinematic)
};

[[nodiscard]] inline const char* to_string(DriveMode d) noexcept {
  return d == DriveMode::kIdeal ? "ideal" : "dynamic";
}

/// "dynamic" or "ideal"; throws InvalidArgument otherwise.
[[nodiscard]] inline DriveMode drive_mode_from_string(const std::string& s) {
  if (s == "dynamic") return DriveMode::kDynamic;
  ROBOSSIS_THROW_UNLESS(s == "ideal", "drive = '" << s << "'; expected 'dynamic' or 'ideal'");
  return DriveMode::kIdeal;
}

struct JointDriveParameters {
  /// Linear actuators d_i: 0.5 kg, 2e5 N/m, critically damped, 500 N.
  ActuatorDrive linear{2.0e5, 632.5, 500.0, 0.5};
  /// Rotary actuators theta_i: 0.01 kg m^2, 2000 N m/rad, critically damped, 50 N m.
  ActuatorDrive rotary{2.0e3, 8.94, 50.0, 0.01};
  DriveMode mode = DriveMode::kDynamic;
  bool velocity_feedforward = true;

  /// Effort limits from the model's actuator ratings (URDF <limit effort>), per leg the smallest.
  [[nodiscard]] static JointDriveParameters for_model(const RobossisModel& m) {
    JointDriveParameters p;
    p.linear.max_effort = std::min({m.legs[0].max_force, m.legs[1].max_force, m.legs[2].max_force});
    p.rotary.max_effort = std::min({m.legs[0].max_torque, m.legs[1].max_torque, m.legs[2].max_torque});
    return p;
  }
  void validate() const {
    linear.validate("linear drive");
    rotary.validate("rotary drive");
  }
};

/// State of the six drives, q order (d1, theta1, d2, theta2, d3, theta3).
struct JointDriveState {
  Vector6d q = Vector6d::Zero();
  Vector6d qd = Vector6d::Zero();
  Vector6d effort = Vector6d::Zero();  ///< u of the last substep [N or N*m]
  std::uint8_t saturated = 0;          ///< bit i: joint i hit u_max in the last step
  std::uint8_t limited = 0;            ///< bit i: joint i was stopped at a joint limit in the last step
};

class JointDrive {
 public:
  explicit JointDrive(const JointDriveParameters& p = {}) : p_(p) {
    p_.validate();
    const double wl = std::sqrt(p_.linear.stiffness / p_.linear.inertia);
    const double wr = std::sqrt(p_.rotary.stiffness / p_.rotary.inertia);
    omega_max_ = std::max(wl, wr);
  }
  /// Largest substep count of one step(): with omega_n h <= 0.25 this bounds the accepted dt at
  /// kMaxSubsteps * 0.25 / omega_n (36 s for the defaults), and the work of a step.
  static constexpr int kMaxSubsteps = 1 << 16;

  /// Hard stops for the six joints (q order); lower <= upper, finite. Throws InvalidArgument naming the
  /// joint otherwise. Not real-time.
  void set_limits(const Vector6d& lower, const Vector6d& upper) {
    for (int i = 0; i < 6; ++i) {
      ROBOSSIS_THROW_UNLESS(std::isfinite(lower[i]) && std::isfinite(upper[i]) && lower[i] <= upper[i],
                            "JointDrive::set_limits: joint " << i << " limits [" << lower[i] << ", " << upper[i]
                                                             << "]; expected finite with lower <= upper");
    }
    lower_ = lower;
    upper_ = upper;
  }
  [[nodiscard]] const Vector6d& lower_limits() const noexcept { return lower_; }
  [[nodiscard]] const Vector6d& upper_limits() const noexcept { return upper_; }
  /// The largest dt step() accepts (kMaxSubsteps substeps of omega_n h = 0.25) [s].
  [[nodiscard]] double max_step() const noexcept { return kMaxSubsteps * 0.25 / omega_max_; }

  /// Put the joints at q at rest, make q the previous target and clear the external effort.
  void reset(const Vector6d& q) noexcept {
    s_ = JointDriveState{};
    s_.q = q;
    prev_target_ = q;
    external_.setZero();
    has_external_ = false;
  }
  /// Advance by dt toward the target q_t. Returns false (and does nothing) for a non-finite target, dt <= 0
  /// or dt > max_step() (which would need more than kMaxSubsteps substeps to stay stable).
  bool step(const Vector6d& q_target, double dt) noexcept {
    if (!(dt > 0.0) || !(dt <= max_step()) || !q_target.allFinite()) return false;
    const Vector6d qd_t = p_.velocity_feedforward ? Vector6d((q_target - prev_target_) / dt) : Vector6d::Zero();
    prev_target_ = q_target;
    s_.limited = 0;
    if (p_.mode == DriveMode::kIdeal) {
      const Vector6d q = q_target.cwiseMax(lower_).cwiseMin(upper_);
      for (int i = 0; i < 6; ++i)
        if (q[i] != q_target[i]) s_.limited = static_cast<std::uint8_t>(s_.limited | (1u << i));
      s_.qd = (q - s_.q) / dt;
      s_.q = q;
      s_.effort.setZero();
      s_.saturated = 0;
      return true;
    }
    const int n = std::clamp(static_cast<int>(std::ceil(dt * omega_max_ / 0.25)), 1, kMaxSubsteps);
    const double h = dt / n;
    s_.saturated = 0;
    for (int k = 0; k < n; ++k) {
      for (int i = 0; i < 6; ++i) {
        const ActuatorDrive& d = (i % 2 == 0) ? p_.linear : p_.rotary;
        double u = d.stiffness * (q_target[i] - s_.q[i]) + d.damping * (qd_t[i] - s_.qd[i]);
        if (u > d.max_effort || u < -d.max_effort) {
          u = std::clamp(u, -d.max_effort, d.max_effort);
          s_.saturated = static_cast<std::uint8_t>(s_.saturated | (1u << i));
        }
        s_.effort[i] = u;
        double force = u;
        if (has_external_) force += external_[i];  // a load on the joint: the drive yields until u balances it
        s_.qd[i] += h * force / d.inertia;
        s_.q[i] += h * s_.qd[i];
        if (s_.q[i] < lower_[i] || s_.q[i] > upper_[i]) {  // hard stop: no bounce, no push through
          s_.q[i] = std::clamp(s_.q[i], lower_[i], upper_[i]);
          s_.qd[i] = 0.0;
          s_.limited = static_cast<std::uint8_t>(s_.limited | (1u << i));
        }
      }
    }
    return true;
  }
  /// A generalized force on each joint (q order; N, N m) from outside the drive, e.g. the tissue's load,
  /// held until changed: m qdd = u + external. Zero by default; a non-finite value clears it (returns
  /// false). kIdeal ignores it (a kinematic robot does not yield).
  bool set_external_effort(const Vector6d& external) noexcept {
    if (!external.allFinite()) {
      external_.setZero();
      has_external_ = false;
      return false;
    }
    external_ = external;
    has_external_ = !external.isZero(0.0);
    return true;
  }
  [[nodiscard]] const Vector6d& external_effort() const noexcept { return external_; }
  [[nodiscard]] const JointDriveState& state() const noexcept { return s_; }
  [[nodiscard]] const JointDriveParameters& parameters() const noexcept { return p_; }

 private:
  JointDriveParameters p_;
  JointDriveState s_{};
  Vector6d prev_target_ = Vector6d::Zero();
  Vector6d external_ = Vector6d::Zero();
  bool has_external_ = false;
  Vector6d lower_ = Vector6d::Constant(-std::numeric_limits<double>::infinity());
  Vector6d upper_ = Vector6d::Constant(std::numeric_limits<double>::infinity());
  double omega_max_ = 0.0;
};

}  // namespace robossis
