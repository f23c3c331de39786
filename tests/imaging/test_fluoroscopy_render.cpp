#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "robossis/imaging/attenuation.hpp"
#include "robossis/imaging/fluoroscopy_render.hpp"

namespace {
using robossis::CArm;
using robossis::Matrix3d;
using robossis::Vector3d;
using robossis::XrayScene;

TEST(Render, SingleBoxCentrePixelIsExpMinusMuChord) {
  // Odd pixel count: pixel (32, 32) has its centre exactly at (N/2, N/2), on the central ray.
  CArm c(1.0, 0.6, 0.3, 65);
  XrayScene s;
  const double mu = 40.0, hy = 0.02;
  s.add_box(Vector3d::Zero(), Matrix3d::Identity(), Vector3d(0.03, hy, 0.04), mu);  // beam along +y in AP
  const robossis::FluoroImage img = robossis::render_fluoroscopy(s, c);
  ASSERT_EQ(img.rows(), 65);
  ASSERT_EQ(img.cols(), 65);
  EXPECT_NEAR(img(32, 32), std::exp(-mu * 2 * hy), 1e-6);
  // Far outside the box's shadow: no attenuation at all.
  EXPECT_EQ(img(0, 0), 1.0f);
  // Lateral: the beam crosses the box along x.
  c.set_view("lateral");
  EXPECT_NEAR(robossis::render_fluoroscopy(s, c)(32, 32), std::exp(-mu * 0.06), 1e-6);
}

TEST(Render, EmptySceneIsAllOnes) {
  CArm c(1.0, 0.6, 0.3, 16);
  const auto img = robossis::render_fluoroscopy(XrayScene{}, c);
  EXPECT_EQ(img.minCoeff(), 1.0f);
  EXPECT_EQ(img.maxCoeff(), 1.0f);
}

// Every pixel against the per-pixel reference exp(-sum mu_i l_i) over all primitives (no bounding, no
// spans): checks the span culling, the unit-frame rays and the |D| factor.
void expect_matches_reference(const XrayScene& s, const CArm& c) {
  robossis::FluoroImage img;
  const auto stats = robossis::render_fluoroscopy(s, c, img);
  const int n = c.pixels();
  int covered = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double tau = s.optical_depth(c.pixel_ray(j + 0.5, i + 0.5));
      covered += tau > 0;
      ASSERT_NEAR(-std::log(static_cast<double>(img(i, j))), tau, 2e-6 * (1 + tau)) << "pixel " << i << ", " << j;
      ASSERT_GT(img(i, j), 0.0f);
      ASSERT_LE(img(i, j), 1.0f);
    }
  }
  EXPECT_GT(covered, n * n / 10);
  EXPECT_GT(stats.pixel_visits, 0u);
  EXPECT_EQ(stats.floored_pixels, 0u);
}

XrayScene mixed_scene() {
  XrayScene s;
  const auto R = [](double a, double b) {
    return Matrix3d(
        (Eigen::AngleAxisd(a, Vector3d::UnitZ()) * Eigen::AngleAxisd(b, Vector3d::UnitX())).toRotationMatrix());
  };
  s.add_cylinder(Vector3d(0, 0, 0), R(0, 0), 0.08, 0.3, 0.7);  // larger than the field of view
  s.add_box(Vector3d(0.02, 0.01, -0.03), R(0.5, 0.3), Vector3d(0.01, 0.03, 0.02), 50);
  s.add_ellipsoid(Vector3d(-0.03, -0.02, 0.02), R(-0.7, 1.0), Vector3d(0.02, 0.012, 0.035), 60);
  s.add_cylinder(Vector3d(0.0, 0.0, 0.04), R(0.2, 1.3), 0.006, 0.07, 300);
  s.add_capsule_between(Vector3d(-0.08, 0.03, -0.06), Vector3d(0.07, -0.02, 0.05), 0.004, 600);
  s.add_capsule(Vector3d(0.03, 0.05, 0.05), R(1.0, 0.4), 0.01, 0.0, 100);  // a ball
  s.add_tube(Vector3d(-0.01, 0.0, -0.02), R(0.3, 0.2), 0.014, 0.008, 0.06, 120);
  return s;
}

TEST(Render, MatchesPerPixelReferenceInStandardAndObliqueViews) {
  const XrayScene s = mixed_scene();
  CArm c(1.0, 0.6, 0.3, 97, Vector3d(0, 0, 0.01));
  expect_matches_reference(s, c);
  c.set_view("lateral");
  expect_matches_reference(s, c);
  c.set_angles(0.6, -0.45);
  c.set_translation(Vector3d(0.01, -0.02, 0.015));
  expect_matches_reference(s, c);
}

TEST(Render, PrimitiveAroundTheSourceUsesTheFullImage) {
  // A box enclosing the source: its bounding box reaches behind the source plane; the rays start inside.
  CArm c(1.0, 0.6, 0.3, 41);
  XrayScene s;
  s.add_box(c.source_position(), Matrix3d::Identity(), Vector3d(0.05, 0.05, 0.05), 10);
  s.add_ellipsoid(Vector3d::Zero(), Matrix3d::Identity(), Vector3d(0.02, 0.02, 0.02), 50);
  expect_matches_reference(s, c);
  // Central pixel: 0.05 m of the box from the source (the ray leaves the box at y = -0.55), plus the
  // sphere's diameter.
  const auto img = robossis::render_fluoroscopy(s, c);
  EXPECT_NEAR(img(20, 20), std::exp(-10 * 0.05 - 50 * 0.04), 1e-6);
}

