/// @file
/// The simulated Robossis as the loop's follower (the default): the six joint drives pulled toward their
/// targets (paper Algorithm 1 lines 18-19; loop/joint_drive.hpp), stopped at the model's joint limits, and
/// the FK of the driven joints. When the FK does not converge the last achieved pose is kept (the status
/// says so). Noexcept, no heap on the tick.
#pragma once

#include <cmath>
#include <cstddef>

#include "robossis/core/check.hpp"
#include "robossis/core/pose.hpp"
#include "robossis/loop/follower.hpp"
#include "robossis/loop/haptic_loop_config.hpp"
#include "robossis/loop/joint_drive.hpp"
#include "robossis/robot/fk.hpp"
#include "robossis/robot/model.hpp"

namespace robossis {

class SimulatedFollower final : public Follower {
 public:
  /// Throws InvalidArgument for bad drive parameters. `model` must outlive the follower; its joint limits
  /// are set by use_joint_limits().
  SimulatedFollower(const RobossisModel& model, const JointDriveParameters& drive) : model_(model), drive_(drive) {}

  /// The model's joint ranges become the drives' hard stops. Throws InvalidArgument for limits that are not
  /// finite and ordered, or drives too stiff to stay stable at the largest tick (kMaxTickDt). Not real-time.
  void use_joint_limits() {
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
                              << " s (stiffness / inertia <= "
                              << std::pow(JointDrive::kMaxSubsteps * 0.25 / kMaxTickDt, 2) << " s^-2)");
  }

  void reset(const Vector6d& q, const Vector3d& passive_angles, const Pose& X_FM,
             FollowerResult& out) noexcept override {
    drive_.reset(q);
    passive_angles_ = passive_angles;
    achieved_ = X_FM;
    out.q = q;
    out.qd.setZero();
    out.X_FM = X_FM;
    out.fk_status = FkStatus::kConverged;
  }

  const FollowerResult& tick(const Vector6d& q_target, const Pose& X_FM_command, double dt,
                             FollowerResult& out) noexcept override {
    drive_.step(q_target, dt);
    const JointDriveState& js = drive_.state();
    out.q = js.q;
    out.qd = js.qd;
    out.effort = js.effort;
    out.drive_saturated = js.saturated;
    out.drive_limited = js.limited;
    const Vector3d lengths(js.q[0], js.q[2], js.q[4]), angles(js.q[1], js.q[3], js.q[5]);
    fk(model_, lengths, angles, passive_angles_, fk_result_);
    out.fk_status = fk_result_.status;
    const Pose previous = achieved_;
    if (gives_pose(fk_result_.status)) {
      passive_angles_ = fk_result_.passive_angles;
      achieved_ = fk_result_.pose();
    }
    out.X_FM = achieved_;
    measure_follower_motion(previous, X_FM_command, dt, out);
    return out;
  }

  /// The load on the joints (q order; N, N m) the drives carry from the next tick on (m qdd = u + load):
  /// the tissue's, so the fragment sags as a compliant drive would. A non-finite load is refused (false)
  /// and clears it.
  bool set_joint_load(const Vector6d& load) noexcept { return drive_.set_external_effort(load); }
  [[nodiscard]] const JointDrive& drive() const noexcept { return drive_; }

 private:
  const RobossisModel& model_;
  JointDrive drive_;
  FkResult fk_result_{};
  Vector3d passive_angles_ = Vector3d::Zero();  // FK seed: the passive angles of the last pose
  Pose achieved_{};                             // the last pose the FK gave
};

}  // namespace robossis
