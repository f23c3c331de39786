/// Garbage joint values are a status, not ok: the delta FK of angles beyond one turn (1e308), and the
/// device state of joints outside the model's limits (delta, wrist, gripper); the gripper of the inverse
/// stops at the hand's range. References: the model's limits and the closed-form gap 2 L_g sin(q / 2).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "robossis/sigma7/delta_fk.hpp"
#include "robossis/sigma7/device_state.hpp"
#include "robossis/sigma7/model.hpp"

namespace {

using namespace robossis;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

TEST(Sigma7Finite, DeltaFkRefusesAnglesBeyondOneTurn) {
  const Sigma7Model m;
  for (const double q : {1e308, -1e308, 1e20, 7.0, -6.5, std::numeric_limits<double>::infinity(), kNan}) {
    for (int i = 0; i < 3; ++i) {
      Vector3d angles = Vector3d::Constant(0.3);
      angles[i] = q;
      const DeltaFkResult r = m.delta_fk(angles);
      EXPECT_FALSE(r.ok()) << "q[" << i << "] = " << q;
      EXPECT_EQ(r.status, DeltaFkStatus::kInvalidInput) << "q[" << i << "] = " << q;
      EXPECT_EQ(r.position, Vector3d::Zero());
      EXPECT_FALSE(delta_fk(m.delta, angles).ok()) << "q[" << i << "] = " << q;
    }
  }
  // Out of the motor limits but within one turn: no limit check here (documented), still assembled.
  EXPECT_TRUE(m.delta_fk(Vector3d(0.3, -0.7, 0.4)).ok());
}

TEST(Sigma7Finite, StateFromJointsReportsEachJointOutsideItsLimits) {
  const Sigma7Model m;
  Sigma7Joints inside;
  inside << 0.3, 0.4, 0.5, 0.1, -0.2, 0.3, 0.2;
  const Sigma7StateResult ok = state_from_joints(m, inside);
  ASSERT_TRUE(ok.ok());
  EXPECT_NEAR(ok.state.gripper_gap, 2 * m.grasp.finger_radius * std::sin(0.1), 1e-15);
  for (int k = 0; k < 7; ++k) {
    const double lo = k < 3 ? m.delta_lower[k] : k < 6 ? m.wrist_lower[k - 3] : m.grasp_lower();
    const double hi = k < 3 ? m.delta_upper[k] : k < 6 ? m.wrist_upper[k - 3] : m.grasp_upper();
    for (const double v : {hi + 1e-3, lo - 1e-3, 1e308, -1e308, kNan}) {
      Sigma7Joints q = inside;
      q[k] = v;
      const Sigma7StateResult r = state_from_joints(m, q);
      EXPECT_FALSE(r.ok()) << "joint " << k << " = " << v;
      EXPECT_NE(r.status, DeltaFkStatus::kOk) << "joint " << k << " = " << v;
      EXPECT_EQ(r.joint, k) << "joint " << k << " = " << v;
      EXPECT_TRUE(r.state.pose.position.allFinite() && r.state.pose.rotation.allFinite());
      EXPECT_TRUE(std::isfinite(r.state.gripper_angle) && std::isfinite(r.state.gripper_gap));
    }
    // At the limits: accepted.
    Sigma7Joints q = inside;
    q[k] = hi;
    EXPECT_TRUE(state_from_joints(m, q).ok()) << "joint " << k << " at its upper limit";
  }
}

TEST(Sigma7Finite, InverseGripperStopsAtTheHandsRange) {
  for (const Sigma7Model& m : {Sigma7Model{}, Sigma7Model{}.mirrored()}) {
    const Pose X{};  // the workspace centre: reachable
    for (const double g : {1e308, -1e308, 10.0, -10.0}) {
      const Sigma7JointsResult r = joints_from_state(m, X, g);
      ASSERT_TRUE(r.ok());
      const double expected = g > 0 ? m.grasp_upper() : m.grasp_lower();
      EXPECT_EQ(r.joints[6], expected) << "gripper " << g;
      EXPECT_EQ(r.gripper_status, robossis::GripperInputStatus::kClamped) << "gripper " << g;
      EXPECT_TRUE(state_from_joints(m, r.joints).ok());
    }
    EXPECT_EQ(joints_from_state(m, X, kNan).joints[6], 0.0);
    EXPECT_EQ(joints_from_state(m, X, kNan).gripper_status, robossis::GripperInputStatus::kInvalidInput);
    // At the stops and inside: used as given.
    for (const double g : {m.grasp_lower(), m.grasp_upper(), 0.5 * (m.grasp_lower() + m.grasp_upper())}) {
      const Sigma7JointsResult r = joints_from_state(m, X, g);
      EXPECT_EQ(r.joints[6], g);
      EXPECT_EQ(r.gripper_status, robossis::GripperInputStatus::kOk) << "gripper " << g;
    }
  }
}

}  // namespace
