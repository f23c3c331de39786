// TeleopMapper: increments below the caps, speeds above them, the paper's eq. 1-2 on a hand-computed case,
// clutch, locks, the workspace guard and refused steps.
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "robossis/robot/ik.hpp"
#include "robossis/robot/model.hpp"
#include "robossis/teleop/mapper.hpp"
#include "support/random.hpp"

namespace {

using robossis::Matrix3d;
using robossis::MapperMode;
using robossis::MapperOutput;
using robossis::MapperStatus;
using robossis::TeleopMapper;
using robossis::Vector3d;
using robossis::test::Rng;

Matrix3d axis_angle(double a, const Vector3d& axis) {
  return Eigen::AngleAxisd(a, axis.normalized()).toRotationMatrix();
}

// Roll-pitch-yaw (alpha, beta, gamma) of R = Rz(gamma) Ry(beta) Rx(alpha), read here from the matrix entries
// (R20 = -sin beta, R21 / R22 = tan alpha, R10 / R00 = tan gamma) away from gimbal lock, as the reference
// for the library's own conversion.
Vector3d reference_rpy(const Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0))};
}
Matrix3d rz_ry_rx(double alpha, double beta, double gamma) {
  return axis_angle(gamma, Vector3d::UnitZ()) * axis_angle(beta, Vector3d::UnitY()) *
         axis_angle(alpha, Vector3d::UnitX());
}

TEST(TeleopMapper, BelowCapsIncrementsEqualScaledDeviceIncrements) {
  Rng rng(11);
  const double scale = 0.37, dt = 1e-3;
  for (MapperMode mode : {MapperMode::kSo3, MapperMode::kPaper}) {
    TeleopMapper m(0.5, 3.0, scale, mode);
    const Matrix3d R_FD = robossis::test::uniform_rotation(rng);
    m.set_registration(R_FD);
    Vector3d p = Vector3d(0.01, -0.02, 0.005);
    Matrix3d R = axis_angle(0.3, Vector3d(1, 2, 3));
    m.reset(p, R, Vector3d(0.0, 0.0, 0.25), axis_angle(0.1, Vector3d(0, 0, 1)));
    for (int k = 0; k < 200; ++k) {
      const Vector3d dp = robossis::test::uniform_vector(rng, -1e-4, 1e-4);  // <= 0.17 m/s x 0.37
      const Vector3d dw = robossis::test::uniform_vector(rng, -1e-3, 1e-3);  // <= 1.7 rad/s
      const Vector3d P0 = m.robot_position();
      const Matrix3d R0 = m.robot_rotation();
      const Matrix3d Rd0 = R;
      p += dp;
      R = robossis::so3_exp(dw) * R;
      const MapperOutput o = m.step(p, R, dt);
      ASSERT_EQ(o.status, MapperStatus::kOk);
      EXPECT_FALSE(o.linear_capped);
      EXPECT_FALSE(o.angular_capped);
      EXPECT_LT((o.robot_position - P0 - scale * (R_FD * dp)).cwiseAbs().maxCoeff(), 1e-12) << "step " << k;
      if (mode == MapperMode::kSo3) {
        // Robot rotation increment = the device increment seen in {F}: R_FD dR R_FD^T.
        const Matrix3d dR_robot = o.robot_rotation * R0.transpose();
        const Matrix3d dR_dev = R * Rd0.transpose();
        EXPECT_LT((dR_robot - R_FD * dR_dev * R_FD.transpose()).cwiseAbs().maxCoeff(), 1e-12) << "step " << k;
      } else {
        // Eq. 1 on the registered roll-pitch-yaw angles.
        const Vector3d a_dev1 = reference_rpy(R_FD * R * R_FD.transpose());
        const Vector3d a_dev0 = reference_rpy(R_FD * Rd0 * R_FD.transpose());
        const Vector3d a_rob1 = reference_rpy(o.robot_rotation);
        const Vector3d a_rob0 = reference_rpy(R0);
        for (int i = 0; i < 3; ++i)
          EXPECT_NEAR(robossis::wrap_to_pi(a_rob1[i] - a_rob0[i]), robossis::wrap_to_pi(a_dev1[i] - a_dev0[i]), 1e-12);
      }
    }
  }
}

