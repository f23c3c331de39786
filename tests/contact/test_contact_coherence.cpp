// Coherence on the winning SAT axis, pop-through guard and Hunt-Crossley against constructed cases.
#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "robossis/contact/contact_coherence.hpp"

namespace {

using namespace robossis;

Obb box(const Vector3d& c, const Vector3d& e, const Matrix3d& R = Matrix3d::Identity()) { return Obb{c, R, e}; }

// Unit cubes (half extent 0.5) with b offset diagonally: overlap along x = 1 - tx, along y = 1 - ty. With tx
// alternating slightly above and below ty the plain argmin flips between axes 0 and 1 (90 deg apart).
TEST(ContactCoherence, NearlyEqualAxesPlainFlipsCoherentKeeps) {
  const Obb a = box(Vector3d::Zero(), Vector3d::Constant(0.5));
  ContactQualityOptions opt = ContactQualityOptions::coherent();
  PairCoherence st;
  int plain_switches = 0, coherent_switches = 0, prev_plain = -1, prev_coh = -1;
  for (int k = 0; k < 20; ++k) {
    const double eps = (k % 2 == 0 ? 1.0 : -1.0) * 2e-5;  // 20 um, below the 100 um absolute margin
    const Obb b = box(Vector3d(0.9 + eps, 0.9 - eps, 0.0), Vector3d::Constant(0.5));
    const Contact plain = sat_contact(a, b);
    const Contact coh = sat_contact_coherent(a, b, opt, st);
    ASSERT_TRUE(plain.colliding && coh.colliding);
    // Overlaps in closed form: x: 0.1 - eps, y: 0.1 + eps.
    EXPECT_NEAR(plain.depth, 0.1 - std::abs(eps), 1e-12);
    if (prev_plain >= 0 && plain.axis != prev_plain) ++plain_switches;
    if (prev_coh >= 0 && coh.axis != prev_coh) ++coherent_switches;
    prev_plain = plain.axis;
    prev_coh = coh.axis;
    // Coherent keeps axis 0 (x): depth = its overlap, normal +x.
    EXPECT_EQ(coh.axis, 0);
    EXPECT_NEAR(coh.depth, 0.1 - eps, 1e-12);
    EXPECT_NEAR((coh.normal - Vector3d::UnitX()).norm(), 0.0, 1e-12);
  }
  EXPECT_EQ(plain_switches, 19);
  EXPECT_EQ(coherent_switches, 0);
}

TEST(ContactCoherence, SwitchesWhenAnotherAxisIsClearlySmaller) {
  const Obb a = box(Vector3d::Zero(), Vector3d::Constant(0.5));
  ContactQualityOptions opt = ContactQualityOptions::coherent();
  PairCoherence st;
  (void)sat_contact_coherent(a, box(Vector3d(0.9, 0.89, 0.0), Vector3d::Constant(0.5)), opt, st);
  EXPECT_EQ(st.axis, 0);
  // y overlap 0.05 vs x overlap 0.1: smaller by more than 5 % + 0.1 mm -> switch to axis 1.
  const Contact c = sat_contact_coherent(a, box(Vector3d(0.9, 0.95, 0.0), Vector3d::Constant(0.5)), opt, st);
  EXPECT_EQ(c.axis, 1);
  EXPECT_NEAR(c.depth, 0.05, 1e-12);
}

// A thin plate a (half thickness 0.01) and a cube b pushed down through it along -z. Plain SAT: once b's
// centre passes a's centre the normal flips from +z to -z (pop-through). Guarded: the normal stays +z and the
// depth keeps growing as r_a + r_b - t.z.
TEST(ContactCoherence, DeepPushDoesNotFlip) {
  const Obb a = box(Vector3d::Zero(), Vector3d(1.0, 1.0, 0.01));
  const Vector3d eb(0.05, 0.05, 0.05);
  ContactQualityOptions opt = ContactQualityOptions::coherent();
  PairCoherence st;
  int plain_flips = 0, guarded_flips = 0;
  Vector3d prev_plain = Vector3d::Zero(), prev_guard = Vector3d::Zero();
  for (int k = 0; k <= 120; ++k) {
    const double z = 0.07 - 0.001 * k;  // contact starts at z = 0.06, ends at z = -0.05
    const Obb b = box(Vector3d(0, 0, z), eb);
    const Contact plain = sat_contact(a, b);
    const Contact g = sat_contact_coherent(a, b, opt, st);
    if (!plain.colliding) continue;
    ASSERT_TRUE(g.colliding);
    if (prev_plain.dot(plain.normal) < 0) ++plain_flips;
    if (prev_guard.dot(g.normal) < 0) ++guarded_flips;
    prev_plain = plain.normal;
    prev_guard = g.normal;
    EXPECT_NEAR((g.normal - Vector3d::UnitZ()).norm(), 0.0, 1e-12) << "z = " << z;
    EXPECT_NEAR(g.depth, 0.06 - z, 1e-9) << "z = " << z;  // r_a + r_b - t.z with r_a + r_b = 0.06
  }
  EXPECT_EQ(plain_flips, 1);
  EXPECT_EQ(guarded_flips, 0);
}

TEST(ContactCoherence, DefaultOptionsEqualPaperForce) {
  const BoneModel m = BoneModel::default_femur();
  BoneContactData d1(m), d2(m);
  ContactCoherenceState st(m);
  const Pose X{Vector3d(0.003, -0.002, 0.244), Matrix3d(Eigen::AngleAxisd(0.05, Vector3d(1, 2, 3).normalized()))};
  const Twist V{Vector3d(0.01, -0.02, -0.03), Vector3d(0.1, 0.0, 0.2)};
  compute_bone_contact(m, PenaltyParameters{}, X, V, d1);
  compute_bone_contact(m, PenaltyParameters{}, ContactQualityOptions{}, X, V, d2, st);
  ASSERT_GT(d1.contact_count, 0u);
  EXPECT_EQ(d1.contact_count, d2.contact_count);
  EXPECT_EQ((d1.wrench_F.force - d2.wrench_F.force).norm(), 0.0);
  EXPECT_EQ((d1.wrench_F.torque - d2.wrench_F.torque).norm(), 0.0);
}

// One pair: the shafts end to end, the distal fragment pushed down by d. HC: |F| = k d^p + lambda d^p d_dot.
TEST(ContactCoherence, HuntCrossleyEqualsClosedForm) {
  const BoneModel m{{box(Vector3d(0, 0, 0), Vector3d(0.014, 0.014, 0.1))},
                    {box(Vector3d(0, 0, 0), Vector3d(0.014, 0.014, 0.075))}};
  BoneContactData data(m);
  ContactCoherenceState st(m);
  ContactQualityOptions opt;
  opt.hunt_crossley = true;
  opt.hunt_crossley_damping = 2.0e4;
  opt.hunt_crossley_exponent = 1.5;
  PenaltyParameters pp;
  pp.stiffness = 3.0e4;
  const double depth = 0.002, vz = -0.05;  // moving down: d_dot = +0.05 m/s
  const Pose X{Vector3d(0, 0, 0.175 - depth), Matrix3d::Identity()};
  compute_bone_contact(m, pp, opt, X, Twist{Vector3d(0, 0, vz), Vector3d::Zero()}, data, st);
  ASSERT_EQ(data.contact_count, 1u);
  const double dp = std::pow(depth, 1.5);
  const double expected = pp.stiffness * dp + opt.hunt_crossley_damping * dp * (-vz);
  EXPECT_NEAR(data.wrench_F.force.z(), expected, 1e-12 * expected);
  EXPECT_NEAR(data.wrench_F.force.head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(data.spring_F.force.z(), pp.stiffness * dp, 1e-12);
  // Pulling out fast: lambda would be negative -> clamped at zero (never pulls).
  compute_bone_contact(m, pp, opt, X, Twist{Vector3d(0, 0, 10.0), Vector3d::Zero()}, data, st);
  EXPECT_EQ(data.wrench_F.force.norm(), 0.0);
  EXPECT_THROW(
      {
        ContactQualityOptions o;
        o.hunt_crossley_exponent = 3;
        o.validate();
      },
      InvalidArgument);
}

}  // namespace
