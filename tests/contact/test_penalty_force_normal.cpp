// Which face normal the bone contact reports (paper Fig. 6 and Algorithm 2), with the default femur's
// shaft boxes pressed end to end. Algorithm 2 lists the proximal box's face axes first (AXIS = [R_P, R_D,
// edges]), replaces the candidate only on a strictly smaller overlap (line 19, OL < SmallestOverlap) and
// orients the axis from the proximal centre toward the distal one (lines 21-24). So:
// - aligned (Fig. 6A), or rotated about the femur axis only: the two end faces tie; the proximal face's
//   axis wins, and its normal is also the distal end face's normal;
// - distal fragment tilted about its ring centre, centred on the shaft (the Fig. 6B setting): the distal
//   end face's lowest edge dips into the proximal end face; the proximal face's overlap is the smaller one,
//   so the normal is the proximal face's (+z), theta away from the distal face normal;
// - tilted and shifted sideways until a proximal edge dips into the distal end face: the distal face wins
//   and the force is normal to the distal face, as Fig. 6B shows.
// The expected overlaps are the closed forms of eq. 3-5 for these two boxes. Also: eq. 5 as printed equals
// the code's E_a + E_b - |t| exactly when neither projected interval contains the other, and the loop's
// default axis coherence can keep the proximal axis after the distal face has become the minimum.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "robossis/contact/bone_model.hpp"
#include "robossis/contact/contact_coherence.hpp"
#include "robossis/contact/penalty_force.hpp"
#include "robossis/contact/sat.hpp"

