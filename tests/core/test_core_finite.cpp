/// Finite input never gives a non-finite rotation: so3_exp of vectors whose norm (or its square) is near
/// or beyond the double range. References: Eigen::AngleAxisd for angles that are exact doubles, and the
/// invariants of a rotation about w (orthonormal, det +1, R w = w) where no reference angle exists.
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "robossis/core/rotation.hpp"
#include "support/random.hpp"

namespace {
using robossis::Matrix3d;
using robossis::Vector3d;

double max_abs_diff(const Matrix3d& A, const Matrix3d& B) { return (A - B).cwiseAbs().maxCoeff(); }

TEST(So3ExpFinite, HugeAxisAlignedVectorsMatchAngleAxis) {
  // |w| is one component, an exact double: AngleAxisd(|w|, axis) is an independent reference (its sin and
  // cos reduce the angle exactly, as the contract says).
  const double angles[] = {1e20, 1e100, 1e154, 3e200, 1e300, 1.7e308, std::numeric_limits<double>::max()};
  for (const double a : angles) {
    for (int k = 0; k < 3; ++k) {
      for (const double sign : {1.0, -1.0}) {
        const Vector3d w = sign * a * Vector3d::Unit(k);
        const Matrix3d R = robossis::so3_exp(w);
        ASSERT_TRUE(R.allFinite()) << "|w| = " << a;
        EXPECT_TRUE(robossis::is_rotation(R)) << "|w| = " << a;
        const Matrix3d ref = Eigen::AngleAxisd(a, sign * Vector3d::Unit(k)).toRotationMatrix();
        EXPECT_LT(max_abs_diff(R, ref), 1e-15) << "|w| = " << a << " axis " << k;
      }
    }
  }
}

TEST(So3ExpFinite, NormOverflowStillGivesARotationAboutW) {
  // |w|^2 overflows from components of about 1.3e154 and |w| itself for components above ~1e308: the
  // result must still be a rotation with w as its axis (R w = w).
  robossis::test::Rng rng(11);
  const double scales[] = {1e154, 1.5e154, 1e200, 1e300, 1e308, std::numeric_limits<double>::max()};
  for (const double s : scales) {
    for (int trial = 0; trial < 50; ++trial) {
      const Vector3d u = robossis::test::unit_vector(rng);
      const Vector3d w = s * Vector3d(u / u.cwiseAbs().maxCoeff());  // max |w_i| = s
      ASSERT_TRUE(w.allFinite());
      const Matrix3d R = robossis::so3_exp(w);
      ASSERT_TRUE(R.allFinite()) << "s = " << s << " u = " << u.transpose();
      EXPECT_TRUE(robossis::is_rotation(R)) << "s = " << s;
      const Vector3d axis = w / w.cwiseAbs().maxCoeff();
      EXPECT_LT((R * axis - axis).norm(), 1e-14) << "s = " << s;
    }
  }
}

TEST(So3ExpFinite, ModerateAnglesUnchangedAgainstAngleAxis) {
  // Angles of many turns: the result is the rotation by |w| (not by |w| clipped or reduced differently).
  robossis::test::Rng rng(12);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector3d u = robossis::test::unit_vector(rng);
    const double theta = robossis::test::uniform(rng, 7.0, 1e3);
    const Matrix3d ref = Eigen::AngleAxisd(theta, u).toRotationMatrix();
    EXPECT_LT(max_abs_diff(robossis::so3_exp(Vector3d(theta * u)), ref), 1e-12);
  }
}

TEST(So3ExpFinite, SignedZeroAndTinyVectorsGiveIdentity) {
  EXPECT_EQ(robossis::so3_exp(Vector3d(-0.0, 0.0, -0.0)), Matrix3d::Identity());
  const Matrix3d R = robossis::so3_exp(Vector3d(1e-300, -1e-300, 0.0));
  EXPECT_LT(max_abs_diff(R, Matrix3d::Identity()), 1e-299);
}

TEST(So3ExpFinite, NonFiniteInputIsNotARotation) {
  // No status to return: the documented answer is a matrix that is_rotation() rejects.
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(robossis::is_rotation(robossis::so3_exp(Vector3d(nan, 0, 0))));
  EXPECT_FALSE(robossis::is_rotation(robossis::so3_exp(Vector3d(0, inf, 0))));
}

}  // namespace
