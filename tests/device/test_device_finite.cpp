/// Finite input never gives a non-finite output with a success status: device scripts (construction
/// bounds, NaN / infinite sample times).
/// References: the closed forms of the scripts at t = 0 and t = duration.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "robossis/device/csv_replay_script.hpp"
#include "robossis/device/device_script.hpp"
#include "support/expect_invalid.hpp"

namespace {

using namespace robossis;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using robossis::test::expect_invalid;

Vector6d v6(double a, double b, double c, double d, double e, double f) {
  Vector6d v;
  v << a, b, c, d, e, f;
  return v;
}

TEST(SineScriptFinite, RejectsAmplitudesRatesAndFrequenciesBeyondTheBounds) {
  const Vector6d zero = Vector6d::Zero(), f = Vector6d::Constant(0.5);
  expect_invalid([&] { (void)SineScript(Pose{}, v6(1e300, 0, 0, 0, 0, 0), f, zero, 10.0); }, "amplitude[0] = 1e+300");
  expect_invalid([&] { (void)SineScript(Pose{}, v6(0, 0, 0, 0, 0, -1e154), f, zero, 10.0); }, "amplitude[5]");
  expect_invalid([&] { (void)SineScript(Pose{}, v6(0, 0, 0, 0, 0, kSineScriptMaxAmplitude * 1.01), f, zero, 10.0); },
                 "amplitude[5]");
  // 0.5 m at 1 kHz: a peak speed of 3.1e3 m/s.
  expect_invalid([&] { (void)SineScript(Pose{}, v6(0.5, 0, 0, 0, 0, 0), Vector6d::Constant(1e3), zero, 10.0); },
                 "peak rate");
  // A zero amplitude does not excuse an argument 2 pi f t that overflows.
  expect_invalid([&] { (void)SineScript(Pose{}, zero, v6(0, 1e300, 0, 0, 0, 0), zero, 10.0); }, "frequency_hz[1]");
  expect_invalid([&] { (void)SineScript(Pose{}, zero, f, v6(0, 0, 1e300, 0, 0, 0), 10.0); }, "phase[2]");
  expect_invalid([&] { (void)SineScript(Pose{}, zero, f, zero, 1e300); }, "duration");
  // At the bounds it is accepted.
  EXPECT_NO_THROW((void)SineScript(Pose{}, Vector6d::Constant(kSineScriptMaxAmplitude), zero, zero, 10.0));
}

TEST(SineScriptFinite, NanTimeHoldsTheStartAndInfiniteTimesClamp) {
  const Vector6d a = v6(0.02, 0.015, 0.01, 0.3, 0.2, 0.25), f = v6(0.5, 0.7, 0.9, 0.4, 0.6, 0.8),
                 ph = v6(0.0, 1.0, 2.0, 0.5, 1.5, 2.5);
  const Vector3d c(0.01, -0.02, 0.03);
  const SineScript s(Pose{c, Matrix3d::Identity()}, a, f, ph, 10.0);
  const auto closed_form = [&](double t) {
    Vector6d x;
    for (int i = 0; i < 6; ++i) x[i] = a[i] * std::sin(2 * EIGEN_PI * f[i] * t + ph[i]);
    return x;
  };
  for (const double t : {kNan, -kInf, -1.0}) {
    ScriptSample out;
    s.sample(t, out);
    const Vector6d x = closed_form(0.0);
    EXPECT_LT((out.X_DH.position - (c + x.head<3>())).norm(), 1e-15) << "t = " << t;
    const Matrix3d R_ref = Eigen::AngleAxisd(x.tail<3>().norm(), x.tail<3>().normalized()).toRotationMatrix();
    EXPECT_LT((out.X_DH.rotation - R_ref).cwiseAbs().maxCoeff(), 1e-15) << "t = " << t;
  }
  ScriptSample end;
  s.sample(kInf, end);
  EXPECT_LT((end.X_DH.position - (c + closed_form(10.0).head<3>())).norm(), 1e-15);
}

TEST(LineScriptFinite, NanTimeHoldsTheStart) {
  const Pose a{Vector3d(0.01, 0.02, -0.03), Eigen::AngleAxisd(0.2, Vector3d::UnitY()).toRotationMatrix()};
  const Pose b{Vector3d(-0.02, 0.0, 0.01), Eigen::AngleAxisd(-0.4, Vector3d::UnitX()).toRotationMatrix()};
  const LineScript line(a, b, 2.0);
  ScriptSample out;
  line.sample(kNan, out);
  ASSERT_TRUE(out.X_DH.is_finite());
  EXPECT_LT((out.X_DH.position - a.position).norm(), 1e-15);
  EXPECT_LT((out.X_DH.rotation - a.rotation).cwiseAbs().maxCoeff(), 1e-15);
  line.sample(kInf, out);
  EXPECT_LT((out.X_DH.position - b.position).norm(), 1e-15);
  EXPECT_LT((out.X_DH.rotation - b.rotation).cwiseAbs().maxCoeff(), 1e-12);
  line.sample(-kInf, out);
  EXPECT_LT((out.X_DH.position - a.position).norm(), 1e-15);
}

TEST(WaypointScriptFinite, NanTimeHoldsTheFirstWaypointAndGarbageGripperIsRejected) {
  std::vector<Waypoint> w(2);
  w[0].time = 0.5;
  w[0].pose.position = Vector3d(0.01, 0, 0);
  w[0].gripper_angle = 0.1;
  w[1].time = 1.5;
  w[1].pose.position = Vector3d(0.03, 0, 0);
  const WaypointScript s(w);
  ScriptSample out;
  s.sample(kNan, out);
  EXPECT_EQ(out.X_DH.position, w[0].pose.position);
  EXPECT_EQ(out.gripper_angle, 0.1);
  w[1].gripper_angle = 1e308;
  expect_invalid([&] { (void)WaypointScript(w); }, "waypoint 1 gripper_angle = 1e+308");
  w[1].gripper_angle = kNan;
  expect_invalid([&] { (void)WaypointScript(w); }, "waypoint 1 gripper_angle");
  // Finite positions whose difference overflows: every sample between them would be Inf.
  w[1].gripper_angle = 0;
  w[0].pose.position = Vector3d(1e308, 0, 0);
  w[1].pose.position = Vector3d(-1e308, 0, 0);
  expect_invalid([&] { (void)WaypointScript(w); }, "waypoint 1 - waypoint 0");
  w[1].pose.position = Vector3d(1e308, 0, 0);  // far but equal: every sample is that point
  const WaypointScript far(w);
  far.sample(1.0, out);
  EXPECT_EQ(out.X_DH.position, w[0].pose.position);
}

TEST(CsvReplayScriptFinite, NanTimeHoldsTheFirstRowAndGarbageGripperIsRejected) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string good = (dir / "robossis_finite_replay_good.csv").string();
  const std::string bad = (dir / "robossis_finite_replay_bad.csv").string();
  {
    std::ofstream f(good);
    f << "time,dev_x,dev_y,dev_z,dev_qw,dev_qx,dev_qy,dev_qz,gripper\n"
      << "1.0,0.01,0,0,1,0,0,0,0.2\n"
      << "2.0,0.02,0,0,1,0,0,0,0.3\n";
    std::ofstream g(bad);
    g << "time,dev_x,dev_y,dev_z,dev_qw,dev_qx,dev_qy,dev_qz,gripper\n"
      << "1.0,0.01,0,0,1,0,0,0,0.2\n"
      << "2.0,0.02,0,0,1,0,0,0,1e308\n";
  }
  const CsvReplayScript s(good);
  ScriptSample out;
  s.sample(kNan, out);
  EXPECT_EQ(out.X_DH.position, Vector3d(0.01, 0, 0));
  EXPECT_EQ(out.gripper_angle, 0.2);
  expect_invalid([&] { (void)CsvReplayScript(bad); }, "line 3");
  {
    std::ofstream g(bad);
    g << "time,dev_x,dev_y,dev_z,dev_qw,dev_qx,dev_qy,dev_qz\n"
      << "1.0,1e308,0,0,1,0,0,0\n"
      << "2.0,-1e308,0,0,1,0,0,0\n";
  }
  expect_invalid([&] { (void)CsvReplayScript(bad); }, "line 3: position");
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

TEST(FractureReductionFinite, RejectsALateralDirectionAlongTheFemurAxis) {
  FractureReductionParameters p;
  p.lateral_D = p.femur_axis_D;
  expect_invalid([&] { (void)fracture_reduction_script(p); }, "lateral_D");
  p.lateral_D = -p.femur_axis_D;
  expect_invalid([&] { (void)fracture_reduction_script(p); }, "lateral_D");
  p.lateral_D = Vector3d::UnitX();
  EXPECT_NO_THROW((void)fracture_reduction_script(p));
}

}  // namespace
