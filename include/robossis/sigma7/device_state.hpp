/// @file
/// Full sigma.7 device state from the 7 joint angles and back, so that a simulated sigma.7 reports joint
/// angles consistent with its pose, as the SDK does (dhdGetJointAngles vs dhdGetPositionAndOrientationFrame
/// and dhdGetGripperAngleRad / dhdGetGripperGap, docs/sigma7_kinematics.md §9; paper IV.B and V.A Algorithm 1: line 8
/// reads the HC pose, lines 20–21 drive the virtual HC's joints from GetJointAngles, so both must agree). Joint vector order = SDK joint indices (docs/sigma7_kinematics.md §3): 0–2 delta, 3–5
/// wrist, 6 gripper. Assumption (docs/sigma7_kinematics.md §8): the reported position is the intersection of the wrist
/// axes, so position and orientation are decoupled. Noexcept, no heap.
#pragma once

#include <algorithm>
#include <cmath>

#include "robossis/core/pose.hpp"
#include "robossis/sigma7/model.hpp"

namespace robossis {

template <class S>
using Sigma7JointsT = Eigen::Matrix<S, 7, 1>;
using Sigma7Joints = Sigma7JointsT<double>;

/// What the SDK reports as the device state.
template <class S>
struct Sigma7StateT {
  PoseT<S> pose{};         ///< X_DH: handle (wrist-axes intersection) in the device frame {D}
  S gripper_angle = S(0);  ///< [rad], signed by handedness
  S gripper_gap = S(0);    ///< [m]
};

using Sigma7State = Sigma7StateT<double>;

template <class S>
struct Sigma7StateResultT {
  Sigma7StateT<S> state{};
  /// Of the delta FK, or kJointLimit when the FK succeeded but a joint is outside the model's limits (then
  /// the state is still the FK of the joints). pose.position is zero for the other failures; the state is
  /// always finite.
  DeltaFkStatus status = DeltaFkStatus::kNoSolution;
  int joint = -1;  ///< first joint (0-2 delta, 3-5 wrist, 6 gripper) outside its limits or non-finite, or -1
  [[nodiscard]] bool ok() const noexcept { return status == DeltaFkStatus::kOk; }
};

/// What joints_from_state did with the gripper angle it was given.
enum class GripperInputStatus : std::uint8_t {
  kOk,            ///< within the hand's range [grasp_lower, grasp_upper], used as given
  kClamped,       ///< outside the range: set to the nearer mechanical stop
  kInvalidInput,  ///< NaN: set to 0
};

[[nodiscard]] inline const char* to_string(GripperInputStatus s) noexcept {
  switch (s) {
    case GripperInputStatus::kOk: return "ok";
    case GripperInputStatus::kClamped: return "clamped to the hand's range";
    case GripperInputStatus::kInvalidInput: return "invalid input";
  }
  return "unknown";
}

template <class S>
struct Sigma7JointsResultT {
  Sigma7JointsT<S> joints = Sigma7JointsT<S>::Zero();  ///< always finite
  DeltaIkStatus delta_status = DeltaIkStatus::kInvalidInput;
  int arm = -1;  ///< failing delta arm, or −1
  WristIkStatus wrist_status = WristIkStatus::kInvalidInput;
  int wrist_joint = -1;  ///< wrist joint out of range, or −1
  GripperInputStatus gripper_status = GripperInputStatus::kInvalidInput;
  /// The arm and the wrist reach the pose. The gripper does not enter: a hand squeezing past the stop is
  /// normal use (the finger stops there); gripper_status says whether it did.
  [[nodiscard]] bool ok() const noexcept {
    return delta_status == DeltaIkStatus::kOk && wrist_status == WristIkStatus::kOk;
  }
};

using Sigma7StateResult = Sigma7StateResultT<double>;
using Sigma7JointsResult = Sigma7JointsResultT<double>;

/// Device state (pose in {D} + gripper) for the 7 joint angles. A real device cannot report a joint outside
/// its range: such a joint (delta motor range, wrist range, gripper range of the hand) gives kJointLimit
/// naming it, a non-finite one kInvalidInput; non-finite parts of the state are replaced by zero / identity.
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
  int k = model.delta_limit_violation(joints.template head<3>());
  if (k < 0) {
    k = model.wrist_limit_violation(joints.template segment<3>(3));
    if (k >= 0) k += 3;
  }
  if (k < 0 && !(joints[6] >= model.grasp_lower() && joints[6] <= model.grasp_upper())) k = 6;
  out.joint = k;
  if (k >= 0 && out.status == DeltaFkStatus::kOk) {
    out.status = std::isfinite(joints[k]) ? DeltaFkStatus::kJointLimit : DeltaFkStatus::kInvalidInput;
  }
  if (!out.state.pose.rotation.allFinite()) out.state.pose.rotation.setIdentity();
  if (!std::isfinite(out.state.gripper_angle) || !std::isfinite(out.state.gripper_gap)) {
    out.state.gripper_angle = S(0);
    out.state.gripper_gap = S(0);
  }
  return out;
}

/// The 7 joint angles for a handle pose X_DH in {D} and a signed gripper angle [rad]: delta IK (elbow-out),
/// wrist IK (cos q_2 >= 0 branch), the gripper clamped to the hand's range [grasp_lower, grasp_upper] (the
/// finger's mechanical stops; NaN gives 0), and gripper_status says so. Statuses name the failing arm /
/// wrist joint.
template <class S>
[[nodiscard]] Sigma7JointsResultT<S> joints_from_state(const Sigma7ModelT<S>& model, const PoseT<S>& X_DH,
                                                       NonDeduced<S> gripper_angle) noexcept {
  Sigma7JointsResultT<S> out;
  const DeltaIkResultT<S> ik = model.delta_ik(X_DH.position);
  const WristIkResultT<S> wk = model.wrist_ik_detailed(X_DH.rotation);
  out.joints.template head<3>() = ik.angles;
  out.joints.template segment<3>(3) = wk.angles;
  const S g = S(gripper_angle);
  if (std::isnan(g)) {
    out.joints[6] = S(0);
    out.gripper_status = GripperInputStatus::kInvalidInput;
  } else {
    out.joints[6] = std::clamp(g, model.grasp_lower(), model.grasp_upper());
    out.gripper_status = out.joints[6] == g ? GripperInputStatus::kOk : GripperInputStatus::kClamped;
  }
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
