/// @file
/// Stage 3 of the haptic loop: the follower, the robot that moves toward the joint targets and reports
/// the joints it reached and the pose they give. The loop holds it through this interface, so a real
/// Robossis can take the place of the simulated one (loop/simulated_follower.hpp, the default). The force
/// is rendered from the pose the follower reports, not from the commanded one.
#pragma once

#include "robossis/core/pose.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/types.hpp"
#include "robossis/loop/haptic_snapshot.hpp"
#include "robossis/robot/fk.hpp"

namespace robossis {

class Follower {
 public:
  /// Put the robot at rest at the joints q (IkResult::q() order) whose pose is X_FM; passive_angles seed
  /// the next FK. Writes the joints, the pose and a converged FK status into `out`.
  virtual void reset(const Vector6d& q, const Vector3d& passive_angles, const Pose& X_FM,
                     FollowerResult& out) noexcept = 0;
  /// Move toward q_target for dt [s] and report where the robot is; X_FM_command is the pose the targets
  /// belong to (for the tracking error). Must not allocate or throw: it runs at the haptic rate.
  virtual const FollowerResult& tick(const Vector6d& q_target, const Pose& X_FM_command, double dt,
                                     FollowerResult& out) noexcept = 0;

 protected:
  Follower() = default;
  Follower(const Follower&) = default;
  Follower& operator=(const Follower&) = default;
  ~Follower() = default;  // not owned through this interface
};

/// FK gave a pose: converged, possibly at a passive joint limit.
[[nodiscard]] inline bool gives_pose(FkStatus s) noexcept {
  return s == FkStatus::kConverged || s == FkStatus::kJointLimit;
}

/// The achieved twist (finite difference from `previous`, the pose one tick ago) and the tracking error
/// against the commanded pose, from out.X_FM.
inline void measure_follower_motion(const Pose& previous, const Pose& command, double dt,
                                    FollowerResult& out) noexcept {
  out.V_F.linear = (out.X_FM.position - previous.position) / dt;
  out.V_F.angular = so3_log(Matrix3d(out.X_FM.rotation * previous.rotation.transpose())) / dt;
  out.tracking_translation = (command.position - out.X_FM.position).norm();
  out.tracking_rotation = so3_log(Matrix3d(command.rotation.transpose() * out.X_FM.rotation)).norm();
}

}  // namespace robossis