TEST(TeleopMapper, AboveCapsRobotSpeedEqualsCap) {
  Rng rng(12);
  const double vmax = 0.02, wmax = 0.4, dt = 1e-3, scale = 2.0;
  for (MapperMode mode : {MapperMode::kSo3, MapperMode::kPaper}) {
    TeleopMapper m(vmax, wmax, scale, mode);
    Vector3d p = Vector3d::Zero();
    Matrix3d R = Matrix3d::Identity();
    m.reset(p, R, Vector3d(0.0, 0.0, 0.25), Matrix3d::Identity());
    for (int k = 0; k < 100; ++k) {
      const Vector3d dp = 1e-3 * robossis::test::unit_vector(rng);  // 2 m/s after scale: 100x the cap
      const Vector3d dw = 0.01 * robossis::test::unit_vector(rng);  // 10 rad/s
      const Vector3d P0 = m.robot_position();
      const Matrix3d R0 = m.robot_rotation();
      const Vector3d a0 = reference_rpy(R0);
      const Vector3d ad0 = reference_rpy(R);
      p += dp;
      R = robossis::so3_exp(dw) * R;
      const MapperOutput o = m.step(p, R, dt);
      ASSERT_EQ(o.status, MapperStatus::kOk);
      EXPECT_TRUE(o.linear_capped);
      EXPECT_TRUE(o.angular_capped);
      const Vector3d dP = o.robot_position - P0;
      EXPECT_NEAR(dP.norm() / dt, vmax, 1e-12);
      EXPECT_NEAR(dP.normalized().dot(dp.normalized()), 1.0, 1e-12);  // the direction is kept
      if (mode == MapperMode::kSo3) {
        const Vector3d phi = robossis::so3_log(Matrix3d(o.robot_rotation * R0.transpose()));
        EXPECT_NEAR(phi.norm() / dt, wmax, 1e-12);
        EXPECT_NEAR(phi.normalized().dot(dw.normalized()), 1.0, 1e-9);
      } else {
        // Paper: the capped quantity is the rpy increment.
        const Vector3d a1 = reference_rpy(o.robot_rotation);
        Vector3d da;
        for (int i = 0; i < 3; ++i) da[i] = robossis::wrap_to_pi(a1[i] - a0[i]);
        EXPECT_NEAR(da.norm() / dt, wmax, 1e-9);
        const Vector3d ad1 = reference_rpy(R);
        Vector3d dad;
        for (int i = 0; i < 3; ++i) dad[i] = robossis::wrap_to_pi(ad1[i] - ad0[i]);
        EXPECT_NEAR(o.angular_scale, wmax / (dad.norm() / dt), 1e-9);
      }
    }
  }
}

