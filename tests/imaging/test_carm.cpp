#include <cmath>
#include <utility>

#include <gtest/gtest.h>

#include "robossis/imaging/carm.hpp"
#include "robossis/imaging/carm_jog.hpp"

namespace {
using robossis::CArm;
using robossis::Vector3d;
constexpr double kPi = 3.14159265358979323846;

// Independent reference: intersect the line source -> p with the detector plane and express the hit in
// the detector's (u, v) axes.
void reference_project(const CArm& c, const Vector3d& p, double& u, double& v) {
  const Vector3d s = c.source_position();
  const Vector3d n = c.beam_direction();
  const Vector3d q0 = c.detector_center();
  const double t = (q0 - s).dot(n) / (p - s).dot(n);
  const Vector3d hit = s + t * (p - s);
  const double pitch = c.detector_size() / c.pixels();
  u = c.pixels() / 2.0 + (hit - q0).dot(c.rotation().col(0)) / pitch;
  v = c.pixels() / 2.0 + (hit - q0).dot(c.rotation().col(1)) / pitch;
}

TEST(CArm, DefaultsAndIsocenterAtImageCentre) {
  CArm c;
  EXPECT_DOUBLE_EQ(c.source_to_detector(), 1.0);
  EXPECT_DOUBLE_EQ(c.source_to_isocenter(), 0.6);
  EXPECT_DOUBLE_EQ(c.detector_size(), 0.3);
  EXPECT_EQ(c.pixels(), 512);
  const auto p = c.project(Vector3d::Zero());
  EXPECT_NEAR(p.u, 256.0, 1e-12);
  EXPECT_NEAR(p.v, 256.0, 1e-12);
  EXPECT_NEAR(p.depth, 0.6, 1e-12);
  CArm d(1.2, 0.7, 0.25, 301, Vector3d(0.1, -0.2, 0.3));
  d.set_angles(0.4, -0.3);
  const auto q = d.project(Vector3d(0.1, -0.2, 0.3));
  EXPECT_NEAR(q.u, 150.5, 1e-9);
  EXPECT_NEAR(q.v, 150.5, 1e-9);
  EXPECT_NEAR(q.depth, 0.7, 1e-12);
}

TEST(CArm, MagnificationIsSidOverSod) {
  CArm c(1.0, 0.6, 0.3, 512);
  const double pitch = 0.3 / 512;
  // 10 mm along x_C at the isocenter: 10 mm * SID/SOD on the detector.
  const auto p = c.project(0.01 * c.rotation().col(0));
  EXPECT_NEAR((p.u - 256.0) * pitch, 0.01 * 1.0 / 0.6, 1e-12);
  EXPECT_NEAR(p.v, 256.0, 1e-12);
  EXPECT_NEAR(c.magnification(), 1.0 / 0.6, 1e-15);
  // A point 0.2 m closer to the source is magnified SID / 0.4.
  const auto q = c.project(0.01 * c.rotation().col(1) - 0.2 * c.beam_direction());
  EXPECT_NEAR((q.v - 256.0) * pitch, 0.01 * 1.0 / 0.4, 1e-12);
  EXPECT_NEAR(q.depth, 0.4, 1e-12);
}

TEST(CArm, ProjectionMatchesLinePlaneIntersection) {
  CArm c(1.1, 0.65, 0.28, 400, Vector3d(0.02, 0.01, 0.15));
  c.set_angles(0.7, 0.25);
  c.set_translation(Vector3d(0.01, -0.02, 0.03));
  for (const Vector3d& p : {Vector3d(0.05, 0.02, 0.1), Vector3d(-0.07, 0.1, 0.25), Vector3d(0.0, -0.08, 0.2)}) {
    double u, v;
    reference_project(c, p, u, v);
    const auto q = c.project(p);
    EXPECT_NEAR(q.u, u, 1e-9);
    EXPECT_NEAR(q.v, v, 1e-9);
    EXPECT_NEAR(q.depth, (p - c.source_position()).dot(c.beam_direction()), 1e-12);
    // The pixel's ray passes through the point.
    const auto r = c.pixel_ray(q.u, q.v);
    const Vector3d w = (p - r.origin).normalized();
    EXPECT_NEAR(w.cross(r.direction.normalized()).norm(), 0.0, 1e-12);
  }
}

TEST(CArm, PixelPitchAndDetectorPointInTheApView) {
  // AP view (x_C = -x_W, y_C = z_W, beam along +y_W), isocenter c: the detector plane is y = c_y + SID - SOD,
  // pixel coordinates (u, v) sit at (u - N/2) pitch along -x_W and (v - N/2) pitch along +z_W.
  const Vector3d iso(0.01, -0.02, 0.15);
  CArm c(1.2, 0.7, 0.24, 300, iso);
  EXPECT_DOUBLE_EQ(c.pixel_pitch(), 0.24 / 300);
  const double pitch = 0.0008;
  for (const auto& [u, v] :
       {std::pair{150.0, 150.0}, std::pair{0.0, 0.0}, std::pair{300.0, 17.5}, std::pair{42.25, 280.0}}) {
    const Vector3d expected(iso.x() - (u - 150.0) * pitch, iso.y() + 0.5, iso.z() + (v - 150.0) * pitch);
    EXPECT_NEAR((c.detector_point(u, v) - expected).norm(), 0.0, 1e-14) << u << ", " << v;
    // And the pixel ray ends there, starting SOD before the isocenter.
    const auto r = c.pixel_ray(u, v);
    EXPECT_NEAR((r.origin - Vector3d(iso.x(), iso.y() - 0.7, iso.z())).norm(), 0.0, 1e-14);
    EXPECT_NEAR((r.origin + r.direction - expected).norm(), 0.0, 1e-14);
  }
  // Any view: the detector corners are SID from the source along the beam and span the detector size.
  c.set_angles(0.6, -0.2);
  const Vector3d s = c.source_position();
  const Vector3d c00 = c.detector_point(0, 0), c10 = c.detector_point(300, 0), c01 = c.detector_point(0, 300);
  EXPECT_NEAR((c00 - s).dot(c.beam_direction()), 1.2, 1e-14);
  EXPECT_NEAR((c10 - c00).norm(), 0.24, 1e-14);
  EXPECT_NEAR((c01 - c00).norm(), 0.24, 1e-14);
  EXPECT_NEAR((c10 - c00).dot(c01 - c00), 0.0, 1e-16);
  EXPECT_NEAR((c.detector_point(150, 150) - s).norm(), 1.2, 1e-14);
}

TEST(CArm, SetIsocenterMovesTheRotationCentre) {
  CArm c;
  const Vector3d iso(0.03, -0.01, 0.2), t(0.0, 0.0, 0.01);
  c.set_isocenter(iso);
  EXPECT_EQ(c.isocenter(), iso);
  // The new isocenter projects to the image centre, SOD from the source.
  auto p = c.project(iso);
  EXPECT_NEAR(p.u, 256.0, 1e-12);
  EXPECT_NEAR(p.v, 256.0, 1e-12);
  EXPECT_NEAR(p.depth, 0.6, 1e-12);
  EXPECT_NEAR((c.source_position() - Vector3d(0.03, -0.61, 0.2)).norm(), 0.0, 1e-15);  // AP: source at -y_W
  // The C rotates about it: the lateral view still centres it, with the source on +x_W.
  c.set_view(robossis::CArmView::kLateral);
  p = c.project(iso);
  EXPECT_NEAR(p.u, 256.0, 1e-12);
  EXPECT_NEAR(p.v, 256.0, 1e-12);
  EXPECT_NEAR((c.source_position() - Vector3d(0.63, -0.01, 0.2)).norm(), 0.0, 1e-15);
  // A translation adds to it.
  c.set_translation(t);
  EXPECT_NEAR((c.rotation_center() - (iso + t)).norm(), 0.0, 1e-15);
  EXPECT_THROW(c.set_isocenter(Vector3d(NAN, 0, 0)), robossis::InvalidArgument);
  EXPECT_EQ(c.isocenter(), iso);
}

TEST(CArm, TranslationMovesTheImage) {
  CArm c;
  const double pitch = 0.3 / 512;
  c.set_translation(0.02 * c.rotation().col(0));
  // The isocenter is now 20 mm to -x_C of the rotation centre.
  const auto p = c.project(Vector3d::Zero());
  EXPECT_NEAR((p.u - 256.0) * pitch, -0.02 / 0.6, 1e-12);
  const auto q = c.project(c.rotation_center());
  EXPECT_NEAR(q.u, 256.0, 1e-12);
}

TEST(CArm, OrbitalRotationMovesAPointAsPredicted) {
  CArm c;
  const double pitch = 0.3 / 512, sid = 1.0, sod = 0.6;
  const Vector3d on_axis(0, 0, 0.05);  // the orbital axis is z_W: its points do not move
  const Vector3d off_axis(0.05, 0, 0);
  const auto a0 = c.project(on_axis);
  for (const double th : {0.0, kPi / 6, kPi / 3, -kPi / 4}) {
    c.set_angles(th, 0.0);
    const auto a = c.project(on_axis);
    EXPECT_NEAR(a.u, a0.u, 1e-9);
    EXPECT_NEAR(a.v, a0.v, 1e-9);
    // x_C = (-cos th, -sin th, 0), z_C = (-sin th, cos th, 0): p_C.x = -0.05 cos th, p_C.z = -0.05 sin th.
    const auto b = c.project(off_axis);
    EXPECT_NEAR(b.u, 256.0 + sid * (-0.05 * std::cos(th)) / ((sod - 0.05 * std::sin(th)) * pitch), 1e-9) << th;
    EXPECT_NEAR(b.v, 256.0, 1e-9);
    EXPECT_NEAR(b.depth, sod - 0.05 * std::sin(th), 1e-12);
  }
}

TEST(CArm, AngularRotationTiltsAboutX) {
  CArm c;
  c.set_angles(0.0, 0.3);
  // Rx(0.3) applied to the AP beam +y.
  EXPECT_NEAR((c.beam_direction() - Vector3d(0, std::cos(0.3), std::sin(0.3))).norm(), 0.0, 1e-12);
  // Points on the x_W axis (the angular axis) do not move in the image.
  const auto p = c.project(Vector3d(0.03, 0, 0));
  CArm ap;
  const auto q = ap.project(Vector3d(0.03, 0, 0));
  EXPECT_NEAR(p.u, q.u, 1e-9);
  EXPECT_NEAR(p.v, q.v, 1e-9);
}

TEST(CArm, StandardViews) {
  CArm c(1.0, 0.6, 0.3, 512, Vector3d(0, 0, 0.15));
  c.set_view("ap");
  EXPECT_NEAR((c.beam_direction() - Vector3d::UnitY()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((c.source_position() - Vector3d(0, -0.6, 0.15)).norm(), 0.0, 1e-15);
  // Hip end (-z) at the top of the image (smaller v).
  EXPECT_LT(c.project(Vector3d(0, 0, 0.1)).v, c.project(Vector3d(0, 0, 0.2)).v);
  c.set_view("lateral");
  EXPECT_NEAR((c.beam_direction() + Vector3d::UnitX()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((c.source_position() - Vector3d(0.6, 0, 0.15)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(c.orbital(), kPi / 2, 1e-15);
  CArm d;
  d.set_view(robossis::CArmView::kLateral);
  EXPECT_NEAR((d.rotation() - Eigen::Matrix3d(Eigen::AngleAxisd(kPi / 2, Vector3d::UnitZ())) * CArm::zero_rotation())
                  .norm(),
              0.0, 1e-15);
  EXPECT_NEAR(CArm::zero_rotation().determinant(), 1.0, 1e-15);
  EXPECT_THROW(c.set_view("oblique"), robossis::InvalidArgument);
}

TEST(CArm, RejectsBadInput) {
  EXPECT_THROW(CArm(1.0, 1.0), robossis::InvalidArgument);
  EXPECT_THROW(CArm(1.0, 0.0), robossis::InvalidArgument);
  EXPECT_THROW(CArm(-1.0, 0.5), robossis::InvalidArgument);
  EXPECT_THROW(CArm(1.0, 0.6, 0.0), robossis::InvalidArgument);
  EXPECT_THROW(CArm(1.0, 0.6, 0.3, 0), robossis::InvalidArgument);
  EXPECT_THROW(CArm(1.0, 0.6, 0.3, 512, Vector3d(NAN, 0, 0)), robossis::InvalidArgument);
  CArm c;
  EXPECT_THROW(c.set_angles(INFINITY, 0), robossis::InvalidArgument);
  EXPECT_THROW(c.set_translation(Vector3d(0, NAN, 0)), robossis::InvalidArgument);
  // Lengths far outside an operating room's scale (the renderer's float sums overflow there).
  EXPECT_THROW(CArm(1e7, 0.6), robossis::InvalidArgument);
  EXPECT_THROW(CArm(1.0, 1e-300), robossis::InvalidArgument);
  EXPECT_THROW(CArm(1.0, 0.6, 1e9), robossis::InvalidArgument);
  EXPECT_THROW(c.set_isocenter(Vector3d(0, 0, 1e15)), robossis::InvalidArgument);
  EXPECT_THROW(c.set_translation(Vector3d(-2e3, 0, 0)), robossis::InvalidArgument);
  try {
    (void)CArm(1.0, 1.5);
    FAIL();
  } catch (const robossis::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("1.5"), std::string::npos) << e.what();
  }
}

TEST(CArmJog, IncrementsFromControllerInput) {
  CArm c;
  robossis::CArmJogInput in;
  in.orbital = 1.0;
  in.angular = -0.5;
  in.translation = Vector3d(0.5, 0, 0);
  const robossis::CArmJogLimits lim;
  for (int k = 0; k < 100; ++k) EXPECT_TRUE(robossis::jog(c, in, 0.01, lim).ok());
  EXPECT_NEAR(c.orbital(), lim.max_rotation_rate * 1.0, 1e-12);
  EXPECT_NEAR(c.angular(), -0.5 * lim.max_rotation_rate, 1e-12);
  EXPECT_NEAR(c.translation().x(), 0.5 * lim.max_translation_speed, 1e-12);
}

TEST(CArmJog, ReportsSaturationLimitsAndInvalidInput) {
  CArm c;
  robossis::CArmJogInput in;
  in.orbital = 2.0;  // taken as 1
  auto st = robossis::jog(c, in, 1.0);
  EXPECT_TRUE(st.input_saturated);
  EXPECT_FALSE(st.orbital_at_limit);
  EXPECT_NEAR(c.orbital(), robossis::CArmJogLimits{}.max_rotation_rate, 1e-12);
  in.orbital = 1.0;
  st = robossis::jog(c, in, 10.0);  // 300 deg requested: stops at 110 deg
  EXPECT_TRUE(st.orbital_at_limit);
  EXPECT_NEAR(c.orbital(), robossis::CArmJogLimits{}.orbital_max, 1e-12);
  const double before = c.orbital();
  in.orbital = NAN;
  st = robossis::jog(c, in, 0.01);
  EXPECT_TRUE(st.invalid_input);
  EXPECT_EQ(c.orbital(), before);
  in.orbital = 0;
  EXPECT_TRUE(robossis::jog(c, in, -1.0).invalid_input);
}

}  // namespace
