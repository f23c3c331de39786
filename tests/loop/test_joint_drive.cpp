// JointDrive: settles on the target, saturates with a status, tracks a ramp with the feed-forward, ideal
// mode is exact, and the PD step response matches the closed form of a damped oscillator.
#include <cmath>

#include <gtest/gtest.h>

#include "robossis/loop/joint_drive.hpp"

namespace {

using namespace robossis;

TEST(JointDrive, StepResponseMatchesTheDampedOscillator) {
  JointDriveParameters p;
  p.velocity_feedforward = false;
  p.linear = {1.0e4, 100.0, 1e9, 1.0};  // omega_n = 100 rad/s, zeta = 0.5, no saturation
  p.rotary = {1.0e4, 100.0, 1e9, 1.0};
  JointDrive d(p);
  d.reset(Vector6d::Zero());
  Vector6d target = Vector6d::Constant(0.01);
  d.step(Vector6d::Zero(), 1e-3);  // previous target 0 so the first step has no feed-forward either way
  const double wn = 100.0, z = 0.5, wd = wn * std::sqrt(1 - z * z);
  double t = 0.0, max_err = 0.0;
  for (int k = 0; k < 200; ++k) {
    d.step(target, 1e-4);
    t += 1e-4;
    const double x = 0.01 * (1 - std::exp(-z * wn * t) * (std::cos(wd * t) + z * wn / wd * std::sin(wd * t)));
    max_err = std::max(max_err, std::abs(d.state().q[0] - x));
  }
  EXPECT_LT(max_err, 0.01 * 0.01);  // 1 % of the step (semi-implicit Euler, omega h = 0.01)
}

TEST(JointDrive, SettlesSaturatesAndTracksRamps) {
  JointDrive d;  // defaults
  d.reset(Vector6d::Zero());
  Vector6d target;
  target << 0.05, 0.3, 0.05, 0.3, 0.05, 0.3;  // large steps: 10 kN / 600 N m demanded
  d.step(target, 1e-3);
  EXPECT_EQ(d.state().saturated, 0x3F);
  EXPECT_NEAR(std::abs(d.state().effort[0]), 500.0, 1e-9);
  EXPECT_NEAR(std::abs(d.state().effort[1]), 50.0, 1e-9);
  for (int k = 0; k < 2000; ++k) d.step(target, 1e-3);
  EXPECT_LT((d.state().q - target).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(d.state().saturated, 0);
  // Ramp at 10 mm/s and 0.1 rad/s: with the velocity feed-forward the lag stays below one tick's motion of
  // the (piecewise-constant) target; without it the drive lags by about b v / k (Unreal's zero velocity target).
  Vector6d q = target;
  const Vector6d v = (Vector6d() << 0.01, 0.1, 0.01, 0.1, 0.01, 0.1).finished();
  for (int k = 0; k < 1000; ++k) {
    q += 1e-3 * v;
    d.step(q, 1e-3);
  }
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(d.state().q[i] - q[i]), v[i] * 1e-3) << i;
  JointDriveParameters nf;
  nf.velocity_feedforward = false;
  JointDrive e(nf);
  e.reset(target);
  Vector6d q2 = target;
  for (int k = 0; k < 1000; ++k) {
    q2 += 1e-3 * v;
    e.step(q2, 1e-3);
  }
  EXPECT_NEAR(q2[1] - e.state().q[1], nf.rotary.damping * v[1] / nf.rotary.stiffness, v[1] * 1e-3);
  EXPECT_FALSE(d.step(Vector6d::Constant(NAN), 1e-3));
  EXPECT_FALSE(d.step(q, 0.0));
}

TEST(JointDrive, IdealModeIsExact) {
  JointDriveParameters p;
  p.mode = DriveMode::kIdeal;
  JointDrive d(p);
  d.reset(Vector6d::Zero());
  const Vector6d t = Vector6d::LinSpaced(0.1, 0.6);
  d.step(t, 1e-3);
  EXPECT_EQ(d.state().q, t);
  EXPECT_THROW(JointDrive(JointDriveParameters{{-1.0, 1.0, 1.0, 1.0}, {1.0, 1.0, 1.0, 1.0}}), InvalidArgument);
}

}  // namespace
