// sat_contact's contact point for two faces pressed flat together (the bone shafts of a transverse fracture
// pushed into each other off-axis), against the centroid of the boxes' intersection volume found by brute
// force: a grid of points, each tested against both boxes here. Such a contact ties a face normal with an
// edge axis (edges crossing in the face plane), and a hair of tilt lets the edge axis win; the point must
// not jump to the edges' crossing (a corner of the patch) when it does.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "robossis/contact/sat.hpp"

namespace {
using robossis::Contact;
using robossis::Matrix3d;
using robossis::Obb;
using robossis::SatAxisKind;
using robossis::Vector3d;

bool inside(const Obb& o, const Vector3d& p) {
  const Vector3d q = o.rotation.transpose() * (p - o.center);
  return std::abs(q.x()) <= o.half_extents.x() && std::abs(q.y()) <= o.half_extents.y() &&
         std::abs(q.z()) <= o.half_extents.z();
}

// Centroid of the points of a midpoint grid over [lo, hi] (n cells per side) that lie in both boxes.
Vector3d intersection_centroid(const Obb& a, const Obb& b, const Vector3d& lo, const Vector3d& hi, int n) {
  Vector3d sum = Vector3d::Zero();
  long count = 0;
  const Vector3d step = (hi - lo) / n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vector3d p = lo + Vector3d((i + 0.5) * step.x(), (j + 0.5) * step.y(), (k + 0.5) * step.z());
        if (inside(a, p) && inside(b, p)) {
          sum += p;
          ++count;
        }
      }
  EXPECT_GT(count, 1000);
  return sum / static_cast<double>(count);
}

// The femur shafts: proximal 28 x 28 mm with its end face at z = 0.150 m, distal 28 x 28 mm moved 5 mm
// along +x and 1.9 mm into it, turned by rx about x, then ry about y.
struct ShaftPress {
  Obb a, b;
  ShaftPress(double rx, double ry) {
    a = Obb{Vector3d(0, 0, 0.050), Matrix3d::Identity(), Vector3d(0.014, 0.014, 0.100)};
    const Matrix3d R =
        (Eigen::AngleAxisd(rx, Vector3d::UnitX()) * Eigen::AngleAxisd(ry, Vector3d::UnitY())).toRotationMatrix();
    b = Obb{Vector3d(0.005, 0, 0.150 + 0.075 - 0.0019), R, Vector3d(0.014, 0.014, 0.075)};
  }
};

TEST(ContactPoint, FlatPressIsTheIntersectionCentroidWhicheverAxisWins) {
  // Overlap in x: [-9, 14] mm, so the patch centre is x = 2.5 mm, y = 0 (2.5 mm on the -x side of the
  // distal box's centre line at x = 5 mm), whatever axis the SAT picks.
  int edge_wins = 0, cases = 0;
  for (double rx : {0.0, -4.6e-4, 2e-3}) {
    for (double ry : {0.0, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
      const ShaftPress s(rx, ry);
      const Contact c = robossis::sat_contact(s.a, s.b);
      ASSERT_TRUE(c.colliding);
      edge_wins += c.axis_kind() == SatAxisKind::kEdge;
      ++cases;
      const Vector3d g =
          intersection_centroid(s.a, s.b, Vector3d(-0.015, -0.015, 0.1475), Vector3d(0.020, 0.015, 0.1525), 120);
      // In the face plane the estimate is the patch centre up to the tilt's shift of the corner weights
      // (measured: at most 0.31 mm for tilts up to 2e-3 rad, 0.78 mm at 1e-2 rad; the edges' crossing
      // would be 16 mm off); along the normal it is halfway through the depth (0.07 mm at most).
      EXPECT_LT((c.point - g).head<2>().norm(), ry < 5e-3 ? 0.4e-3 : 1e-3)
          << "rx " << rx << " ry " << ry << " axis " << c.axis;
      EXPECT_NEAR(c.point.z(), g.z(), 0.1e-3) << "rx " << rx << " ry " << ry;
    }
  }
  // The regime this guards: the edge axis a_1 x b_0 wins on most of the tilted cases.
  EXPECT_GE(edge_wins, cases / 2);
}

TEST(ContactPoint, NoJumpWhenTheEdgeAxisTakesOverFromTheFace) {
  // Tilt about y from 0 (face a_z wins the tie) to 2e-6 rad (the edge axis undercuts it): the point moves
  // by the tilt's tiny shift of the patch, never by the patch size.
  const double rx = -4.6e-4;
  Vector3d prev = robossis::sat_contact(ShaftPress(rx, 0.0).a, ShaftPress(rx, 0.0).b).point;
  int prev_axis = robossis::sat_contact(ShaftPress(rx, 0.0).a, ShaftPress(rx, 0.0).b).axis;
  int changes = 0;
  double max_step = 0.0;
  for (int k = 1; k <= 200; ++k) {
    const ShaftPress s(rx, 1e-8 * k);
    const Contact c = robossis::sat_contact(s.a, s.b);
    ASSERT_TRUE(c.colliding);
    changes += c.axis != prev_axis;
    max_step = std::max(max_step, (c.point - prev).norm());
    prev = c.point;
    prev_axis = c.axis;
  }
  EXPECT_GE(changes, 1);      // the sweep crosses a change of winner
  EXPECT_LT(max_step, 1e-7);  // 0.1 um per 1e-8 rad (the jump to the crossing was 16 mm)
}

}  // namespace
