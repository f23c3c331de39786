/// @file
/// Full sigma.7 device state from the 7 joint angles and back, so that a simulated sigma.7 reports joint
/// angles consistent with its pose, as the SDK does (dhdGetJointAngles vs dhdGetPositionAndOrientationFrame
/// and dhdGetGripperAngleRad / dhdGetGripperGap, docs/sigma7_kinematics.md §9; paper IV.B and V.A Algorithm 1: line 8
/// reads the HC pose, lines 20–21 drive the virtual HC's joints from GetJointAngles, so both must agree). Joint vector order = SDK joint indices (docs/sigma7_kinematics.md §3): 0–2 delta, 3–5
/// wrist, 6 gripper. Assumption (docs/sigma7_kinematics.md §8): the reported position is the intersection of the wrist
/// axes, so position and orientation are decoupled. Noexcept, no heap.
#pragma once

#include "robossis/core/pose.hpp"
#include "robossis/sigma7/model.hpp"

namespace robossis {

template <class S> using Sigma7JointsT = Eigen::Matrix<S, 7, 1>;
using Sigma7Joints = Sigma7JointsT<double>;

/// What the SDK reports as the device state.
template <class S>
struct Sigma7StateT {
  PoseT<S> pose{};        ///< X_DH: handle (wrist-axes intersection) in the device frame {D}
  S gripper_angle = S(0);  ///< [rad], signed by handedness
  S gripper_gap = S(0);    ///< [m]
};

using Sigma7State = Sigma7StateT<double>;

template <class S>
struct Sigma7StateResultT {
  Sigma7StateT<S> state{};
  DeltaFkStatus status = DeltaFkStatus::kNoSolution;  ///< of the delta FK; pose.position is zero unless ok
  [[nodiscard]] bool ok() const noexcept { return status == DeltaFkStatus::kOk; }
};

template <class S>
struct Sigma7JointsResultT {
  Sigma7JointsT<S> joints = Sigma7JointsT<S>::Zero();  ///< always finite
  DeltaIkStatus delta_status = DeltaIkStatus::kInvalidInput;
  int arm = -1;  ///< failing delta arm, or −1
  WristIkStatus wrist_status = WristIkStatus::kInvalidInput;
  int wrist_joint = -1;  ///< wrist joint out of range, or −1
  [[nodiscard]] bool ok() const noexcept {
    return delta_status == DeltaIkStatus::kOk && wrist_status == WristIkStatus::kOk;
  }
};

using Sigma7StateResult = Sigma7StateResultT<double>;
using Sigma7JointsResult = Sigma7JointsResultT<double>;

/// Device state (pose in {D} + gripper) for the 7 joint angles.
template <class S>
[[nodiscard]] Sigma7StateResultT<S> state_from_joints(const Sigma7ModelT<S>& model,
                                                      const Sigma7JointsT<S>& joints) noexcept {
  Sigma7StateResultT<S> out;
  const DeltaFkResultT<S> fk = model.delta_fk(joints.template head<3>());
  out.status = fk.status;
  out.state.pose.position = fk.position;
  out.state.pose.rotation = model.wrist_fk(joints.template segment<3>(3));
  out.state.gripper_angle = joints[6];
  out.state.gripper_gap = model.grasp_gap(joints[6]);
  return out;
}

/// The 7 joint angles for a handle pose X_DH in {D} and a signed gripper angle [rad]: delta IK (elbow-out),
/// wrist IK (cos q_2 >= 0 branch), gripper copied. Statuses name the failing arm / wrist joint.
template <class S>
[[nodiscard]] Sigma7JointsResultT<S> joints_from_state(const Sigma7ModelT<S>& model, const PoseT<S>& X_DH,
                                                       ScalarIn<S> gripper_angle) noexcept {
  Sigma7JointsResultT<S> out;
  const DeltaIkResultT<S> ik = model.delta_ik(X_DH.position);
  const WristIkResultT<S> wk = model.wrist_ik_detailed(X_DH.rotation);
  out.joints.template head<3>() = ik.angles;
  out.joints.template segment<3>(3) = wk.angles;
  out.joints[6] = std::isfinite(gripper_angle) ? gripper_angle : S(0);
  out.delta_status = ik.status;
  out.arm = ik.arm;
  out.wrist_status = wk.status;
  out.wrist_joint = wk.joint;
  return out;
}

/// Same, from a state (uses state.gripper_angle; the gap is not read).
template <class S>
[[nodiscard]] Sigma7JointsResultT<S> joints_from_state(const Sigma7ModelT<S>& model,
                                                       const Sigma7StateT<S>& state) noexcept {
  return joints_from_state(model, state.pose, state.gripper_angle);
}

}  // namespace robossis