TEST(Render, ThinDiagonalRodVisitsOnlyItsOwnPixels) {
  // A 4 mm rod across the whole field from corner to corner: its bounding rectangle is the whole image,
  // the per-row spans cover a few percent of it.
  CArm c(1.0, 0.6, 0.3, 256);
  XrayScene s;
  s.add_cylinder_between(Vector3d(-0.1, 0, -0.1), Vector3d(0.1, 0, 0.1), 0.002, 500);
  robossis::FluoroImage img;
  const auto st = robossis::render_fluoroscopy(s, c, img);
  std::size_t dark = 0;
  for (Eigen::Index k = 0; k < img.size(); ++k) dark += img.data()[k] < 1.0f;
  EXPECT_GT(dark, 1000u);
  EXPECT_GE(st.pixel_visits, dark);
  EXPECT_LT(st.pixel_visits, 2 * dark + 4 * 256u);  // spans hug the rod: at most a few pixels of slack per row
  EXPECT_EQ(st.primitives_drawn, 1u);
}

TEST(Render, ChecksTheBufferSize) {
  CArm c(1.0, 0.6, 0.3, 8);
  XrayScene s;
  std::vector<float> buf(64);
  EXPECT_NO_THROW(robossis::render_fluoroscopy(s, c, buf.data(), 8, 8));
  EXPECT_THROW(robossis::render_fluoroscopy(s, c, buf.data(), 8, 7), robossis::InvalidArgument);
  EXPECT_THROW(robossis::render_fluoroscopy(s, c, nullptr, 8, 8), robossis::InvalidArgument);
}

TEST(Render, FloorsHugeOpticalDepthsAndSaysSo) {
  CArm c(1.0, 0.6, 0.3, 9);
  XrayScene s;
  s.add_box(Vector3d::Zero(), Matrix3d::Identity(), Vector3d(0.05, 0.05, 0.05), 5000);  // tau = 500
  const auto img_stats = [&] {
    robossis::FluoroImage img;
    const auto st = robossis::render_fluoroscopy(s, c, img);
    return std::make_pair(img, st);
  }();
  EXPECT_GT(img_stats.second.floored_pixels, 0u);
  EXPECT_GT(img_stats.first(4, 4), 0.0f);
  EXPECT_NEAR(img_stats.first(4, 4), std::exp(-robossis::kMaxOpticalDepth), 1e-40);
}

TEST(Attenuation, DefaultsGiveThePapersOpacities) {
  const robossis::XrayMaterials m;
  EXPECT_NEAR(robossis::opacity_of(m.bone, 0.028), 0.8, 1e-12);
  EXPECT_NEAR(robossis::opacity_of(m.soft_tissue, 0.160), 0.1, 1e-12);
  EXPECT_NEAR(robossis::opacity_of(m.metal, 0.005), 0.95, 1e-12);
  EXPECT_NEAR(robossis::mu_from_opacity(0.8, 0.028), m.bone, 1e-12);
  EXPECT_THROW((void)robossis::mu_from_opacity(1.0, 0.01), robossis::InvalidArgument);
  EXPECT_THROW((void)robossis::mu_from_opacity(0.5, 0.0), robossis::InvalidArgument);
}

// The corners of the ranges CArm and XrayScene accept (imaging_limits.hpp) render finite pixels in [0, 1]:
// the limits are there so that the renderer's float sums cannot overflow, so test them at their extremes.
TEST(Render, ExtremesOfTheAcceptedRangesRenderFinitePixels) {
  const double L = robossis::kMaxImagingLength, m = robossis::kMinImagingSize, mu = robossis::kMaxAttenuation;
  const CArm arms[] = {CArm(2 * m, m, m, 9), CArm(L, 0.999 * L, L, 9, Vector3d(L, -L, L)), CArm(L, m, m, 9),
                       CArm(1.0, 0.6, L, 9, Vector3d(0, 0, -L))};
  for (const CArm& c0 : arms) {
    for (const double size : {m, 1e-3, L}) {
      for (const double centre : {0.0, L, -L}) {
        CArm c = c0;
        c.set_translation(Vector3d(-L, L, 0));
        XrayScene s;
        s.add_box(Vector3d(centre, -centre, centre), Matrix3d::Identity(), Vector3d::Constant(size), mu);
        s.add_ellipsoid(Vector3d(0, centre, 0), Matrix3d::Identity(), Vector3d(size, L, m), mu);
        if (size >= 2 * m) s.add_tube(Vector3d::Zero(), Matrix3d::Identity(), size, size / 2, L, mu);
        const robossis::FluoroImage img = robossis::render_fluoroscopy(s, c);
        ASSERT_TRUE(img.allFinite()) << "SID " << c.source_to_detector() << " size " << size << " centre " << centre;
        EXPECT_GE(img.minCoeff(), 0.0f);
        EXPECT_LE(img.maxCoeff(), 1.0f);
      }
    }
  }
}

}  // namespace