// Paper eq. 1-2, worked by hand. Device from the origin; dt = 1 ms; Max_v = 0.05 m/s, Max_w = 2 rad/s.
TEST(TeleopMapper, PaperModeReproducesEquations1And2) {
  TeleopMapper m(0.05, 2.0, 1.0, "paper");
  EXPECT_EQ(m.mode(), MapperMode::kPaper);
  m.reset(Vector3d::Zero(), Matrix3d::Identity(), Vector3d(0.0, 0.0, 0.25), Matrix3d::Identity());
  // Step 1: dx = (0.003, 0.004, 0) m -> |v| = 5 m/s > 0.05: S_v = 0.01, robot dx = (3e-5, 4e-5, 0).
  //         d(alpha) = 0.001 rad -> |w| = 1 rad/s <= 2: S_w = 1.
  const Matrix3d Rx = Eigen::AngleAxisd(0.001, Vector3d::UnitX()).toRotationMatrix();
  MapperOutput o = m.step(Vector3d(0.003, 0.004, 0.0), Rx, 1e-3);
  ASSERT_EQ(o.status, MapperStatus::kOk);
  EXPECT_NEAR(o.linear_scale, 0.01, 1e-15);
  EXPECT_EQ(o.angular_scale, 1.0);
  EXPECT_LT((o.robot_position - Vector3d(3e-5, 4e-5, 0.25)).norm(), 1e-15);
  EXPECT_LT((o.robot_rotation - Rx).cwiseAbs().maxCoeff(), 1e-15);
  // Step 2: no translation; (beta, gamma) go 0 -> (0.004, 0.003): |w| = 5 rad/s > 2: S_w = 0.4, so the
  // robot goes to (alpha, beta, gamma) = (0.001, 0.0016, 0.0012), R = Rz(0.0012) Ry(0.0016) Rx(0.001).
  const Matrix3d Rd = Eigen::AngleAxisd(0.003, Vector3d::UnitZ()).toRotationMatrix() *
                      Eigen::AngleAxisd(0.004, Vector3d::UnitY()).toRotationMatrix() * Rx;
  o = m.step(Vector3d(0.003, 0.004, 0.0), Rd, 1e-3);
  ASSERT_EQ(o.status, MapperStatus::kOk);
  EXPECT_NEAR(o.angular_scale, 0.4, 1e-12);
  EXPECT_EQ(o.linear_scale, 1.0);
  const Matrix3d expected = Eigen::AngleAxisd(0.0012, Vector3d::UnitZ()).toRotationMatrix() *
                            Eigen::AngleAxisd(0.0016, Vector3d::UnitY()).toRotationMatrix() *
                            Eigen::AngleAxisd(0.001, Vector3d::UnitX()).toRotationMatrix();
  EXPECT_LT((o.robot_rotation - expected).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((o.robot_position - Vector3d(3e-5, 4e-5, 0.25)).norm(), 1e-15);
  // Step 3 with the device twist (Algorithm 1 line 9): |v| = 10 m/s from the SDK, dx = (0, 0, 0.001):
  // S_v = 0.005 whatever the increment says.
  robossis::Twist V;
  V.linear = Vector3d(10.0, 0.0, 0.0);
  o = m.step(Vector3d(0.003, 0.004, 0.001), Rd, V, 1e-3);
  EXPECT_NEAR(o.linear_scale, 0.005, 1e-15);
  EXPECT_LT((o.robot_position - Vector3d(3e-5, 4e-5, 0.25 + 5e-6)).norm(), 1e-15);
}

TEST(TeleopMapper, PaperAndSo3ModesDifferAwayFromIdentity) {
  // Same device rotation increment about x at a device pitched by 60 deg: so3 reproduces it, the paper's
  // Euler differences do not (their increment depends on where the device is).
  const Matrix3d R0 = axis_angle(1.0472, Vector3d::UnitY());
  const Matrix3d R1 = axis_angle(0.001, Vector3d::UnitX()) * R0;
  TeleopMapper a(1.0, 10.0, 1.0, MapperMode::kSo3), b(1.0, 10.0, 1.0, MapperMode::kPaper);
  a.reset(Vector3d::Zero(), R0, Vector3d(0, 0, 0.25), Matrix3d::Identity());
  b.reset(Vector3d::Zero(), R0, Vector3d(0, 0, 0.25), Matrix3d::Identity());
  const Matrix3d Ra = a.step(Vector3d::Zero(), R1, 1e-3).robot_rotation;
  const Matrix3d Rb = b.step(Vector3d::Zero(), R1, 1e-3).robot_rotation;
  EXPECT_LT((robossis::so3_log(Ra) - Vector3d(0.001, 0.0, 0.0)).norm(), 1e-12);
  EXPECT_GT(robossis::so3_log(Matrix3d(Rb * Ra.transpose())).norm(), 1e-4);
}

TEST(TeleopMapper, ClutchCausesNoJump) {
  TeleopMapper m(1.0, 5.0, 0.5);
  m.reset(Vector3d::Zero(), Matrix3d::Identity(), Vector3d(0, 0, 0.25), Matrix3d::Identity());
  Vector3d p(0.001, 0, 0);
  m.step(p, Matrix3d::Identity(), 1e-3);
  const Vector3d held = m.robot_position();
  const Matrix3d held_R = m.robot_rotation();
  m.set_clutch(true);
  Matrix3d R = Matrix3d::Identity();
  for (int k = 0; k < 50; ++k) {  // the hand repositions by 25 mm and 0.5 rad while clutched
    p += Vector3d(0.0005, 0.0, 0.0);
    R = axis_angle(0.01, Vector3d::UnitZ()) * R;
    const MapperOutput o = m.step(p, R, 1e-3);
    EXPECT_EQ(o.status, MapperStatus::kClutched);
    EXPECT_EQ(o.robot_position, held);
    EXPECT_EQ(o.robot_rotation, held_R);
  }
  m.set_clutch(false);
  MapperOutput o = m.step(p, R, 1e-3);  // release without moving: nothing moves
  EXPECT_EQ(o.status, MapperStatus::kOk);
  EXPECT_LT((o.robot_position - held).norm(), 1e-15);
  EXPECT_LT((o.robot_rotation - held_R).cwiseAbs().maxCoeff(), 1e-15);
  o = m.step(p + Vector3d(0, 0.0002, 0), R, 1e-3);  // then only the new increment
  EXPECT_LT((o.robot_position - held - Vector3d(0, 0.0001, 0)).norm(), 1e-15);
}

TEST(TeleopMapper, LocksHold) {
  Rng rng(13);
  TeleopMapper m(1.0, 5.0, 1.0);
  m.set_locks(robossis::kLockZ | robossis::kLockRotX | robossis::kLockRotY);
  const Matrix3d R_FD = robossis::test::uniform_rotation(rng);
  m.set_registration(R_FD);
  Vector3d p = Vector3d::Zero();
  Matrix3d R = Matrix3d::Identity();
  m.reset(p, R, Vector3d(0, 0, 0.25), Matrix3d::Identity());
  for (int k = 0; k < 200; ++k) {
    const Matrix3d R0 = m.robot_rotation();
    p += robossis::test::uniform_vector(rng, -2e-4, 2e-4);
    R = robossis::so3_exp(robossis::test::uniform_vector(rng, -2e-3, 2e-3)) * R;
    const MapperOutput o = m.step(p, R, 1e-3);
    EXPECT_EQ(o.robot_position.z(), 0.25);
    const Vector3d phi = robossis::so3_log(Matrix3d(o.robot_rotation * R0.transpose()));
    EXPECT_LT(std::abs(phi.x()) + std::abs(phi.y()), 1e-14);
  }
  // Only rotation about z of {F} accumulated: the robot z axis never tilted.
  EXPECT_LT((m.robot_rotation().col(2) - Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_GT(std::abs(m.robot_position().x()) + std::abs(m.robot_position().y()), 1e-3);
}

TEST(TeleopMapper, WorkspaceGuardNeverSendsAnUnreachableTarget) {
  const robossis::RobossisModel model = robossis::make_robossis_model<double>();
  for (auto guard : {robossis::WorkspaceGuardMode::kHold, robossis::WorkspaceGuardMode::kBoundary}) {
    Rng rng(14);
    TeleopMapper m(10.0, 50.0, 1.0);
    m.set_workspace_guard(model, guard);
    Vector3d p = Vector3d::Zero();
    Matrix3d R = Matrix3d::Identity();
    m.reset(p, R, model.home_position, model.home_rotation);
    int guarded = 0, boundary = 0;
    for (int k = 0; k < 3000; ++k) {  // a drifting random walk that keeps hitting the workspace limits
      const Vector3d P0 = m.robot_position();
      const Matrix3d R0 = m.robot_rotation();
      p += robossis::test::uniform_vector(rng, -0.004, 0.004) + Vector3d(0.0005, 0.0, 0.0005);
      R = robossis::so3_exp(robossis::test::uniform_vector(rng, -0.03, 0.03)) * R;
      const MapperOutput o = m.step(p, R, 1e-3);
      ASSERT_TRUE(robossis::ik(model, o.robot_position, o.robot_rotation).ok()) << "step " << k;
      if (o.guarded()) {
        ++guarded;
        EXPECT_NE(o.guard_ik, robossis::IkStatus::kOk);
        if (o.status == MapperStatus::kGuardHeld) {
          EXPECT_EQ(o.robot_position, P0);
          EXPECT_EQ(o.robot_rotation, R0);
        } else {
          ++boundary;
          EXPECT_GT(o.guard_fraction, 0.0);
          EXPECT_LT(o.guard_fraction, 1.0);
        }
      }
    }
    EXPECT_GT(guarded, 100) << "the walk must reach the workspace boundary";
    if (guard == robossis::WorkspaceGuardMode::kBoundary) {
      EXPECT_GT(boundary, 0);
    } else {
      EXPECT_EQ(boundary, 0);
    }
  }
}

TEST(TeleopMapper, RefusesBadStepsAndHolds) {
  TeleopMapper m(1.0, 1.0);
  EXPECT_EQ(m.step(Vector3d::Zero(), Matrix3d::Identity(), 1e-3).status, MapperStatus::kNotReset);
  m.reset(Vector3d::Zero(), Matrix3d::Identity(), Vector3d(0, 0, 0.25), Matrix3d::Identity());
  for (double dt : {0.0, -1e-3, std::nan(""), std::numeric_limits<double>::infinity()}) {
    const MapperOutput o = m.step(Vector3d(1e-4, 0, 0), Matrix3d::Identity(), dt);
    EXPECT_EQ(o.status, MapperStatus::kInvalidDt) << dt;
    EXPECT_EQ(o.robot_position, Vector3d(0, 0, 0.25));
  }
  EXPECT_EQ(m.step(Vector3d(NAN, 0, 0), Matrix3d::Identity(), 1e-3).status, MapperStatus::kInvalidInput);
  EXPECT_EQ(m.step(Vector3d::Zero(), Matrix3d(2.0 * Matrix3d::Identity()), 1e-3).status, MapperStatus::kInvalidInput);
  // After the refusals the next good step is measured from the last accepted sample.
  const MapperOutput o = m.step(Vector3d(1e-4, 0, 0), Matrix3d::Identity(), 1e-3);
  EXPECT_EQ(o.status, MapperStatus::kOk);
  EXPECT_LT((o.robot_position - Vector3d(1e-4, 0, 0.25)).norm(), 1e-15);
}

TEST(TeleopMapper, BoundaryChecksAndForceMapping) {
  EXPECT_THROW(TeleopMapper(0.0, 1.0), robossis::InvalidArgument);
  EXPECT_THROW(TeleopMapper(1.0, -1.0), robossis::InvalidArgument);
  EXPECT_THROW(TeleopMapper(1.0, 1.0, 0.0), robossis::InvalidArgument);
  EXPECT_THROW(TeleopMapper(1.0, 1.0, 1.0, "euler"), robossis::InvalidArgument);
  const double inf = std::numeric_limits<double>::infinity();
  TeleopMapper m(inf, inf);  // no caps
  EXPECT_THROW(m.set_registration(Matrix3d(2.0 * Matrix3d::Identity())), robossis::InvalidArgument);
  EXPECT_THROW(m.reset(Vector3d::Zero(), Matrix3d::Zero(), Vector3d::Zero(), Matrix3d::Identity()),
               robossis::InvalidArgument);
  const robossis::RobossisModel model = robossis::make_robossis_model<double>();
  m.set_workspace_guard(model, robossis::WorkspaceGuardMode::kHold);
  EXPECT_THROW(m.reset(Vector3d::Zero(), Matrix3d::Identity(), Vector3d(0, 0, 1.0), Matrix3d::Identity()),
               robossis::InvalidArgument);
  Rng rng(15);
  const Matrix3d R_FD = robossis::test::uniform_rotation(rng);
  m.set_registration(R_FD);
  const Vector3d f(1.0, -2.0, 3.0);
  EXPECT_LT((m.to_device(f) - R_FD.transpose() * f).norm(), 1e-15);
  EXPECT_LT((m.to_robot(m.to_device(f)) - f).norm(), 1e-14);
}

TEST(MapperInput, OverflowingIncrementIsRefusedNotNaN) {
  // Found by fuzz_mapper: a finite but absurd device position (1.8e308 m) made the scaled increment
  // infinite, and the cap (Max_v / inf = 0) turned it into NaN with status kOk.
  for (MapperMode mode : {MapperMode::kSo3, MapperMode::kPaper}) {
    TeleopMapper m(1e-4, 10.0, 10.0, mode);
    const Vector3d robot0(0, 0, 0.25);
    m.reset(Vector3d::Zero(), Matrix3d::Identity(), robot0, Matrix3d::Identity());
    const MapperOutput out = m.step(Vector3d(-1.7825240091221519e308, 0, 0), Matrix3d::Identity(), 32.5);
    EXPECT_EQ(out.status, MapperStatus::kInvalidInput);
    EXPECT_TRUE(out.robot_position.allFinite());
    EXPECT_EQ(out.robot_position, robot0);
    // The mapper keeps working afterwards.
    const MapperOutput next = m.step(Vector3d(1e-6, 0, 0), Matrix3d::Identity(), 1e-3);
    EXPECT_TRUE(next.robot_position.allFinite());
  }
}

TEST(RollPitchYaw, RotationFromRpyIsRzRyRx) {
  Rng rng(31);
  for (int k = 0; k < 1000; ++k) {
    const Vector3d a(robossis::test::uniform(rng, -3.1, 3.1), robossis::test::uniform(rng, -1.5, 1.5),
                     robossis::test::uniform(rng, -3.1, 3.1));
    const Matrix3d R = robossis::rotation_from_rpy(a);
    EXPECT_LT((R - rz_ry_rx(a[0], a[1], a[2])).cwiseAbs().maxCoeff(), 1e-15) << a.transpose();
    EXPECT_LT((reference_rpy(R) - a).cwiseAbs().maxCoeff(), 1e-12) << a.transpose();
    // The library's inverse, against the angles the rotation was built from.
    EXPECT_LT((robossis::rpy_from_rotation(rz_ry_rx(a[0], a[1], a[2])) - a).cwiseAbs().maxCoeff(), 1e-12);
  }
  // A hand case: 90 deg of yaw maps x to y.
  EXPECT_LT((robossis::rotation_from_rpy(Vector3d(0, 0, M_PI / 2)) * Vector3d::UnitX() - Vector3d::UnitY()).norm(),
            1e-15);
  // Gimbal lock (beta = 90 deg): alpha is folded into gamma, the rotation is kept.
  const Matrix3d lock = rz_ry_rx(0.3, M_PI / 2, 0.2);
  const Vector3d a = robossis::rpy_from_rotation(lock);
  EXPECT_EQ(a[0], 0.0);
  EXPECT_NEAR(a[1], M_PI / 2, 1e-7);
  EXPECT_LT((robossis::rotation_from_rpy(a) - lock).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(TeleopMapper, RotationScaleScalesTheRotationIncrement) {
  Rng rng(32);
  // so3: the robot turns by the scaled angle about the registered axis.
  TeleopMapper m(1.0, 10.0, 1.0);
  const Matrix3d R_FD = robossis::test::uniform_rotation(rng);
  m.set_registration(R_FD);
  m.set_rotation_scale(0.4);
  EXPECT_EQ(m.rotation_scale(), 0.4);
  const Matrix3d Rd0 = robossis::test::uniform_rotation(rng), Rr0 = axis_angle(0.2, Vector3d(1, 1, 0));
  m.reset(Vector3d::Zero(), Rd0, Vector3d(0, 0, 0.25), Rr0);
  const Vector3d axis = robossis::test::unit_vector(rng);
  MapperOutput o = m.step(Vector3d::Zero(), Matrix3d(axis_angle(0.005, axis) * Rd0), 1e-3);
  ASSERT_EQ(o.status, MapperStatus::kOk);
  EXPECT_LT((o.robot_rotation - axis_angle(0.4 * 0.005, R_FD * axis) * Rr0).cwiseAbs().maxCoeff(), 1e-14);
  // Paper: the roll-pitch-yaw increments are scaled (identity registration, from the identity).
  TeleopMapper p(1.0, 100.0, 1.0, MapperMode::kPaper);
  p.set_rotation_scale(0.5);
  p.reset(Vector3d::Zero(), Matrix3d::Identity(), Vector3d(0, 0, 0.25), Matrix3d::Identity());
  o = p.step(Vector3d::Zero(), rz_ry_rx(0.01, 0.02, -0.03), 1e-3);
  ASSERT_EQ(o.status, MapperStatus::kOk);
  EXPECT_LT((o.robot_rotation - rz_ry_rx(0.005, 0.01, -0.015)).cwiseAbs().maxCoeff(), 1e-15);
  // The translation is not affected.
  o = p.step(Vector3d(0.001, 0, 0), rz_ry_rx(0.01, 0.02, -0.03), 1e-3);
  EXPECT_LT((o.robot_position - Vector3d(0.001, 0, 0.25)).norm(), 1e-15);
  for (double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()})
    EXPECT_THROW(p.set_rotation_scale(bad), robossis::InvalidArgument) << bad;
  EXPECT_EQ(p.rotation_scale(), 0.5);
}

TEST(TeleopMapper, SetModeSwitchesWithoutMovingTheRobot) {
  TeleopMapper m(1.0, 10.0, 1.0);  // so3
  const Matrix3d R0 = rz_ry_rx(0.3, -0.4, 0.5);
  m.reset(Vector3d::Zero(), R0, Vector3d(0, 0, 0.25), Matrix3d::Identity());
  Matrix3d Rd = axis_angle(0.004, Vector3d(1, -2, 1)) * R0;
  m.step(Vector3d(1e-4, 0, 0), Rd, 1e-3);
  const Vector3d P = m.robot_position();
  const Matrix3d Rr = m.robot_rotation();
  m.set_mode(MapperMode::kPaper);
  EXPECT_EQ(m.mode(), MapperMode::kPaper);
  EXPECT_EQ(m.robot_position(), P);
  EXPECT_EQ(m.robot_rotation(), Rr);
  // A step without device motion keeps the pose; the next increments are roll-pitch-yaw differences.
  MapperOutput o = m.step(Vector3d(1e-4, 0, 0), Rd, 1e-3);
  ASSERT_EQ(o.status, MapperStatus::kOk);
  EXPECT_LT((o.robot_position - P).norm(), 1e-15);
  EXPECT_LT((o.robot_rotation - Rr).cwiseAbs().maxCoeff(), 1e-15);
  const Vector3d ad = reference_rpy(Rd), ar = reference_rpy(Rr);
  const Matrix3d Rd2 = rz_ry_rx(ad[0] + 0.002, ad[1] - 0.001, ad[2] + 0.003);
  o = m.step(Vector3d(1e-4, 0, 0), Rd2, 1e-3);
  ASSERT_EQ(o.status, MapperStatus::kOk);
  EXPECT_LT((o.robot_rotation - rz_ry_rx(ar[0] + 0.002, ar[1] - 0.001, ar[2] + 0.003)).cwiseAbs().maxCoeff(), 1e-12);
  // And back: the same axis-angle increment as the device, seen from wherever the device is.
  const Matrix3d Rr2 = m.robot_rotation();
  m.set_mode(MapperMode::kSo3);
  EXPECT_EQ(m.robot_rotation(), Rr2);
  const Matrix3d dR = axis_angle(0.003, Vector3d(0, 1, 1));
  o = m.step(Vector3d(1e-4, 0, 0), Matrix3d(dR * Rd2), 1e-3);
  ASSERT_EQ(o.status, MapperStatus::kOk);
  EXPECT_LT((o.robot_rotation - dR * Rr2).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(TeleopMapper, DisablingTheWorkspaceGuardPassesUnreachableTargets) {
  const robossis::RobossisModel model = robossis::make_robossis_model<double>();
  TeleopMapper m(1000.0, 1000.0, 1.0);
  m.set_workspace_guard(model, robossis::WorkspaceGuardMode::kHold);
  m.reset(Vector3d::Zero(), Matrix3d::Identity(), model.home_position, model.home_rotation);
  const Vector3d far(0.0, 0.0, 0.1);  // 100 mm up in one step: past the 80 mm of stroke
  ASSERT_FALSE(robossis::ik(model, Vector3d(model.home_position + far), model.home_rotation).ok());
  MapperOutput o = m.step(far, Matrix3d::Identity(), 1e-3);
  EXPECT_EQ(o.status, MapperStatus::kGuardHeld);
  EXPECT_EQ(o.robot_position, model.home_position);
  m.disable_workspace_guard();
  EXPECT_EQ(m.workspace_guard(), robossis::WorkspaceGuardMode::kOff);
  EXPECT_EQ(m.last_target_ik(), nullptr);
  o = m.step(Vector3d(0.0, 0.0, 0.2), Matrix3d::Identity(), 1e-3);  // the held step re-anchored at `far`
  EXPECT_EQ(o.status, MapperStatus::kOk);
  EXPECT_LT((o.robot_position - (model.home_position + far)).norm(), 1e-15);
  EXPECT_EQ(m.last_target_ik(), nullptr);
}

TEST(TeleopMapper, JumpThresholdIsReadBack) {
  TeleopMapper m(1.0, 1.0);
  EXPECT_EQ(m.jump_threshold(), std::numeric_limits<double>::infinity());  // off by default
  m.set_jump_threshold(2.5);
  EXPECT_EQ(m.jump_threshold(), 2.5);
  EXPECT_THROW(m.set_jump_threshold(-1.0), robossis::InvalidArgument);
  EXPECT_THROW(m.set_jump_threshold(std::nan("")), robossis::InvalidArgument);
  EXPECT_EQ(m.jump_threshold(), 2.5);
  // Below the threshold the step passes, above it the device jump is rejected.
  m.reset(Vector3d::Zero(), Matrix3d::Identity(), Vector3d(0, 0, 0.25), Matrix3d::Identity());
  EXPECT_EQ(m.step(Vector3d(0.0020, 0, 0), Matrix3d::Identity(), 1e-3).status, MapperStatus::kOk);
  EXPECT_EQ(m.step(Vector3d(0.0046, 0, 0), Matrix3d::Identity(), 1e-3).status, MapperStatus::kJumpRejected);
}

}  // namespace

namespace {

using namespace robossis;

TEST(TeleopMapper, JumpThresholdRejectsDiscontinuities) {
  TeleopMapper m(1.0, 1.0);
  m.set_jump_threshold(2.0);  // 2 mm per ms
  m.reset(Vector3d::Zero(), Matrix3d::Identity(), Vector3d(0, 0, 0.25), Matrix3d::Identity());
  MapperOutput o = m.step(Vector3d(0.01, 0, 0), Matrix3d::Identity(), 1e-3);  // 10 m/s: a jump
  EXPECT_EQ(o.status, MapperStatus::kJumpRejected);
  EXPECT_EQ(o.robot_position, Vector3d(0, 0, 0.25));
  o = m.step(Vector3d(0.0105, 0, 0), Matrix3d::Identity(), 1e-3);  // resumes from the new anchor
  EXPECT_EQ(o.status, MapperStatus::kOk);
  EXPECT_LT((o.robot_position - Vector3d(0.0005, 0, 0.25)).norm(), 1e-15);
  EXPECT_THROW(m.set_jump_threshold(0.0), InvalidArgument);
}

}  // namespace
