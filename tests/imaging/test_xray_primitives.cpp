#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "robossis/imaging/xray_primitives.hpp"
#include "robossis/imaging/xray_scene.hpp"

namespace {
using robossis::Ray;
using robossis::Vector3d;
using robossis::Matrix3d;
using robossis::chord_length;

Ray ray(const Vector3d& o, const Vector3d& d, double tmax = INFINITY) { return Ray{o, d, tmax}; }

Matrix3d some_rotation(double a, double b, double c) {
  return (Eigen::AngleAxisd(a, Vector3d::UnitZ()) * Eigen::AngleAxisd(b, Vector3d::UnitY()) *
          Eigen::AngleAxisd(c, Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(Chord, BoxClosedForms) {
  const Matrix3d R = some_rotation(0.3, -0.4, 0.7);
  const Vector3d c(0.1, -0.2, 0.05);
  const robossis::XrayBox box{c, R, Vector3d(0.02, 0.03, 0.05)};
  // Through the centre along each local axis: 2 h_k.
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(chord_length(box, ray(c - R.col(k), 0.5 * R.col(k))), 2 * box.half_extents[k], 1e-14);
  }
  // Oblique through the centre in the local xy plane, leaving through the x faces: 2 h_x / cos(alpha).
  const double al = 0.4;  // tan(0.4) * 0.02 < 0.03
  const Vector3d w = std::cos(al) * R.col(0) + std::sin(al) * R.col(1);
  EXPECT_NEAR(chord_length(box, ray(c - w, w)), 2 * 0.02 / std::cos(al), 1e-14);
  // Offset parallel to x inside the box: still 2 h_x; outside: miss.
  EXPECT_NEAR(chord_length(box, ray(c - R.col(0) + 0.029 * R.col(1), R.col(0))), 0.04, 1e-14);
  EXPECT_EQ(chord_length(box, ray(c - R.col(0) + 0.031 * R.col(1), R.col(0))), 0.0);
  // Grazing an edge at 45 deg (touches the corner line x = h_x, y = h_y): zero length.
  const Vector3d e = (R.col(0) - R.col(1)).normalized();
  const Vector3d edge = c + 0.02 * R.col(0) + 0.03 * R.col(1);
  EXPECT_NEAR(chord_length(box, ray(edge - e, e)), 0.0, 1e-12);
  // Starting inside at the centre: h_x. Ray segment ending inside (t_max): the part up to t_max.
  EXPECT_NEAR(chord_length(box, ray(c, R.col(0))), 0.02, 1e-14);
  EXPECT_NEAR(chord_length(box, ray(c - R.col(0), R.col(0), 1.0)), 0.02, 1e-14);
  // Behind the origin: nothing. A zero direction: nothing (not NaN), even from inside.
  EXPECT_EQ(chord_length(box, ray(c + R.col(0), R.col(0))), 0.0);
  EXPECT_EQ(chord_length(box, ray(c, Vector3d::Zero())), 0.0);
  EXPECT_EQ(chord_length(robossis::XrayTube{c, R, 0.02, 0.01, 0.05}, ray(c + 0.015 * R.col(0), Vector3d::Zero())), 0.0);
}

TEST(Chord, EllipsoidClosedForms) {
  const Vector3d c(0.01, 0.02, -0.03);
  const robossis::XrayEllipsoid sphere{c, Matrix3d::Identity(), Vector3d::Constant(0.05)};
  for (const double b : {0.0, 0.01, 0.03, 0.049}) {
    EXPECT_NEAR(chord_length(sphere, ray(c + Vector3d(-1, b, 0), Vector3d(3, 0, 0))),
                2 * std::sqrt(0.05 * 0.05 - b * b), 1e-13);
  }
  EXPECT_NEAR(chord_length(sphere, ray(c + Vector3d(-1, 0.05, 0), Vector3d::UnitX())), 0.0, 1e-12);  // tangent
  EXPECT_EQ(chord_length(sphere, ray(c + Vector3d(-1, 0.0501, 0), Vector3d::UnitX())), 0.0);         // miss
  EXPECT_NEAR(chord_length(sphere, ray(c, Vector3d(0, 0, -2))), 0.05, 1e-14);                        // inside
  // Rotated ellipsoid, ray through the centre along w: 2 / sqrt(w_L^T diag(1/r^2) w_L).
  const Matrix3d R = some_rotation(-0.5, 0.2, 1.1);
  const Vector3d r(0.02, 0.05, 0.08);
  const robossis::XrayEllipsoid el{c, R, r};
  const Vector3d w = Vector3d(0.3, -0.5, 0.8).normalized();
  const Vector3d wl = R.transpose() * w;
  const double expect = 2.0 / std::sqrt((wl.array() / r.array()).square().sum());
  EXPECT_NEAR(chord_length(el, ray(c - 0.5 * w, 0.25 * w)), expect, 1e-14);
}

TEST(Chord, CylinderClosedForms) {
  const Matrix3d R = some_rotation(0.2, 0.9, -0.3);
  const Vector3d c(0.0, 0.1, 0.2);
  const robossis::XrayCylinder cyl{c, R, 0.015, 0.1};
  const Vector3d ax = R.col(2), n1 = R.col(0), n2 = R.col(1);
  for (const double b : {0.0, 0.005, 0.0149}) {
    EXPECT_NEAR(chord_length(cyl, ray(c + 0.05 * ax - n1 + b * n2, n1)), 2 * std::sqrt(0.015 * 0.015 - b * b), 1e-13);
  }
  EXPECT_NEAR(chord_length(cyl, ray(c - n1 + 0.015 * n2, n1)), 0.0, 1e-12);  // tangent
  EXPECT_EQ(chord_length(cyl, ray(c + 0.1001 * ax - n1, n1)), 0.0);          // beyond the cap
  EXPECT_NEAR(chord_length(cyl, ray(c - ax, ax)), 0.2, 1e-14);               // along the axis
  EXPECT_NEAR(chord_length(cyl, ray(c + 0.01 * n1 - ax, ax)), 0.2, 1e-14);   // parallel, inside
  EXPECT_EQ(chord_length(cyl, ray(c + 0.02 * n1 - ax, ax)), 0.0);            // parallel, outside
  for (const double beta : {0.05, 0.3, 1.2}) {                               // through the centre at beta from the axis
    const Vector3d w = std::cos(beta) * ax + std::sin(beta) * n2;
    EXPECT_NEAR(chord_length(cyl, ray(c - w, w)), std::min(0.2 / std::cos(beta), 0.03 / std::sin(beta)), 1e-13);
  }
  EXPECT_NEAR(chord_length(cyl, ray(c, n1)), 0.015, 1e-14);  // starting inside
}

TEST(Chord, CapsuleClosedForms) {
  const Matrix3d R = some_rotation(1.0, -0.2, 0.4);
  const Vector3d c(0.05, 0.0, -0.1);
  const double r = 0.01, h = 0.04;
  const robossis::XrayCapsule cap{c, R, r, h};
  const Vector3d ax = R.col(2), n1 = R.col(0), n2 = R.col(1);
  EXPECT_NEAR(chord_length(cap, ray(c - ax, ax)), 2 * (h + r), 1e-14);  // along the axis
  EXPECT_NEAR(chord_length(cap, ray(c - n1, n1)), 2 * r, 1e-14);        // across the core
  for (const double b : {0.003, 0.0099}) {  // parallel to the axis at offset b: 2 h + 2 sqrt(r^2 - b^2)
    EXPECT_NEAR(chord_length(cap, ray(c + b * n1 - ax, ax)), 2 * h + 2 * std::sqrt(r * r - b * b), 1e-13);
  }
  for (const double z : {0.041, 0.045, 0.0499}) {  // across a cap at z > h: 2 sqrt(r^2 - (z - h)^2)
    EXPECT_NEAR(chord_length(cap, ray(c + z * ax - n1, n1)), 2 * std::sqrt(r * r - (z - h) * (z - h)), 1e-12);
  }
  EXPECT_NEAR(chord_length(cap, ray(c + 0.05 * ax - n1, n1)), 0.0, 1e-12);  // tangent to the cap's tip
  EXPECT_EQ(chord_length(cap, ray(c + 0.02 * n2 - n1, n1)), 0.0);           // miss
  EXPECT_NEAR(chord_length(cap, ray(c, ax)), h + r, 1e-14);                 // inside
  // A sphere (h = 0).
  const robossis::XrayCapsule ball{c, R, r, 0.0};
  EXPECT_NEAR(chord_length(ball, ray(c + 0.005 * n2 - n1, n1)), 2 * std::sqrt(r * r - 0.005 * 0.005), 1e-13);
}

TEST(Chord, TubeClosedForms) {
  const Matrix3d R = some_rotation(-0.6, 0.5, 0.2);
  const Vector3d c(0.02, -0.01, 0.1);
  const double ro = 0.014, ri = 0.008, h = 0.07;
  const robossis::XrayTube tube{c, R, ro, ri, h};
  const Vector3d ax = R.col(2), n1 = R.col(0), n2 = R.col(1);
  for (const double b : {0.0, 0.004, 0.0079}) {  // through the bore: 2 (sqrt(ro^2 - b^2) - sqrt(ri^2 - b^2))
    EXPECT_NEAR(chord_length(tube, ray(c - n1 + b * n2, n1)),
                2 * (std::sqrt(ro * ro - b * b) - std::sqrt(ri * ri - b * b)), 1e-13);
  }
  for (const double b : {0.0081, 0.012}) {  // wall only: the outer chord
    EXPECT_NEAR(chord_length(tube, ray(c - n1 + b * n2, n1)), 2 * std::sqrt(ro * ro - b * b), 1e-13);
  }
  EXPECT_NEAR(chord_length(tube, ray(c + 0.011 * n1 - ax, ax)), 2 * h, 1e-14);  // along the axis in the wall
  EXPECT_EQ(chord_length(tube, ray(c + 0.005 * n1 - ax, ax)), 0.0);             // along the axis in the bore
  EXPECT_EQ(chord_length(tube, ray(c + 0.0701 * ax - n1, n1)), 0.0);            // beyond the end
  EXPECT_NEAR(chord_length(tube, ray(c, n1)), ro - ri, 1e-14);                  // from the axis outward
  EXPECT_NEAR(chord_length(tube, ray(c - n1 + ro * n2, n1)), 0.0, 1e-12);       // tangent
}

// Brute force: sample the ray densely and count points inside (an independent reference).
bool inside(const robossis::XrayPrimitive& p, const Vector3d& x) {
  const Vector3d l = p.rotation.transpose() * (x - p.center);
  switch (p.shape) {
    case robossis::XrayShape::kBox: return (l.cwiseAbs().array() <= p.size.array()).all();
    case robossis::XrayShape::kEllipsoid: return (l.array() / p.size.array()).square().sum() <= 1;
    case robossis::XrayShape::kCylinder: return l.head<2>().norm() <= p.size.x() && std::abs(l.z()) <= p.size.z();
    case robossis::XrayShape::kCapsule: {
      const double z = std::clamp(l.z(), -p.size.z(), p.size.z());
      return (l - Vector3d(0, 0, z)).norm() <= p.size.x();
    }
    case robossis::XrayShape::kTube: {
      const double q = l.head<2>().norm();
      return q <= p.size.x() && q >= p.size.y() && std::abs(l.z()) <= p.size.z();
    }
  }
  return false;
}

TEST(Chord, AgreesWithDenseSamplingOnRandomCases) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1), S(0.01, 0.05);
  int hits = 0;
  for (int shape = 0; shape < 5; ++shape) {
    for (int k = 0; k < 25; ++k) {
      robossis::XrayPrimitive p;
      p.shape = static_cast<robossis::XrayShape>(shape);
      p.center = 0.02 * Vector3d(U(rng), U(rng), U(rng));
      p.rotation = some_rotation(3 * U(rng), 3 * U(rng), 3 * U(rng));
      p.size = Vector3d(S(rng), S(rng), S(rng));
      if (shape == 2 || shape == 3) p.size.y() = p.size.x();
      if (shape == 4) p.size.y() = 0.6 * p.size.x();
      const Vector3d o = 0.15 * Vector3d(U(rng), U(rng), U(rng)).normalized();
      const Vector3d target = 0.03 * Vector3d(U(rng), U(rng), U(rng));
      const Ray r{o, 2.0 * (target - o), 1.0};
      const int n = 200000;
      const double len = r.direction.norm();
      int in = 0;
      for (int s = 0; s < n; ++s) in += inside(p, r.origin + (s + 0.5) / n * r.direction) ? 1 : 0;
      const double sampled = len * in / n;
      EXPECT_NEAR(p.chord(r), sampled, 3 * len / n) << robossis::to_string(p.shape) << " case " << k;
      hits += in > 0;
    }
  }
  EXPECT_GT(hits, 75);  // most rays hit: the comparison is not vacuous
}

TEST(Chord, IndependentOfDirectionScale) {
  const robossis::XrayCylinder cyl{Vector3d::Zero(), some_rotation(0.3, 0.2, 0.1), 0.02, 0.05};
  const Vector3d o(-0.3, 0.01, 0.02), d(1, 0.05, -0.02);
  EXPECT_NEAR(chord_length(cyl, ray(o, d)), chord_length(cyl, ray(o, 7.5 * d)), 1e-15);
}

TEST(XrayScene, RejectsBadInput) {
  robossis::XrayScene s;
  const Matrix3d I = Matrix3d::Identity();
  EXPECT_THROW(s.add_box(Vector3d(NAN, 0, 0), I, Vector3d::Constant(0.01), 1), robossis::InvalidArgument);
  EXPECT_THROW(s.add_box(Vector3d::Zero(), 2 * I, Vector3d::Constant(0.01), 1), robossis::InvalidArgument);
  EXPECT_THROW(s.add_box(Vector3d::Zero(), I, Vector3d(0.01, 0, 0.01), 1), robossis::InvalidArgument);
  EXPECT_THROW(s.add_ellipsoid(Vector3d::Zero(), I, Vector3d::Constant(0.01), -1), robossis::InvalidArgument);
  EXPECT_THROW(s.add_cylinder(Vector3d::Zero(), I, 0.01, INFINITY, 1), robossis::InvalidArgument);
  EXPECT_THROW(s.add_capsule(Vector3d::Zero(), I, 0.01, -0.01, 1), robossis::InvalidArgument);
  EXPECT_THROW(s.add_tube(Vector3d::Zero(), I, 0.01, 0.01, 0.05, 1), robossis::InvalidArgument);
  EXPECT_THROW(s.add_tube(Vector3d::Zero(), I, 0.01, 0.0, 0.05, 1), robossis::InvalidArgument);
  EXPECT_THROW(s.add_cylinder_between(Vector3d::Zero(), Vector3d::Zero(), 0.01, 1), robossis::InvalidArgument);
  // Outside imaging_limits.hpp: sizes near the smallest double, lengths beyond 1 km, mu beyond 1e6 /m.
  EXPECT_THROW(s.add_box(Vector3d::Zero(), I, Vector3d(0.01, 1e-300, 0.01), 1), robossis::InvalidArgument);
  EXPECT_THROW(s.add_ellipsoid(Vector3d::Zero(), I, Vector3d(1e16, 0.01, 0.01), 1), robossis::InvalidArgument);
  EXPECT_THROW(s.add_box(Vector3d(0, 0, 1e20), I, Vector3d::Constant(0.01), 1), robossis::InvalidArgument);
  EXPECT_THROW(s.add_box(Vector3d::Zero(), I, Vector3d::Constant(0.01), 1e30), robossis::InvalidArgument);
  EXPECT_EQ(s.size(), 0u);
  try {
    s.add_box(Vector3d::Zero(), I, Vector3d::Constant(0.01), -2.5);
    FAIL();
  } catch (const robossis::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("-2.5"), std::string::npos) << e.what();
  }
  const auto id = s.add_capsule_between(Vector3d(0, 0, 0), Vector3d(0, 0.1, 0), 0.01, 3.0);
  EXPECT_NEAR((s.primitive(id).rotation.col(2) - Vector3d::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.primitive(id).size.z(), 0.05, 1e-15);
  EXPECT_THROW(s.set_pose(5, Vector3d::Zero(), I), robossis::InvalidArgument);
  EXPECT_THROW(s.set_mu(id, NAN), robossis::InvalidArgument);
  EXPECT_THROW(s.set_mu(id, 2e6), robossis::InvalidArgument);
  EXPECT_THROW(s.set_pose(id, Vector3d(5e3, 0, 0), I), robossis::InvalidArgument);
}

}  // namespace
