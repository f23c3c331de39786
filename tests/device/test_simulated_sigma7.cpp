// SimulatedSigma7: joints consistent with the pose, scripts, the hand model yielding to the force,
// saturation and expiry of commands, fault injection, CSV replay.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "robossis/device/csv_replay_script.hpp"
#include "robossis/device/simulated_sigma7.hpp"
#include "robossis/sigma7/device_state.hpp"

namespace {

using namespace robossis;

std::shared_ptr<SineScript> sine_script() {
  Vector6d a, f, ph;
  a << 0.02, 0.015, 0.01, 0.3, 0.2, 0.25;
  f << 0.5, 0.7, 0.9, 0.4, 0.6, 0.8;
  ph << 0.0, 1.0, 2.0, 0.5, 1.5, 2.5;
  return std::make_shared<SineScript>(Pose{}, a, f, ph, 10.0);
}

TEST(DeviceScript, InterpolatePoseIsLinearAndTheQuaternionSlerp) {
  // Reference: a straight segment for the position, and Eigen's quaternion slerp (the constant-speed great
  // arc between the two orientations) for the rotation.
  const Pose a{Vector3d(0.01, -0.02, 0.03), Eigen::AngleAxisd(0.4, Vector3d(1, 2, -1).normalized()).toRotationMatrix()};
  const Pose b{Vector3d(-0.03, 0.05, 0.0), Eigen::AngleAxisd(-1.1, Vector3d(0, 1, 3).normalized()).toRotationMatrix()};
  const Eigen::Quaterniond qa(a.rotation), qb(b.rotation);
  for (double s : {0.0, 0.1, 0.25, 0.5, 0.8, 1.0}) {
    const Pose X = interpolate_pose(a, b, s);
    EXPECT_LT((X.position - ((1 - s) * a.position + s * b.position)).norm(), 1e-15) << s;
    EXPECT_LT((X.rotation - qa.slerp(s, qb).toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-14) << s;
  }
  EXPECT_LT((interpolate_pose(a, b, 1.0).rotation - b.rotation).cwiseAbs().maxCoeff(), 1e-14);
  // Hand case: halfway from the identity to 90 deg about z is 45 deg about z.
  const Pose z90{Vector3d::Zero(), Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()).toRotationMatrix()};
  EXPECT_LT((interpolate_pose(Pose{}, z90, 0.5).rotation -
             Eigen::AngleAxisd(M_PI / 4, Vector3d::UnitZ()).toRotationMatrix())
                .cwiseAbs()
                .maxCoeff(),
            1e-15);
}

TEST(SimulatedSigma7, JointsAreConsistentWithThePose) {
  const Sigma7Model model;
  SimulatedSigma7 dev(model, sine_script());
  ASSERT_EQ(dev.open(), DeviceResult::kOk);
  DeviceReading r;
  for (int k = 0; k < 3000; ++k) {
    ASSERT_EQ(dev.read(r), DeviceResult::kOk);
    EXPECT_EQ(r.sequence, static_cast<std::uint64_t>(k + 1));
    EXPECT_NEAR(r.time, 1e-3 * (k + 1), 1e-12);
    Sigma7Joints q;
    q << r.delta_joints, r.wrist_joints, r.gripper_angle;
    const Sigma7StateResult s = state_from_joints(model, q);
    ASSERT_TRUE(s.ok());
    EXPECT_LT((s.state.pose.position - r.X_DH.position).norm(), 1e-12);
    EXPECT_LT((s.state.pose.rotation - r.X_DH.rotation).cwiseAbs().maxCoeff(), 1e-12);
    const Sigma7JointsResult j = joints_from_state(model, r.X_DH, r.gripper_angle);
    ASSERT_TRUE(j.ok());
    EXPECT_LT((j.joints - q).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(SimulatedSigma7, KinematicModeFollowsTheLineScript) {
  const Sigma7Model model;
  const Pose a{Vector3d(0.0, 0.0, 0.0), Matrix3d::Identity()};
  const Pose b{Vector3d(0.03, -0.02, 0.01), Eigen::AngleAxisd(0.4, Vector3d(1, 1, 0).normalized()).toRotationMatrix()};
  auto line = std::make_shared<LineScript>(a, b, 1.0);
  SimulatedSigma7Options o;
  o.hand_model = false;
  SimulatedSigma7 dev(model, line, o);
  dev.open();
  DeviceReading r;
  for (int k = 0; k < 1500; ++k) {
    dev.read(r);
    ScriptSample s;
    line->sample(r.time, s);
    EXPECT_LT((r.X_DH.position - s.X_DH.position).norm(), 1e-9);
    EXPECT_LT((r.X_DH.rotation - s.X_DH.rotation).cwiseAbs().maxCoeff(), 1e-9);
  }
  EXPECT_LT((r.X_DH.position - b.position).norm(), 1e-9);
  // Twist = finite difference of the path: zero at the end.
  EXPECT_LT(r.V_D.linear.norm(), 1e-9);
}

TEST(SimulatedSigma7, HandYieldsToTheRenderedForce) {
  const Sigma7Model model;
  auto hold = std::make_shared<LineScript>(Pose{}, Pose{}, 1.0);
  SimulatedSigma7Options o;
  SimulatedSigma7 dev(model, hold, o);
  dev.open();
  ASSERT_EQ(dev.enable_forces(true), DeviceResult::kOk);
  DeviceReading r;
  const Vector3d F(3.0, -1.5, 2.0);  // [N], below the 12 N limit
  for (int k = 0; k < 4000; ++k) {
    dev.read(r);
    DeviceCommand c;
    c.force_D = F;
    c.expiry = r.time + 0.005;
    ASSERT_EQ(dev.write(c), DeviceResult::kOk);
  }
  // Static equilibrium of the hand spring: x = F / k.
  EXPECT_LT((r.X_DH.position - F / o.hand.stiffness).norm(), 1e-6);
  EXPECT_LT((dev.applied_force() - F).norm(), 1e-15);
}

TEST(SimulatedSigma7, SaturatesAndExpiresCommands) {
  const Sigma7Model model;
  auto hold = std::make_shared<LineScript>(Pose{}, Pose{}, 1.0);
  SimulatedSigma7 dev(model, hold);
  dev.open();
  DeviceReading r;
  dev.read(r);
  DeviceCommand c;
  c.force_D = Vector3d(30.0, 40.0, 0.0);  // 50 N
  c.torque_D = Vector3d(0.0, 0.0, 1.0);
  c.expiry = r.time + 0.0025;
  EXPECT_EQ(dev.write(c), DeviceResult::kOk);
  dev.read(r);  // forces disabled: nothing applied
  EXPECT_EQ(dev.applied_force().norm(), 0.0);
  dev.enable_forces(true);
  c.expiry = r.time + 0.0025;
  dev.write(c);
  dev.read(r);
  EXPECT_NEAR(dev.applied_force().norm(), 12.0, 1e-12);
  EXPECT_LT((dev.applied_force().normalized() - Vector3d(0.6, 0.8, 0.0)).norm(), 1e-15);
  EXPECT_NEAR(dev.applied_torque().norm(), 0.2, 1e-15);
  EXPECT_TRUE(dev.force_saturated());
  dev.read(r);
  dev.read(r);  // clock now past the expiry
  dev.read(r);
  EXPECT_EQ(dev.applied_force().norm(), 0.0);
  EXPECT_GT(dev.expired_ticks(), 0);
  DeviceCommand bad;
  bad.force_D.x() = NAN;
  EXPECT_EQ(dev.write(bad), DeviceResult::kRejected);
  EXPECT_EQ(dev.rejected_commands(), 1);
}

TEST(SimulatedSigma7, FaultInjection) {
  const Sigma7Model model;
  SimulatedSigma7 dev(model, sine_script());
  DeviceReading r;
  EXPECT_EQ(dev.read(r), DeviceResult::kNotOpen);
  dev.open();
  dev.enable_forces(true);
  dev.read(r);
  const DeviceReading before = r;
  dev.inject_fault(SimulatedFault::kFreeze);
  for (int k = 0; k < 5; ++k) {
    ASSERT_EQ(dev.read(r), DeviceResult::kOk);
    EXPECT_EQ(r.sequence, before.sequence);
    EXPECT_EQ(r.X_DH.position, before.X_DH.position);
  }
  dev.inject_fault(SimulatedFault::kNonFinite);
  ASSERT_EQ(dev.read(r), DeviceResult::kOk);
  EXPECT_GT(r.sequence, before.sequence);
  EXPECT_FALSE(r.X_DH.position.allFinite());
  EXPECT_FALSE(r.V_D.is_finite());
  dev.inject_fault(SimulatedFault::kDisconnect);
  EXPECT_EQ(dev.read(r), DeviceResult::kFault);
  EXPECT_EQ(dev.state(), DeviceState::kFault);
  EXPECT_EQ(dev.fault_reason(), FaultReason::kDisconnected);
  EXPECT_EQ(r.fault, FaultReason::kDisconnected);
  EXPECT_EQ(dev.write(DeviceCommand{}), DeviceResult::kFault);
  EXPECT_EQ(dev.enable_forces(true), DeviceResult::kFault);  // still gone
  dev.clear_fault();
  EXPECT_EQ(dev.state(), DeviceState::kFault);  // stays in fault until re-enabled
  EXPECT_EQ(dev.enable_forces(true), DeviceResult::kOk);
  EXPECT_EQ(dev.state(), DeviceState::kEnabled);
  ASSERT_EQ(dev.read(r), DeviceResult::kOk);
  EXPECT_TRUE(r.X_DH.position.allFinite());

  // Timing jitter: intervals within +-30 % of the period, mean close to it, and not all equal.
  dev.set_timing_jitter(0.3);
  double t0 = r.time, lo = 1.0, hi = 0.0;
  const int n = 20000;
  const double start = r.time;
  for (int k = 0; k < n; ++k) {
    dev.read(r);
    const double d = r.time - t0;
    t0 = r.time;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  EXPECT_GE(lo, 0.7e-3 - 1e-12);
  EXPECT_LE(hi, 1.3e-3 + 1e-12);
  EXPECT_LT(lo, 0.75e-3);
  EXPECT_GT(hi, 1.25e-3);
  EXPECT_NEAR((r.time - start) / n, 1e-3, 1e-5);
}

TEST(SimulatedSigma7, WorkspaceStopsTheHandle) {
  const Sigma7Model model;
  const Pose far{Vector3d(0.2, 0.0, 0.0), Matrix3d::Identity()};  // beyond the 75 mm sphere
  SimulatedSigma7Options o;
  o.hand_model = false;
  SimulatedSigma7 dev(model, std::make_shared<LineScript>(Pose{}, far, 0.5), o);
  dev.open();
  DeviceReading r;
  for (int k = 0; k < 800; ++k) {
    dev.read(r);
    ASSERT_LE(r.X_DH.position.norm(), o.capabilities.workspace_radius + 1e-12);
  }
}

TEST(SimulatedSigma7, ReplaysACsv) {
  const auto path = std::filesystem::temp_directory_path() / "robossis_replay_test.csv";
  {
    std::ofstream f(path);
    f << std::setprecision(17);
    f << "time,dev_x,dev_y,dev_z,dev_qw,dev_qx,dev_qy,dev_qz,buttons\n";
    for (int k = 0; k <= 100; ++k) {
      const double t = 0.01 * k;
      const Eigen::Quaterniond q(Eigen::AngleAxisd(0.5 * t, Vector3d::UnitZ()));
      f << 1.0 + t << "," << 0.01 * t << "," << -0.02 * t << ",0," << q.w() << "," << q.x() << "," << q.y() << ","
        << q.z() << "," << (k >= 50 ? 1 : 0) << "\n";
    }
  }
  auto replay = std::make_shared<CsvReplayScript>(path.string());
  EXPECT_EQ(replay->size(), 101u);
  EXPECT_NEAR(replay->duration(), 1.0, 1e-12);
  ScriptSample s;
  replay->sample(0.505, s);  // between rows: linear / geodesic interpolation (the path is linear in t)
  EXPECT_LT((s.X_DH.position - Vector3d(0.00505, -0.0101, 0.0)).norm(), 1e-12);
  EXPECT_LT((s.X_DH.rotation - Eigen::AngleAxisd(0.2525, Vector3d::UnitZ()).toRotationMatrix()).cwiseAbs().maxCoeff(),
            1e-12);
  EXPECT_EQ(s.buttons, 1u);
  replay->sample(0.2, s);
  EXPECT_EQ(s.buttons, 0u);
  std::filesystem::remove(path);
  EXPECT_THROW(CsvReplayScript((std::filesystem::temp_directory_path() / "robossis_no_such_file.csv").string()),
               FileError);
}

TEST(SimulatedSigma7, FractureReductionScriptPhases) {
  FractureReductionParameters p;
  auto s = fracture_reduction_script(p);
  ScriptSample x;
  const double t_traction = p.hold + p.traction_time;
  s->sample(t_traction, x);
  EXPECT_LT((x.X_DH.position - p.traction * p.femur_axis_D).norm(), 1e-15);
  s->sample(t_traction + p.derotation_time, x);
  EXPECT_NEAR(so3_log(x.X_DH.rotation).dot(p.femur_axis_D), p.derotation, 1e-12);
  s->sample(s->duration(), x);
  EXPECT_NEAR(x.X_DH.position.dot(p.femur_axis_D), p.traction - p.push + p.back_off, 1e-15);
  EXPECT_THROW((void)LineScript(Pose{}, Pose{}, 0.0), InvalidArgument);
}

}  // namespace
