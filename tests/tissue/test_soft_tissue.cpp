// The soft-tissue spring-damper: closed forms for a translation and a rotation about an axis, the damping
// term and invalid input.
#include <gtest/gtest.h>

#include "robossis/tissue/soft_tissue.hpp"

namespace robossis {
namespace {

SoftTissueParameters sample() {
  SoftTissueParameters p;
  p.linear_stiffness = Vector3d(2000, 2000, 5000);
  p.angular_stiffness = Vector3d(20, 20, 10);
  p.linear_damping = Vector3d(50, 50, 80);
  p.angular_damping = Vector3d(0.5, 0.5, 0.3);
  return p;
}

TEST(SoftTissue, PullsBackAlongEachAxisWithItsStiffness) {
  const SoftTissueParameters p = sample();
  Pose X = p.X_FM_anatomical;
  X.position += Vector3d(0.001, -0.002, -0.02);
  const Wrench W = soft_tissue_wrench(p, X, Twist{}).wrench_F;
  EXPECT_NEAR((W.force - Vector3d(-2.0, 4.0, 100.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(W.torque.norm(), 0.0, 1e-12);
}

TEST(SoftTissue, ResistsAMalrotationByTheAngleTimesTheStiffness) {
  const SoftTissueParameters p = sample();
  Pose X = p.X_FM_anatomical;
  X.rotation = Eigen::AngleAxisd(0.3, Vector3d::UnitZ()).toRotationMatrix();
  const Wrench W = soft_tissue_wrench(p, X, Twist{}).wrench_F;
  EXPECT_NEAR((W.torque - Vector3d(0, 0, -10 * 0.3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(W.force.norm(), 0.0, 1e-12);
}

TEST(SoftTissue, DampsTheTwist) {
  const SoftTissueParameters p = sample();
  const Twist V{Vector3d(0.1, 0, 0.2), Vector3d(0, 1, 0)};
  const Wrench W = soft_tissue_wrench(p, p.X_FM_anatomical, V).wrench_F;
  EXPECT_NEAR((W.force - Vector3d(-5, 0, -16)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((W.torque - Vector3d(0, -0.5, 0)).norm(), 0.0, 1e-12);
  EXPECT_LE(W.power(V), 0.0);
}

TEST(SoftTissue, RefusesNegativeOrNonFiniteGainsAndFlagsBadPoses) {
  SoftTissueParameters p = sample();
  EXPECT_NO_THROW(p.validate());
  p.angular_damping.y() = -1;
  try {
    p.validate();
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("angular_damping"), std::string::npos) << e.what();
  }
  p = sample();
  p.linear_stiffness.z() = std::nan("");
  EXPECT_THROW(p.validate(), InvalidArgument);
  Pose bad = sample().X_FM_anatomical;
  bad.position.y() = INFINITY;
  const SoftTissueWrench w = soft_tissue_wrench(sample(), bad, Twist{});
  EXPECT_FALSE(w.valid);
  EXPECT_TRUE(w.wrench_F.is_finite());
  Pose far = sample().X_FM_anatomical;
  far.position.x() = 1e306;  // finite, but 2000 N/m times it overflows
  const SoftTissueWrench overflow = soft_tissue_wrench(sample(), far, Twist{});
  EXPECT_FALSE(overflow.valid);
  EXPECT_TRUE(overflow.wrench_F.is_finite());
}

}  // namespace
}  // namespace robossis
