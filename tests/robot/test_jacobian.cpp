/// Robossis Jacobian, statics and conditioning (docs/robossis_kinematics.md).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "robossis/robot/conditioning.hpp"
#include "robossis/robot/jacobian.hpp"
#include "robossis/robot/load_robossis.hpp"
#include "robossis/robot/statics.hpp"
#include "support/robossis_test_util.hpp"
#include "support/eigen_matchers.hpp"

namespace {

using namespace robossis;
using robossis::test::Rng;

/// Pose moved along twist t for time h: P + h v, exp(h w) R (w in the base frame, as t = [v; w]).
Pose moved(const Pose& X, const Vector6d& t, double h) {
  return {X.position + h * t.head<3>(), so3_exp(Eigen::Vector3d(h * t.tail<3>())) * X.rotation};
}

TEST(RobossisJacobian, MatchesCentralDifferencesOfTheIk) {
  const RobossisModel m = load_robossis();
  Rng rng(30);
  const double h = 1e-6;
  for (int trial = 0; trial < 300; ++trial) {
    const Pose X = robossis::test::random_pose_near_home(rng, m);
    const IkResult r = ik(m, X);
    const Matrix6d J = jacobian(r);
    const Eigen::Matrix<double, 3, 6> Jp = passive_jacobian(r);
    Matrix6d J_fd;
    Eigen::Matrix<double, 3, 6> Jp_fd;
    for (int c = 0; c < 6; ++c) {
      const Vector6d e = Vector6d::Unit(c);
      const IkResult plus = ik(m, moved(X, e, h)), minus = ik(m, moved(X, e, -h));
      J_fd.col(c) = (plus.q() - minus.q()) / (2 * h);
      Jp_fd.col(c) = (plus.passive_angles - minus.passive_angles) / (2 * h);
    }
    EXPECT_EIGEN_NEAR(J, J_fd, 1e-6) << "trial " << trial;
    EXPECT_EIGEN_NEAR(Jp, Jp_fd, 1e-6) << "trial " << trial;
    EXPECT_EIGEN_NEAR(jacobian(m, X.position, X.rotation), J, 0.0);
  }
}

TEST(RobossisJacobian, HomogeneousJacobianMatchesScaledCentralDifferences) {
  // J_h maps the twist [v; L_c w] to (d_dot_i, d_i theta_dot_i): every entry is a length rate per length
  // rate. By central differences: move along v, or turn about w by h / L_c, and scale the theta rows by d_i.
  const RobossisModel m = load_robossis();
  const double Lc = m.characteristic_length;
  ASSERT_GT(Lc, 0.0);
  Rng rng(31);
  const double h = 1e-6;
  const std::vector<Pose> poses = robossis::test::reachable_poses(rng, m, 200);
  for (std::size_t trial = 0; trial < poses.size(); ++trial) {
    const Pose& X = poses[trial];
    const IkResult r = ik(m, X);
    Matrix6d Jh_fd;
    for (int c = 0; c < 6; ++c) {
      const Vector6d e = Vector6d::Unit(c) * (c < 3 ? 1.0 : 1.0 / Lc);
      const IkResult plus = ik(m, moved(X, e, h)), minus = ik(m, moved(X, e, -h));
      Vector6d dq = (plus.q() - minus.q()) / (2 * h);
      for (int i = 0; i < 3; ++i) dq[2 * i + 1] *= r.lengths[i];
      Jh_fd.col(c) = dq;
    }
    EXPECT_EIGEN_NEAR(homogeneous_jacobian(m, r), Jh_fd, 1e-6) << "trial " << trial;
  }
}

TEST(RobossisStatics, WrenchFromEffortsSatisfiesVirtualWork) {
  // tau . q_dot = w . t for every twist t, with q_dot = J t and w = J^T tau.
  const RobossisModel m = load_robossis();
  Rng rng(31);
  for (int trial = 0; trial < 300; ++trial) {
    const Pose X = robossis::test::random_pose_near_home(rng, m);
    const Matrix6d J = jacobian(ik(m, X));
    Vector6d tau, t;
    for (int k = 0; k < 6; ++k) {
      tau[k] = robossis::test::uniform(rng, -100, 100);
      t[k] = robossis::test::uniform(rng, -1, 1);
    }
    const Vector6d w = wrench_from_efforts(J, tau);
    const Vector6d qdot = J * t;
    EXPECT_NEAR(tau.dot(qdot), w.dot(t), 1e-9 * (1 + std::abs(tau.dot(qdot))));
    const EffortsResult back = efforts_from_wrench(J, w);
    ASSERT_TRUE(back.ok);
    EXPECT_EIGEN_NEAR(back.efforts, tau, 1e-8);
  }
}

TEST(RobossisStatics, ForcesAtTheSphericalJointsBalanceTheWrench) {
  // Independent of J: each linear actuator pushes f_i u_i at B_i, each rotary actuator pushes
  // tau_i / (d_i cos psi_i) along -y'_i at B_i; their resultant about the ring centre.
  const RobossisModel m = load_robossis();
  Rng rng(32);
  for (int trial = 0; trial < 100; ++trial) {
    const Pose X = robossis::test::random_pose_near_home(rng, m);
    const IkResult r = ik(m, X);
    Vector6d tau;
    for (int k = 0; k < 6; ++k) tau[k] = robossis::test::uniform(rng, -100, 100);
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), mo = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d Fi = tau[2 * i] * r.leg_direction(i) -
                                 tau[2 * i + 1] / (r.lengths[i] * std::cos(r.passive_angles[i])) * r.passive_axis(i);
      f += Fi;
      mo += (r.spherical_centers[static_cast<std::size_t>(i)] - X.position).cross(Fi);
    }
    const Vector6d w = wrench_from_efforts(jacobian(r), tau);
    EXPECT_EIGEN_NEAR(w.head<3>(), f, 1e-9);
    EXPECT_EIGEN_NEAR(w.tail<3>(), mo, 1e-9);
  }
}

