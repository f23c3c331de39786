#include <cmath>

#include <gtest/gtest.h>

#include "robossis/core/rotation.hpp"
#include "support/eigen_matchers.hpp"
#include "support/random.hpp"

namespace {
using robossis::Matrix3d;
using robossis::Vector3d;

TEST(Rotation, AcceptsRandomRotations) {
  robossis::test::Rng rng(1);
  for (int i = 0; i < 1000; ++i) EXPECT_TRUE(robossis::is_rotation(robossis::test::uniform_rotation(rng)));
}

TEST(Rotation, RejectsReflectionScaleShearAndNaN) {
  Matrix3d reflection = Matrix3d::Identity();
  reflection(2, 2) = -1;
  EXPECT_FALSE(robossis::is_rotation(reflection));
  EXPECT_FALSE(robossis::is_rotation(Matrix3d(1.001 * Matrix3d::Identity())));
  Matrix3d shear = Matrix3d::Identity();
  shear(0, 1) = 1e-8;  // above the 1e-9 tolerance
  EXPECT_FALSE(robossis::is_rotation(shear));
  shear(0, 1) = 1e-10;  // below it
  EXPECT_TRUE(robossis::is_rotation(shear));
  Matrix3d nan = Matrix3d::Identity();
  nan(1, 1) = std::nan("");
  EXPECT_FALSE(robossis::is_rotation(nan));
}

TEST(Rotation, ValidateNamesTheValue) {
  Matrix3d reflection = Matrix3d::Identity();
  reflection(0, 0) = -1;
  try {
    robossis::validate_rotation(reflection, "X_FM.rotation");
    FAIL() << "expected InvalidArgument";
  } catch (const robossis::InvalidArgument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("X_FM.rotation"), std::string::npos) << msg;
    EXPECT_NE(msg.find("det = -1"), std::string::npos) << msg;
  }
  Matrix3d inf = Matrix3d::Identity();
  inf(2, 0) = INFINITY;
  EXPECT_THROW(robossis::validate_rotation(inf, "R"), robossis::InvalidArgument);
  EXPECT_NO_THROW(robossis::validate_rotation(Matrix3d::Identity(), "R"));
}

TEST(So3, ExpMatchesAngleAxis) {
  robossis::test::Rng rng(2);
  for (int i = 0; i < 1000; ++i) {
    const Vector3d axis = robossis::test::unit_vector(rng);
    const double angle = robossis::test::uniform(rng, 0.0, M_PI);
    const Matrix3d expected = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    EXPECT_EIGEN_NEAR(robossis::so3_exp(Vector3d(angle * axis)), expected, 1e-14);
  }
}

TEST(So3, LogInvertsExpIncludingNearZeroAndNearPi) {
  robossis::test::Rng rng(3);
  const double angles[] = {0.0, 1e-14, 1e-9, 1e-5, 0.1, 0.5, 1.0, 2.0, 3.0, M_PI - 1e-3, M_PI - 1e-7, M_PI};
  for (double angle : angles) {
    for (int i = 0; i < 100; ++i) {
      const Vector3d w = angle * robossis::test::unit_vector(rng);
      const Vector3d back = robossis::so3_log(robossis::so3_exp(w));
      if (angle < M_PI - 1e-6) {
        EXPECT_EIGEN_NEAR(back, w, 1e-9 * std::max(1.0, angle));
      } else {  // at pi, w and -w are the same rotation
        EXPECT_NEAR(back.norm(), angle, 1e-7);
        EXPECT_EIGEN_NEAR(robossis::so3_exp(back), robossis::so3_exp(w), 1e-9);
      }
    }
  }
}

TEST(So3, HatIsCrossProduct) {
  const Vector3d w(0.3, -1.2, 2.0), v(-0.7, 0.4, 1.1);
  EXPECT_EIGEN_NEAR(robossis::hat(w) * v, w.cross(v), 1e-15);
}
}  // namespace
