// The simulated follower through the Follower interface: at rest on its targets it stays, and its pose is
// the FK of its joints.
#include <gtest/gtest.h>

#include "robossis/loop/simulated_follower.hpp"
#include "robossis/robot/ik.hpp"

namespace {

using namespace robossis;

TEST(SimulatedFollower, AtRestOnItsTargetsItStaysThere) {
  const RobossisModel robot = make_robossis_model<double>();
  SimulatedFollower simulated(robot, JointDriveParameters::for_model(robot));
  simulated.use_joint_limits();
  Follower& follower = simulated;
  const IkResult at_home = ik(robot, robot.home());
  ASSERT_TRUE(at_home.ok());
  FollowerResult out;
  follower.reset(at_home.q(), at_home.passive_angles, robot.home(), out);
  for (int k = 0; k < 10; ++k) follower.tick(at_home.q(), robot.home(), 1e-3, out);
  EXPECT_TRUE(gives_pose(out.fk_status));
  EXPECT_LT((out.q - at_home.q()).norm(), 1e-12);
  EXPECT_LT((out.X_FM.position - robot.home_position).norm(), 1e-9);
  EXPECT_LT(out.tracking_translation, 1e-9);
  EXPECT_LT(out.V_F.linear.norm(), 1e-6);
}

TEST(SimulatedFollower, JointTargetsBeyondTheLimitsStopAtThem) {
  const RobossisModel robot = make_robossis_model<double>();
  SimulatedFollower simulated(robot, JointDriveParameters::for_model(robot));
  simulated.use_joint_limits();
  const IkResult at_home = ik(robot, robot.home());
  FollowerResult out;
  simulated.reset(at_home.q(), at_home.passive_angles, robot.home(), out);
  Vector6d beyond = at_home.q();
  beyond[0] = robot.legs[0].length.upper + 0.05;
  for (int k = 0; k < 200; ++k) simulated.tick(beyond, robot.home(), 1e-3, out);
  EXPECT_EQ(out.q[0], robot.legs[0].length.upper);
  EXPECT_NE(out.drive_limited & 1u, 0u);
}

}  // namespace