namespace {

using namespace robossis;

// Default femur (BoneModel::default_femur): proximal shaft centre (0, 0, 0.05) m, half extents
// (14, 14, 100) mm in {F}; distal shaft centre (0, 0, -0.02) m in {M}, half extents (14, 14, 75) mm.
constexpr double kW = 0.014, kHa = 0.100, kHb = 0.075, kCa = 0.050, kCb = -0.020;

struct ShaftCase {
  Pose X_FM;
  double o_proximal_z = 0.0;  // overlap on the proximal end face's axis (SAT axis 2)
  double o_distal_z = 0.0;    // overlap on the distal end face's axis (SAT axis 5)
  Vector3d distal_z = Vector3d::UnitZ();
};

// Ring pose with R = Rx(theta), shifted by dy along y of {F}, at the height that makes the overlap on the
// proximal end face's axis `depth`. Closed forms of eq. 3-5 on the two end-face axes:
//   L = z:   E_a = h_a,                   E_b = h_b cos + w |sin|,  t = (c_b - c_a) . z
//   L = z_b: E_a = h_a cos + w |sin|,     E_b = h_b,                t = (c_b - c_a) . z_b
ShaftCase shaft_case(double theta, double dy, double depth) {
  const double c = std::cos(theta), s = std::sin(theta);
  ShaftCase k;
  k.X_FM.rotation = Eigen::AngleAxisd(theta, Vector3d::UnitX()).toRotationMatrix();
  k.distal_z = Vector3d(0.0, -s, c);
  const Vector3d offset(0.0, -kCb * s, kCb * c);  // R (0, 0, c_b)
  const double Eb_z = kHb * c + kW * std::abs(s);
  const double z = kHa + Eb_z - depth + kCa - offset.z();  // ring height for o_proximal_z = depth
  k.X_FM.position = Vector3d(0.0, dy, z);
  const Vector3d t = k.X_FM.position + offset - Vector3d(0.0, 0.0, kCa);
  k.o_proximal_z = kHa + Eb_z - std::abs(t.z());
  k.o_distal_z = kHa * c + kW * std::abs(s) + kHb - std::abs(t.dot(k.distal_z));
  return k;
}

BoneContactData contact_at(const BoneModel& bones, const Pose& X_FM) {
  BoneContactData data(bones);
  EXPECT_EQ(compute_bone_contact(bones, PenaltyParameters{}, X_FM, Twist{}, data), BoneContactStatus::kOk);
  return data;
}

const double kDeg = EIGEN_PI / 180.0;

TEST(ContactNormal, AlignedEndFacesTieAndTheProximalAxisWins) {
  const BoneModel bones = BoneModel::default_femur();
  const ShaftCase k = shaft_case(0.0, 0.0, 0.001);
  ASSERT_NEAR(k.X_FM.position.z(), 0.250 - 0.005 - 0.001, 1e-15);  // 5 mm gap at home, 1 mm past it
  ASSERT_EQ(k.o_proximal_z, k.o_distal_z);
  const BoneContactData d = contact_at(bones, k.X_FM);
  ASSERT_EQ(d.contact_count, 1u);
  const Contact& c = d.pairs[0].contact;  // proximal shaft x distal shaft
  ASSERT_TRUE(c.colliding);
  EXPECT_EQ(c.axis, 2);  // the tie goes to the proximal face (listed first, replaced only on <)
  EXPECT_NEAR(c.depth, 0.001, 1e-12);
  EXPECT_LT((c.normal - Vector3d::UnitZ()).norm(), 1e-15);
  // Also normal to the distal end face (outward normal -z_b: the force pushes the fragment back along z_b).
  EXPECT_LT((c.normal - k.X_FM.rotation.col(2)).norm(), 1e-15);
  EXPECT_LT((d.spring_F.force - Vector3d(0.0, 0.0, 1000.0 * 0.001)).norm(), 1e-9);  // eq. 6: k d n
}

TEST(ContactNormal, RotatedAboutTheFemurAxisTheEndFacesStayParallel) {
  // A rotation about the femur axis (the demo's malrotation) keeps both end faces normal to z: they tie
  // (and the edge axes x_P x x_D, ..., parallel to z, tie with them too); the proximal face's axis wins and
  // the force is normal to both faces.
  const BoneModel bones = BoneModel::default_femur();
  for (double deg : {-8.0, 5.0, 30.0}) {
    Pose X{Vector3d(0.0, 0.0, 0.250 - 0.005 - 0.001),
           Eigen::AngleAxisd(deg * kDeg, Vector3d::UnitZ()).toRotationMatrix()};
    const BoneContactData d = contact_at(bones, X);
    ASSERT_EQ(d.contact_count, 1u) << deg;
    const Contact& c = d.pairs[0].contact;
    EXPECT_EQ(c.axis, 2) << deg;
    EXPECT_NEAR(c.depth, 0.001, 1e-12) << deg;
    EXPECT_LT((c.normal - Vector3d::UnitZ()).norm(), 1e-15) << deg;
    EXPECT_LT((c.normal - X.rotation.col(2)).norm(), 1e-15) << deg;
  }
}

TEST(ContactNormal, TiltedCentredDistalFragmentGetsTheProximalFaceNormal) {
  const BoneModel bones = BoneModel::default_femur();
  for (double deg : {2.0, 5.0, 8.0, 10.0, -7.0}) {
    const ShaftCase k = shaft_case(deg * kDeg, 0.0, 0.001);
    // On the centred shaft o_D - o_P = (1 - cos theta)(h_b - h_a + t_z) + 0.02 m sin^2 theta > 0 (t_z ~ h_a + h_b;
    // the tilt about the ring centre also moves the distal centre by 20 mm sin theta): the proximal face wins.
    ASSERT_GT(k.o_distal_z, k.o_proximal_z) << deg;
    const BoneContactData d = contact_at(bones, k.X_FM);
    ASSERT_EQ(d.contact_count, 1u) << deg;
    const Contact& c = d.pairs[0].contact;
    EXPECT_EQ(c.axis, 2) << deg;
    EXPECT_NEAR(c.depth, k.o_proximal_z, 1e-12) << deg;  // no other axis is smaller
    EXPECT_LT((c.normal - Vector3d::UnitZ()).norm(), 1e-15) << deg;
    // The force is theta away from the distal end face's normal, not along it.
    EXPECT_NEAR(std::acos(std::min(1.0, c.normal.dot(k.distal_z))), std::abs(deg) * kDeg, 1e-9) << deg;
    EXPECT_LT((d.spring_F.force - 1000.0 * k.o_proximal_z * Vector3d::UnitZ()).norm(), 1e-9) << deg;
  }
}

TEST(ContactNormal, TiltedShiftedDistalFragmentGetsTheDistalFaceNormal) {
  // Shifted in -y, the proximal end face's edge at y = -14 mm reaches under the tilted distal end face: the
  // distal face's overlap is the smaller one and the force is normal to the distal face (Fig. 6B).
  // The edge axis x_a x y_b equals z_b here (parallel x edges) and ties with it; the face wins the tie.
  const BoneModel bones = BoneModel::default_femur();
  struct Pt {
    double deg, dy;
  };
  for (const Pt p : {Pt{5.0, -0.015}, Pt{8.0, -0.016}, Pt{10.0, -0.019}}) {
    const ShaftCase k = shaft_case(p.deg * kDeg, p.dy, 0.001);
    ASSERT_LT(k.o_distal_z, k.o_proximal_z) << p.deg;
    ASSERT_GT(k.o_distal_z, 0.0) << p.deg;
    const BoneContactData d = contact_at(bones, k.X_FM);
    ASSERT_EQ(d.contact_count, 1u) << p.deg;
    const Contact& c = d.pairs[0].contact;
    EXPECT_EQ(c.axis, 5) << p.deg;
    EXPECT_NEAR(c.depth, k.o_distal_z, 1e-12) << p.deg;
    EXPECT_LT((c.normal - k.distal_z).norm(), 1e-12) << p.deg;  // (0, -sin, cos): proximal -> distal
    EXPECT_LT((d.spring_F.force - 1000.0 * k.o_distal_z * k.distal_z).norm(), 1e-9) << p.deg;
  }
}

TEST(ContactNormal, LoopCoherenceCanKeepTheProximalAxisOfAnEarlierContact) {
  // The loop's default (ContactQualityOptions::coherent()) keeps the previous axis unless the new minimum
  // is below o_prev (1 - 0.05) - 0.1 mm. From the aligned contact (axis 2) to a tilted, shifted pose where
  // the distal face is smaller by less than that margin, plain SAT switches to the distal face and the
  // coherent contact stays on the proximal one, with depth o_P (its own overlap).
  const BoneModel bones = BoneModel::default_femur();
  const ContactQualityOptions opt = ContactQualityOptions::coherent();
  BoneContactData data(bones);
  ContactCoherenceState state(bones);
  const Twist still{};
  (void)compute_bone_contact(bones, PenaltyParameters{}, opt, shaft_case(0.0, 0.0, 0.001).X_FM, still, data, state);
  ASSERT_EQ(data.pairs[0].contact.axis, 2);
  const ShaftCase k = shaft_case(5.0 * kDeg, -0.009, 0.001);
  ASSERT_LT(k.o_distal_z, k.o_proximal_z);
  ASSERT_GE(k.o_distal_z, k.o_proximal_z * (1.0 - opt.relative_margin) - opt.absolute_margin);
  EXPECT_EQ(contact_at(bones, k.X_FM).pairs[0].contact.axis, 5);  // plain SAT (Algorithm 2)
  (void)compute_bone_contact(bones, PenaltyParameters{}, opt, k.X_FM, still, data, state);
  const Contact& c = data.pairs[0].contact;
  EXPECT_TRUE(state.pairs[0].kept);
  EXPECT_EQ(c.axis, 2);
  EXPECT_NEAR(c.depth, k.o_proximal_z, 1e-12);
  EXPECT_LT((c.normal - Vector3d::UnitZ()).norm(), 1e-15);
  // Deeper into the distal face (beyond the margin) it switches.
  const ShaftCase far = shaft_case(5.0 * kDeg, -0.015, 0.001);
  (void)compute_bone_contact(bones, PenaltyParameters{}, opt, far.X_FM, still, data, state);
  EXPECT_EQ(data.pairs[0].contact.axis, 5);
  EXPECT_NEAR(data.pairs[0].contact.depth, far.o_distal_z, 1e-12);
}

// Eq. 5 as printed: OL = min(max BE_P, max BE_D) - max(min BE_P, min BE_D), with BE = L.C +- E (eq. 4).
double eq5(double pa, double Ea, double pb, double Eb) {
  return std::min(pa + Ea, pb + Eb) - std::max(pa - Ea, pb - Eb);
}

TEST(ContactNormal, Eq5EqualsTheCodesOverlapUnlessOneIntervalContainsTheOther) {
  // Along x: a wide box (E_a = 50 mm) and a narrow one (E_b = 10 mm) whose centres are t apart. The code's
  // overlap is E_a + E_b - |t|; eq. 5 gives min(E_a + E_b - |t|, 2 E_a, 2 E_b), the same iff |t| >= |E_a - E_b|.
  const Obb a{Vector3d::Zero(), Matrix3d::Identity(), Vector3d(0.050, 0.050, 0.050)};
  for (double t : {0.0, 0.020, 0.040, 0.045, 0.055}) {
    const Obb b{Vector3d(t, 0.0, 0.0), Matrix3d::Identity(), Vector3d(0.010, 0.010, 0.010)};
    double o[15];
    sat_axis_overlaps(a, b, o);
    EXPECT_NEAR(o[0], 0.050 + 0.010 - t, 1e-15) << t;
    const double paper = eq5(0.0, 0.050, t, 0.010);
    if (t >= 0.040) {
      EXPECT_NEAR(paper, o[0], 1e-15) << t;
    } else {
      EXPECT_NEAR(paper, 2 * 0.010, 1e-15) << t;  // the narrow interval's length
      EXPECT_GT(o[0], paper) << t;
    }
    EXPECT_EQ(paper < 0, o[0] < 0) << t;  // the separation test is the same either way
  }
}

}  // namespace
