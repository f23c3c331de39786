#include <gtest/gtest.h>

#include "robossis/core/rotation.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/units.hpp"

namespace {
using robossis::kDegree;
using robossis::Matrix3d;

// The defaults written in degrees must be the same doubles as the radian literals they replace.
TEST(Units, DegreesGiveTheRadianLiteralsExactly) {
  EXPECT_EQ(robossis::kPi, 3.141592653589793);
  EXPECT_EQ(30.0 * kDegree, 0.5235987755982988);
  EXPECT_EQ(35.0 * kDegree, 0.6108652381980153);
  EXPECT_EQ(40.0 * kDegree, 0.6981317007977318);
  EXPECT_EQ(45.0 * kDegree, 0.7853981633974483);
  EXPECT_EQ(50.0 * kDegree, 0.8726646259971648);
  EXPECT_EQ(80.0 * kDegree, 1.3962634015954636);
  EXPECT_EQ(110.0 * kDegree, 1.9198621771937625);
  EXPECT_EQ(135.0 * kDegree, 2.356194490192345);
  EXPECT_EQ(210.0 * kDegree, 3.6651914291880923);
  EXPECT_EQ(2.0 * robossis::kPi, 6.283185307179586);
}

// The values the documentation states (docs/conventions.md, docs/python.md, docs/robossis_kinematics.md,
// docs/sigma7_kinematics.md).
TEST(Tolerances, DocumentedValues) {
  EXPECT_EQ(robossis::kRotationTolerance, 1e-9);
  EXPECT_EQ(robossis::kLegFrameTolerance, 1e-6);
  EXPECT_EQ(robossis::kXrayRotationTolerance, 1e-6);
  EXPECT_EQ(robossis::kFkResidualTolerance, 1e-14);
  EXPECT_EQ(robossis::kSingularMinSigma, 1e-3);
  EXPECT_EQ(robossis::kSingularMaxCondition, 1e3);
  EXPECT_EQ(robossis::kDeltaSingularityTolerance, 1e-6);
}

TEST(Tolerances, IsRotationDefaultIsRotationTolerance) {
  const double tol = robossis::kRotationTolerance;
  EXPECT_TRUE(robossis::is_rotation(Matrix3d((1 + 0.2 * tol) * Matrix3d::Identity())));
  EXPECT_FALSE(robossis::is_rotation(Matrix3d((1 + 2 * tol) * Matrix3d::Identity())));
}
}  // namespace
