// The motion stage: the guard's IK is reused only on the same leg geometry (same_ik_geometry), and a
// rejected sample holds the target.
#include <gtest/gtest.h>

#include "robossis/loop/motion_stage.hpp"
#include "robossis/robot/ik.hpp"

namespace {

using namespace robossis;

TEST(MotionStage, SameIkGeometryComparesWhatTheIkReads) {
  const RobossisModel robot = make_robossis_model<double>();
  RobossisModel copy = robot;
  EXPECT_TRUE(same_ik_geometry(robot, copy));
  copy.legs[1].max_force = 1.0;  // an actuator rating: not read by the IK
  copy.name = "other";
  EXPECT_TRUE(same_ik_geometry(robot, copy));
  copy.legs[1].cone_limit *= 0.5;
  EXPECT_FALSE(same_ik_geometry(robot, copy));
}

TEST(MotionStage, ARejectedSampleHoldsTheTargetAndTheJointTargets) {
  const RobossisModel robot = make_robossis_model<double>();
  MotionStage motion(robot, TeleopMapper(0.05, 0.5, 1.0), -1);
  DeviceReading r;
  const IkResult& at_home = motion.solve(robot.home());
  ASSERT_TRUE(at_home.ok());
  MotionResult out;
  motion.reset(r, robot.home(), at_home.q(), out);
  SampleGateResult sample;
  sample.reading = r;
  sample.reading.X_DH.position.z() -= 0.001;
  sample.device_dt = 1e-3;
  sample.sample_accepted = true;
  motion.tick(sample, out);
  ASSERT_EQ(out.motion_status, LoopStatus::kOk);
  const Vector6d moved = out.q_target;
  const Pose target = out.X_FM_command;
  EXPECT_LT(target.position.z(), robot.home_position.z());
  sample.sample_accepted = false;
  sample.reading.X_DH.position.z() -= 0.001;
  motion.tick(sample, out);
  EXPECT_EQ(out.q_target, moved);
  EXPECT_EQ(out.X_FM_command.position, target.position);
  EXPECT_EQ(out.mapper.status, MapperStatus::kOk);
}

}  // namespace
