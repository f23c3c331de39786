#include <cmath>

#include <gtest/gtest.h>

#include "robossis/core/pose.hpp"
#include "robossis/core/spatial.hpp"
#include "support/eigen_matchers.hpp"
#include "support/random.hpp"

namespace {
using robossis::Pose;
using robossis::Vector3d;

Pose random_pose(robossis::test::Rng& rng) {
  return {robossis::test::uniform_vector(rng, -1, 1), robossis::test::uniform_rotation(rng)};
}

TEST(Pose, CompositionAndInverseAgreeWithHomogeneousMatrices) {
  robossis::test::Rng rng(4);
  for (int i = 0; i < 200; ++i) {
    const Pose X_AB = random_pose(rng), X_BC = random_pose(rng);
    const auto to_h = [](const Pose& X) {
      Eigen::Matrix4d H = Eigen::Matrix4d::Identity();
      H.topLeftCorner<3, 3>() = X.rotation;
      H.topRightCorner<3, 1>() = X.position;
      return H;
    };
    const Pose X_AC = X_AB * X_BC;
    EXPECT_EIGEN_NEAR(to_h(X_AC), Eigen::Matrix4d(to_h(X_AB) * to_h(X_BC)), 1e-14);
    EXPECT_EIGEN_NEAR(to_h(X_AB.inverse()), Eigen::Matrix4d(to_h(X_AB).inverse()), 1e-13);
    const Vector3d p_C(0.1, -0.2, 0.3);
    EXPECT_EIGEN_NEAR(X_AC.transform_point(p_C), X_AB.transform_point(X_BC.transform_point(p_C)), 1e-14);
  }
}

TEST(Pose, TransformVectorRotatesWithoutTranslating) {
  // Hand case: 90 deg about z, translated by (1, 2, 3): x_B is y_A, and a direction ignores the translation.
  const Pose X{Vector3d(1, 2, 3), Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()).toRotationMatrix()};
  EXPECT_EIGEN_NEAR(X.transform_vector(Vector3d::UnitX()), Vector3d::UnitY(), 1e-15);
  EXPECT_EIGEN_NEAR(X.transform_vector(Vector3d(0, 0, 2)), Vector3d(0, 0, 2), 1e-15);
  EXPECT_EIGEN_NEAR(X.transform_point(Vector3d::UnitX()), Vector3d(1, 3, 3), 1e-15);
  // A vector is the difference of two points, in the homogeneous form [v; 0].
  robossis::test::Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    const Pose Y = random_pose(rng);
    const Vector3d p = robossis::test::uniform_vector(rng, -1, 1), q = robossis::test::uniform_vector(rng, -1, 1);
    Eigen::Matrix4d H = Eigen::Matrix4d::Identity();
    H.topLeftCorner<3, 3>() = Y.rotation;
    H.topRightCorner<3, 1>() = Y.position;
    const Eigen::Vector4d v_h = H * Eigen::Vector4d(q.x() - p.x(), q.y() - p.y(), q.z() - p.z(), 0.0);
    EXPECT_EIGEN_NEAR(Y.transform_vector(q - p), Vector3d(v_h.head<3>()), 1e-14);
    EXPECT_NEAR(Y.transform_vector(q - p).norm(), (q - p).norm(), 1e-14);  // lengths kept
  }
}

TEST(Pose, CheckedRejectsNonFinitePositionAndBadRotation) {
  EXPECT_NO_THROW(Pose::checked(Vector3d(1, 2, 3), Eigen::Matrix3d::Identity()));
  try {
    (void)Pose::checked(Vector3d(1, NAN, 3), Eigen::Matrix3d::Identity(), "X_FM");
    FAIL() << "expected InvalidArgument";
  } catch (const robossis::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("X_FM.position"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)Pose::checked(Vector3d::Zero(), 2.0 * Eigen::Matrix3d::Identity()), robossis::InvalidArgument);
}

TEST(Pose, QuaternionRoundTripAndZeroQuaternionRejected) {
  robossis::test::Rng rng(5);
  const Eigen::Quaterniond q = Eigen::Quaterniond(robossis::test::uniform_rotation(rng));
  const Pose X = Pose::from_quaternion(Vector3d(0.1, 0.2, 0.3), Eigen::Quaterniond(2.0 * q.coeffs()));
  EXPECT_EIGEN_NEAR(X.rotation, q.toRotationMatrix(), 1e-15);
  EXPECT_NEAR(std::abs(X.quaternion().dot(q)), 1.0, 1e-15);
  EXPECT_THROW((void)Pose::from_quaternion(Vector3d::Zero(), Eigen::Quaterniond(0, 0, 0, 0)),
               robossis::InvalidArgument);
}

TEST(Spatial, VectorOrderIsLinearThenAngular) {
  const robossis::Twist V{Vector3d(1, 2, 3), Vector3d(4, 5, 6)};
  EXPECT_EIGEN_NEAR(V.vector(), (robossis::Vector6d() << 1, 2, 3, 4, 5, 6).finished(), 0.0);
  const robossis::Wrench W = robossis::Wrench::from_vector(V.vector());
  EXPECT_EIGEN_NEAR(W.force, Vector3d(1, 2, 3), 0.0);
  EXPECT_EIGEN_NEAR(W.torque, Vector3d(4, 5, 6), 0.0);
  EXPECT_DOUBLE_EQ(W.power(V), 1 + 4 + 9 + 16 + 25 + 36);
}
}  // namespace
