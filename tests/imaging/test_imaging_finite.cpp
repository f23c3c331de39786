/// Finite input never gives a non-finite projection with a success status: CArm::project of the source
/// point, points on and behind the source plane, and points whose image coordinates overflow.
/// Reference: the pinhole model u = N/2 + SID x_C / (depth pitch) written out for the AP view.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "robossis/imaging/carm.hpp"

namespace {

using namespace robossis;

TEST(CArmFinite, SourcePointAndPointsBehindItAreNotInFront) {
  const CArm c;
  for (const Vector3d& p : {c.source_position(), Vector3d(c.source_position() + 0.2 * c.rotation().col(0)),
                            Vector3d(c.source_position() - 0.1 * c.beam_direction()),
                            Vector3d(c.source_position() - 1e300 * c.beam_direction())}) {
    const Projection pr = c.project(p);
    EXPECT_FALSE(pr.ok()) << p.transpose();
    EXPECT_FALSE(pr.in_front()) << p.transpose();
    EXPECT_FALSE(std::isinf(pr.u)) << p.transpose();
    EXPECT_FALSE(std::isinf(pr.v)) << p.transpose();
    EXPECT_TRUE(std::isfinite(pr.depth)) << p.transpose();
    EXPECT_LE(pr.depth, 0.0);
  }
}

TEST(CArmFinite, OverflowingImageCoordinatesAreAStatus) {
  const CArm c;
  // Just in front of the source plane, far off axis: u = N/2 + SID x / (depth pitch) overflows.
  const Vector3d p = c.source_position() + 1e-300 * c.beam_direction() + 1e300 * c.rotation().col(0);
  const Projection pr = c.project(p);
  EXPECT_FALSE(pr.ok());
  EXPECT_FALSE(std::isinf(pr.u));
  EXPECT_FALSE(std::isinf(pr.v));
  // Huge world coordinates whose difference from the rotation centre overflows.
  const Projection far = c.project(Vector3d(1.7e308, -1.7e308, 1.7e308));
  EXPECT_FALSE(far.ok());
  EXPECT_FALSE(std::isinf(far.u) || std::isinf(far.v));
}

TEST(CArmFinite, PointsInFrontStillProjectAsThePinholeModel) {
  const CArm c;  // AP view: x_C = -x_W, y_C = z_W, z_C = y_W; source at y_W = -SOD
  const double sid = c.source_to_detector(), sod = c.source_to_isocenter(), pitch = c.pixel_pitch();
  const double half = c.pixels() / 2.0;
  for (const Vector3d& p : {Vector3d(0.01, 0.02, -0.03), Vector3d(-0.05, -0.5, 0.04), Vector3d(0.0, -0.5999, 0.0)}) {
    const Projection pr = c.project(p);
    ASSERT_TRUE(pr.ok()) << p.transpose();
    const double depth = p.y() + sod;
    EXPECT_NEAR(pr.depth, depth, 1e-15);
    EXPECT_NEAR(pr.u, half + sid * (-p.x()) / (depth * pitch), 1e-9 * std::abs(pr.u) + 1e-9);
    EXPECT_NEAR(pr.v, half + sid * p.z() / (depth * pitch), 1e-9 * std::abs(pr.v) + 1e-9);
  }
}

}  // namespace