TEST(RobossisStatics, HomeExamplesOfTheKinematicsDoc) {
  const RobossisModel m = load_robossis();
  const Matrix6d J = jacobian(ik(m, m.home()));
  auto solve = [&](const Vector6d& w) {
    const EffortsResult e = efforts_from_wrench(J, w);
    EXPECT_TRUE(e.ok);
    return e.efforts;
  };
  Vector6d w, expected;
  w << 0, 0, 500, 0, 0, 0;
  expected << 250, 0, 0, 0, 250, 0;  // the centre lies on the 1-3 chord
  EXPECT_EIGEN_NEAR(solve(w), expected, 1e-9);
  w << 100, 0, 0, 0, 0, 0;
  expected << 0, -12.5, 0, 25, 0, -12.5;
  EXPECT_EIGEN_NEAR(solve(w), expected, 1e-9);
  w << 0, 0, 0, 0, 0, 10;
  expected << 0, -25.0 / 3.0, 0, 0, 0, -25.0 / 3.0;
  EXPECT_EIGEN_NEAR(solve(w), expected, 1e-9);
  EXPECT_TRUE(efforts_within_ratings(m, solve(w)));
  w << 0, 0, 1200, 0, 0, 0;  // 600 N per leg > 500 N
  EXPECT_FALSE(efforts_within_ratings(m, solve(w)));
}

TEST(RobossisStatics, EffortsFromAWrenchEqualThoseFromItsVector) {
  const RobossisModel m = load_robossis();
  const Matrix6d J = jacobian(ik(m, m.home()));
  const Wrench wrench_F{Vector3d(3.0, -2.0, 40.0), Vector3d(0.5, 0.25, -0.125)};
  const EffortsResult from_wrench = efforts_from_wrench(J, wrench_F);
  const EffortsResult from_vector = efforts_from_wrench(J, wrench_F.vector());
  ASSERT_TRUE(from_wrench.ok);
  EXPECT_EQ(from_wrench.efforts, from_vector.efforts);
}

TEST(RobossisConditioning, HomeIsRegular) {
  const RobossisModel m = load_robossis();
  const Conditioning c = conditioning(m, m.home_position, m.home_rotation);
  EXPECT_FALSE(c.singular);
  EXPECT_NEAR(c.condition, 1.0 + std::sqrt(2.0), 1e-9);  // cond(J_h) = 2.41 at home
  EXPECT_GT(c.sigma_min, 0.5);
  EXPECT_FALSE(is_singular(m, m.home_position, m.home_rotation));
  EXPECT_NE(jacobian(ik(m, m.home())).determinant(), 0.0);
}

TEST(RobossisConditioning, TangentAxisVariantIsSingularAtHome) {
  // With the actuated axes tangent, three radial forces at home cannot produce a moment
  // about z: J has a null space (a pure twist about z moves no actuator to first order).
  const RobossisModel tangent = with_leg_axis_layout(load_robossis(), LegAxisLayout::kTangent);
  const IkResult r = ik(tangent, tangent.home());
  ASSERT_TRUE(r.ok());
  const Conditioning c = conditioning(tangent, r);
  EXPECT_TRUE(c.singular);
  EXPECT_LT(c.sigma_min, 1e-12);
  Vector6d twist_z = Vector6d::Zero();
  twist_z[5] = 1.0;
  EXPECT_LT((jacobian(r) * twist_z).norm(), 1e-12);
  EXPECT_FALSE(efforts_from_wrench(jacobian(r), twist_z).ok);  // no efforts can resist a moment about z
  // The code-built variant agrees, and moving off home makes it regular again.
  const RobossisModel tangent2 = make_robossis_model<double>(LegAxisLayout::kTangent);
  EXPECT_TRUE(is_singular(tangent2, tangent2.home_position, tangent2.home_rotation));
  EXPECT_FALSE(is_singular(tangent2, tangent2.home_position,
                           Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
}

TEST(RobossisConditioning, TypeOneSingularityBlowsUpTheCondition) {
  // Leg 1's passive angle near 90 deg: cos psi -> 0, the theta row diverges.
  RobossisModel m = load_robossis();
  IkResult r = ik(m, m.home());
  r.passive_angles[0] = M_PI / 2 - 1e-9;
  EXPECT_TRUE(conditioning(m, r).singular);
}

}  // namespace
