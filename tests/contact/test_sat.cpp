// SAT contact: closed-form cases, symmetry, invariance, bad input, the header's hygiene and the portable
// path of scalar types other than double.
//
// sat.hpp comes first: it must compile on its own, and what it leaves behind is checked right after it.
#include "robossis/contact/sat.hpp"

// None of the cores' macros may reach an includer.
#if defined(ROBOSSIS_SAT_INLINE) || defined(ROBOSSIS_SAT_COLD) || defined(ROBOSSIS_SAT_SSE2) ||    \
    defined(ROBOSSIS_SAT_AVX2) || defined(ROBOSSIS_SAT_AVX512) || defined(ROBOSSIS_SAT_SIMD_FN) || \
    defined(ROBOSSIS_SAT_SIMD_NS) || defined(ROBOSSIS_SAT_SIMD_TARGET) || defined(ROBOSSIS_AVX2_FN)
constexpr bool kSatMacroLeaked = true;
#else
constexpr bool kSatMacroLeaked = false;
#endif
// At default flags Eigen includes only the SSE headers; <immintrin.h> would come from the SIMD cores.
#if !defined(__AVX__) && (defined(_IMMINTRIN_H_INCLUDED) || defined(__IMMINTRIN_H))
constexpr bool kSatWideIntrinsicsReachable = true;
#else
constexpr bool kSatWideIntrinsicsReachable = false;
#endif

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "support/box_families.hpp"
#include "support/eigen_matchers.hpp"
#include "support/random.hpp"

namespace {
using robossis::Contact;
using robossis::Matrix3d;
using robossis::Obb;
using robossis::SatAxisKind;
using robossis::Vector3d;
using robossis::test::Family;

const Matrix3d I = Matrix3d::Identity();

Matrix3d rot_z(double angle) { return Eigen::AngleAxisd(angle, Vector3d::UnitZ()).toRotationMatrix(); }

// Brute-force separating-axis reference written here, sharing nothing with the library's SAT core: the 15
// candidate axes (a's faces, b's faces, a_i x b_j at 6 + 3 i + j) are built from the box rotations, both
// boxes' eight corners are projected on each, and the overlap is that of the two projected intervals,
// min(max_a - min_b, max_b - min_a). Edge pairs closer to parallel than the library's documented threshold
// are skipped (+infinity), as the library does. `sine[k]` is |a_i x b_j| for the edge axes (1 for faces):
// a nearly parallel pair has a poorly conditioned axis, so comparisons on it get a wider tolerance.
struct ReferenceSat {
  double overlap[15];
  double sine[15];
  Vector3d axis[15];
  double min_overlap = std::numeric_limits<double>::infinity();
  int unique_min = -1;  // the minimising axis when no other axis is within `tie` of it, else -1
};

ReferenceSat reference_sat(const Obb& a, const Obb& b, double tie) {
  Vector3d ca[8], cb[8];
  for (int k = 0; k < 8; ++k) {
    const Vector3d sa((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
    ca[k] = a.center + a.rotation * sa.cwiseProduct(a.half_extents);
    cb[k] = b.center + b.rotation * sa.cwiseProduct(b.half_extents);
  }
  ReferenceSat r;
  for (int k = 0; k < 15; ++k) {
    Vector3d L;
    r.sine[k] = 1.0;
    if (k < 3) {
      L = a.rotation.col(k);
    } else if (k < 6) {
      L = b.rotation.col(k - 3);
    } else {
      L = a.rotation.col((k - 6) / 3).cross(b.rotation.col((k - 6) % 3));
      r.sine[k] = L.norm();
      if (r.sine[k] < robossis::kParallelEdgeEpsilon) {
        r.overlap[k] = std::numeric_limits<double>::infinity();
        r.axis[k].setZero();
        continue;
      }
      L /= r.sine[k];
    }
    double lo_a = std::numeric_limits<double>::infinity(), hi_a = -lo_a, lo_b = lo_a, hi_b = -lo_a;
    for (int c = 0; c < 8; ++c) {
      lo_a = std::min(lo_a, ca[c].dot(L));
      hi_a = std::max(hi_a, ca[c].dot(L));
      lo_b = std::min(lo_b, cb[c].dot(L));
      hi_b = std::max(hi_b, cb[c].dot(L));
    }
    r.overlap[k] = std::min(hi_a - lo_b, hi_b - lo_a);
    r.axis[k] = L;
  }
  for (int k = 0; k < 15; ++k) {
    if (r.overlap[k] < r.min_overlap) {
      r.min_overlap = r.overlap[k];
      r.unique_min = k;
    }
  }
  for (int k = 0; k < 15; ++k)
    if (k != r.unique_min && r.overlap[k] <= r.min_overlap + tie) r.unique_min = -1;
  return r;
}

TEST(SatClosedForm, AlignedFaceFaceDepthIsTheIntervalOverlap) {
  // Cube of side 2 at the origin, box of side 2 at x = 1.5: overlap 0.5 along x.
  const Obb a{Vector3d::Zero(), I, Vector3d(1, 1, 1)};
  const Obb b{Vector3d(1.5, 0, 0), I, Vector3d(1, 1, 1)};
  const Contact c = robossis::sat_contact(a, b);
  ASSERT_TRUE(c.colliding);
  EXPECT_DOUBLE_EQ(c.depth, 0.5);
  EXPECT_EIGEN_NEAR(c.normal, Vector3d(1, 0, 0), 0.0);
  EXPECT_EQ(c.axis, 0);
  EXPECT_EQ(c.axis_kind(), SatAxisKind::kFaceA);
  // Full face overlap: the contact point is the patch centre on the midplane x = 0.75.
  EXPECT_EIGEN_NEAR(c.point, Vector3d(0.75, 0, 0), 1e-15);

  const Obb below{Vector3d(0, 0, -1.8), I, Vector3d(1, 1, 1)};
  const Contact d = robossis::sat_contact(a, below);
  EXPECT_NEAR(d.depth, 0.2, 1e-15);
  EXPECT_EIGEN_NEAR(d.normal, Vector3d(0, 0, -1), 0.0);
}

TEST(SatClosedForm, PartialFacePatchCentre) {
  // b is offset in y and z so the patch is [0.5, 1] x [0.25, 1] on a's +x face.
  const Obb a{Vector3d::Zero(), I, Vector3d(1, 1, 1)};
  const Obb b{Vector3d(1.9, 1.5, 1.25), I, Vector3d(1, 1, 1)};
  const Contact c = robossis::sat_contact(a, b);
  ASSERT_TRUE(c.colliding);
  EXPECT_NEAR(c.depth, 0.1, 1e-15);
  EXPECT_EQ(c.axis, 0);
  EXPECT_EIGEN_NEAR(c.point, Vector3d(0.95, 0.75, 0.625), 1e-15);
}

TEST(SatClosedForm, RotatedBoxCornerIntoFace) {
  // Box of side 1 rotated 45 deg about z at x = 1.6: its corner reaches 1.6 - sqrt(2)/2.
  const Obb a{Vector3d::Zero(), I, Vector3d(1, 1, 1)};
  const Obb b{Vector3d(1.6, 0, 0), rot_z(M_PI / 4), Vector3d(0.5, 0.5, 0.5)};
  const Contact c = robossis::sat_contact(a, b);
  ASSERT_TRUE(c.colliding);
  EXPECT_NEAR(c.depth, 1.0 + std::sqrt(2.0) / 2.0 - 1.6, 1e-15);
  EXPECT_EIGEN_NEAR(c.normal, Vector3d(1, 0, 0), 1e-15);
  // The corner edge (parallel to z, at y = 0) is what penetrates: point at x = 1 - depth/2, y = 0.
  EXPECT_EIGEN_NEAR(c.point, Vector3d(1.0 - c.depth / 2, 0, 0), 1e-12);
}

TEST(SatClosedForm, EdgeEdgeCrossedBars) {
  // Two long bars crossing like an X seen from above, each rotated 45 deg about its length so an edge
  // points at the other: the minimum overlap is on the edge-edge axis z.
  const double h = 0.1;
  const Matrix3d Ra = Eigen::AngleAxisd(M_PI / 4, Vector3d::UnitX()).toRotationMatrix();  // bar along x
  const Matrix3d Rb = rot_z(M_PI / 2) * Eigen::AngleAxisd(M_PI / 4, Vector3d::UnitX()).toRotationMatrix();  // along y
  const double reach = h * std::sqrt(2.0);  // edge distance from the bar axis
  const double gap = -0.01;                 // penetration 0.01
  const Obb a{Vector3d::Zero(), Ra, Vector3d(1, h, h)};
  const Obb b{Vector3d(0, 0, 2 * reach + gap), Rb, Vector3d(1, h, h)};
  const Contact c = robossis::sat_contact(a, b);
  ASSERT_TRUE(c.colliding);
  EXPECT_EQ(c.axis_kind(), SatAxisKind::kEdge);
  EXPECT_NEAR(c.depth, 0.01, 1e-15);
  EXPECT_EIGEN_NEAR(c.normal, Vector3d(0, 0, 1), 1e-15);
  EXPECT_EIGEN_NEAR(c.point, Vector3d(0, 0, reach - 0.005), 1e-15);
}

TEST(SatClosedForm, TouchingCollidesWithZeroDepthAndSeparatedDoesNot) {
  const Obb a{Vector3d::Zero(), I, Vector3d(0.5, 0.5, 0.5)};
  Obb b{Vector3d(1.0, 0.2, 0), I, Vector3d(0.5, 0.5, 0.5)};
  const Contact touching = robossis::sat_contact(a, b);
  EXPECT_TRUE(touching.colliding);
  EXPECT_EQ(touching.depth, 0.0);
  EXPECT_TRUE(robossis::sat_overlap(a, b));

  b.center.x() = 1.0 + 1e-12;
  const Contact apart = robossis::sat_contact(a, b);
  EXPECT_FALSE(apart.colliding);
  EXPECT_FALSE(robossis::sat_overlap(a, b));
  EXPECT_EQ(apart.depth, 0.0);
  EXPECT_EIGEN_NEAR(apart.normal, Vector3d::Zero(), 0.0);
  EXPECT_EQ(apart.axis, 0);
  EXPECT_NEAR(apart.separation, 1e-12, 1e-16);

  b.center = Vector3d(3, 0, 0);
  EXPECT_NEAR(robossis::sat_contact(a, b).separation, 2.0, 1e-15);
}

TEST(SatClosedForm, ConcentricBoxesPickTheSmallestSlab) {
  const Obb a{Vector3d::Zero(), I, Vector3d(1, 2, 3)};
  const Obb b{Vector3d::Zero(), I, Vector3d(0.5, 0.5, 0.5)};
  const Contact c = robossis::sat_contact(a, b);
  ASSERT_TRUE(c.colliding);
  EXPECT_DOUBLE_EQ(c.depth, 1.5);                       // along a's x: 1 + 0.5
  EXPECT_EIGEN_NEAR(c.normal, Vector3d(1, 0, 0), 0.0);  // zero projection: +axis
}

TEST(SatProperties, SwapGivesSameDepthAndOppositeNormal) {
  for (Family f : {Family::kGeneral, Family::kShallow, Family::kAligned}) {
    const auto pairs = robossis::test::make_pairs(f, 3000, 11);
    for (const auto& p : pairs) {
      const Contact ab = robossis::sat_contact(p.a, p.b), ba = robossis::sat_contact(p.b, p.a);
      ASSERT_EQ(ab.colliding, ba.colliding);
      const double tol = 1e-12 * p.scale();
      EXPECT_NEAR(ab.depth, ba.depth, tol) << family_name(f);
      // Equal overlaps on two axes (a tie) may resolve to different axes after the swap; the normal
      // only has to match when the winner is unique.
      if (reference_sat(p.a, p.b, tol).unique_min >= 0) {
        EXPECT_LE((ab.normal + ba.normal).norm(), 1e-12) << family_name(f);
        EXPECT_LE((ab.point - ba.point).norm(), 1e-9 * p.scale()) << family_name(f);
      }
    }
  }
}

TEST(SatProperties, InvariantUnderACommonRigidMotion) {
  robossis::test::Rng rng(12);
  const auto pairs = robossis::test::make_pairs(Family::kShallow, 3000, 13);
  for (const auto& p : pairs) {
    const robossis::Pose X{robossis::test::uniform_vector(rng, -5, 5), robossis::test::uniform_rotation(rng)};
    const Contact c0 = robossis::sat_contact(p.a, p.b);
    const Contact c1 = robossis::sat_contact(p.a.transformed(X), p.b.transformed(X));
    ASSERT_TRUE(c0.colliding && c1.colliding);
    const double tol = 1e-11 * (p.scale() + 5);
    EXPECT_NEAR(c0.depth, c1.depth, tol);
    EXPECT_LE((X.rotation * c0.normal - c1.normal).norm(), 1e-9);
    EXPECT_LE((X.transform_point(c0.point) - c1.point).norm(), 1e-9 * p.scale());
  }
}

TEST(SatProperties, NormalPointsFromAToBAndIsUnit) {
  const auto pairs = robossis::test::make_pairs(Family::kGeneral, 5000, 14);
  for (const auto& p : pairs) {
    const Contact c = robossis::sat_contact(p.a, p.b);
    ASSERT_TRUE(c.colliding);
    EXPECT_NEAR(c.normal.norm(), 1.0, 1e-14);
    EXPECT_GE(c.normal.dot(p.b.center - p.a.center), -1e-12);
    EXPECT_GE(c.depth, 0.0);
  }
}

TEST(SatProperties, DepthIsTheSmallestTranslationThatSeparates) {
  // Moving b by (depth + margin) * normal separates the pair; by (depth - margin) it still overlaps.
  const auto pairs = robossis::test::make_pairs(Family::kShallow, 5000, 15);
  for (const auto& p : pairs) {
    const Contact c = robossis::sat_contact(p.a, p.b);
    const double margin = 1e-9 * p.scale();
    Obb moved = p.b;
    moved.center += (c.depth + margin) * c.normal;
    EXPECT_FALSE(robossis::sat_overlap(p.a, moved));
    moved.center = p.b.center + std::max(0.0, c.depth - margin) * c.normal;
    EXPECT_TRUE(robossis::sat_overlap(p.a, moved));
  }
}

TEST(SatProperties, ShallowContactPointLiesInTheContactRegion) {
  // The point is an estimate (see face_point): always inside the box that owns the winning face (or, for
  // edge-edge, near both edges), and inside both boxes except when an incident corner that hangs past the
  // reference face's rim is pulled back onto it. Measured: that happens for < 0.5% of shallow pairs.
  const auto pairs = robossis::test::make_pairs(Family::kShallow, 5000, 16);
  int outside_b = 0;
  for (const auto& p : pairs) {
    const Contact c = robossis::sat_contact(p.a, p.b);
    const double tol = c.depth + 1e-9 * p.scale();
    const bool in_a = p.a.contains(c.point, tol), in_b = p.b.contains(c.point, tol);
    if (c.axis_kind() == SatAxisKind::kFaceA) {
      EXPECT_TRUE(in_a);
    }
    if (c.axis_kind() == SatAxisKind::kFaceB) {
      EXPECT_TRUE(in_b);
    }
    if (c.axis_kind() == SatAxisKind::kEdge) {
      // Within kEdgePointBlend of the best face the point blends toward that face's point (inside its box).
      const ReferenceSat ref = reference_sat(p.a, p.b, 0.0);
      const double* o = ref.overlap;
      const int f = static_cast<int>(std::min_element(o, o + 6) - o);
      if (o[f] >= (1.0 + robossis::kEdgePointBlend) * c.depth) {
        EXPECT_TRUE(in_a && in_b);
      } else {
        EXPECT_TRUE(f < 3 ? in_a : in_b);
      }
    }
    outside_b += !(in_a && in_b);
  }
  EXPECT_LT(outside_b, 25) << "of " << pairs.size();
}

TEST(SatProperties, ContactAgreesWithABruteForceAxisSearch) {
  int compared = 0, separated = 0, winners = 0;
  for (Family f : {Family::kMixed, Family::kTouching, Family::kParallelEdges, Family::kGeneral}) {
    const auto pairs = robossis::test::make_pairs(f, 5000, 17);
    for (const auto& p : pairs) {
      const double tol = 1e-12 * p.scale();
      const ReferenceSat ref = reference_sat(p.a, p.b, 1e3 * tol);
      const Contact c = robossis::sat_contact(p.a, p.b);
      EXPECT_EQ(robossis::sat_overlap(p.a, p.b), c.colliding);
      ASSERT_GE(c.axis, 0);
      ASSERT_LT(c.axis, 15);
      if (std::abs(ref.min_overlap) <= tol) continue;  // touching within rounding: either answer is right
      ++compared;
      EXPECT_EQ(c.colliding, ref.min_overlap >= 0.0) << family_name(f) << " min overlap " << ref.min_overlap;
      const double axis_tol = tol / std::min(1.0, 1e3 * ref.sine[c.axis]);
      if (c.colliding) {
        EXPECT_NEAR(c.depth, ref.min_overlap, tol) << family_name(f);
        EXPECT_NEAR(ref.overlap[c.axis], ref.min_overlap, axis_tol) << family_name(f) << " axis " << c.axis;
      } else {
        ++separated;
        // The reported separating axis really separates, by the reported gap.
        EXPECT_NEAR(c.separation, -ref.overlap[c.axis], axis_tol) << family_name(f) << " axis " << c.axis;
        EXPECT_GT(c.separation, 0.0);
      }
      if (c.colliding && ref.unique_min >= 0) {
        // A unique winner: same axis, and the normal is that axis oriented from a's centre toward b's.
        ++winners;
        EXPECT_EQ(c.axis, ref.unique_min) << family_name(f);
        const Vector3d L = ref.axis[ref.unique_min];
        const double d = L.dot(p.b.center - p.a.center);
        if (std::abs(d) > tol) {
          EXPECT_LE((c.normal - (d > 0 ? L : Vector3d(-L))).norm(), 1e-9) << family_name(f);
        }
      }
    }
  }
  EXPECT_GT(compared, 15000);
  EXPECT_GT(separated, 100);
  EXPECT_GT(winners, 5000);
}

TEST(SatProperties, AxisOverlapsAgreeWithABruteForceProjection) {
  // The diagnostic entry point, axis by axis, against the corner projections of the reference.
  for (Family f : {Family::kMixed, Family::kParallelEdges, Family::kAligned}) {
    const auto pairs = robossis::test::make_pairs(f, 2000, 23);
    for (const auto& p : pairs) {
      const ReferenceSat ref = reference_sat(p.a, p.b, 0.0);
      double o[15];
      robossis::sat_axis_overlaps(p.a, p.b, o);
      for (int k = 0; k < 15; ++k) {
        if (std::isinf(ref.overlap[k])) {
          EXPECT_TRUE(std::isinf(o[k]) && o[k] > 0) << family_name(f) << " axis " << k;
        } else {
          EXPECT_NEAR(o[k], ref.overlap[k], 1e-12 * p.scale() / std::min(1.0, 1e3 * ref.sine[k]))
              << family_name(f) << " axis " << k;
        }
      }
    }
  }
}

TEST(SatProperties, ExactlyParallelEdgesSkipTheirAxisAndStayFinite) {
  const auto pairs = robossis::test::make_pairs(Family::kParallelEdges, 5000, 18);
  for (const auto& p : pairs) {
    const Contact c = robossis::sat_contact(p.a, p.b);
    ASSERT_TRUE(c.colliding);
    EXPECT_TRUE(std::isfinite(c.depth));
    EXPECT_TRUE(c.normal.allFinite());
    EXPECT_TRUE(c.point.allFinite());
    EXPECT_NEAR(c.normal.norm(), 1.0, 1e-12);
  }
}

TEST(SatInput, NonFiniteInputIsAStatusNotANaN) {
  const Obb good{Vector3d::Zero(), I, Vector3d(1, 1, 1)};
  const double bad_values[] = {std::nan(""), std::numeric_limits<double>::infinity()};
  for (double bad : bad_values) {
    for (int field = 0; field < 3; ++field) {
      Obb b = good;
      if (field == 0) b.center.y() = bad;
      if (field == 1) b.rotation(1, 2) = bad;
      if (field == 2) b.half_extents.z() = bad;
      for (const Contact& c : {robossis::sat_contact(good, b), robossis::sat_contact(b, good)}) {
        EXPECT_EQ(c.status, robossis::ContactStatus::kNonFiniteInput);
        EXPECT_FALSE(c.colliding);
        EXPECT_EQ(c.depth, 0.0);
        EXPECT_TRUE(c.normal.allFinite());
      }
      EXPECT_FALSE(robossis::sat_overlap(good, b));
    }
  }
}

TEST(SatInput, OverflowFromJunkMatricesIsAStatusNotANaN) {
  // Found by fuzz_sat: a finite matrix that is not a rotation, with huge entries, overflows inside the
  // edge-axis arithmetic. The precondition (rotations) is broken, but the result must still be NaN-free.
  Obb a{Vector3d::Zero(), I, Vector3d(1e-300, 1e-300, 1e-300)};
  a.rotation << 0, 0, -1.2e216, -3e-31, 0, -9e61, 0, 4e-62, 0;
  const Obb b{Vector3d::Zero(), I, Vector3d(1e-300, 1e-300, 1e-300)};
  const Contact c = robossis::sat_contact(a, b);
  EXPECT_TRUE(std::isfinite(c.depth));
  EXPECT_TRUE(c.normal.allFinite());
  EXPECT_TRUE(c.point.allFinite());
  if (c.status != robossis::ContactStatus::kOk) {
    EXPECT_FALSE(c.colliding);
    EXPECT_EQ(c.depth, 0.0);
  }
}

TEST(ObbChecked, RejectsEachBadValueWithItsName) {
  const auto expect_message = [](auto&& make, const std::string& fragment) {
    try {
      make();
      ADD_FAILURE() << "expected InvalidArgument containing '" << fragment << "'";
    } catch (const robossis::InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  const Vector3d c(0, 0, 0), e(0.1, 0.2, 0.3);
  EXPECT_NO_THROW((void)Obb::checked(c, I, e));
  expect_message([&] { (void)Obb::checked(Vector3d(NAN, 0, 0), I, e, "distal box 1"); }, "distal box 1.center");
  expect_message([&] { (void)Obb::checked(c, I, Vector3d(0.1, 0, 0.3)); }, "obb.half_extents = [0.1   0 0.3]");
  expect_message([&] { (void)Obb::checked(c, I, Vector3d(0.1, -0.2, 0.3)); }, "expected three finite values > 0");
  expect_message([&] { (void)Obb::checked(c, I, Vector3d(0.1, INFINITY, 0.3)); }, "obb.half_extents");
  Matrix3d reflect = I;
  reflect(1, 1) = -1;
  expect_message([&] { (void)Obb::checked(c, reflect, e); }, "obb.rotation");
  expect_message([&] { (void)Obb::checked(c, Matrix3d(1.01 * I), e); }, "not a rotation");
}
TEST(SatHeader, LeavesNoMacrosOrWideIntrinsicsBehind) {
  EXPECT_FALSE(kSatMacroLeaked);
  EXPECT_FALSE(kSatWideIntrinsicsReachable);
}

// Scalar types other than double run the portable core from the headers (double runs the compiled paths).
TEST(SatFloat, PortablePathGivesTheClosedFormResults) {
  using Obbf = robossis::ObbT<float>;
  using Vector3f = robossis::Vector3<float>;
  const robossis::Matrix3<float> If = robossis::Matrix3<float>::Identity();
  const Obbf a{Vector3f::Zero(), If, Vector3f(1, 1, 1)};
  const Obbf b{Vector3f(1.5f, 0, 0), If, Vector3f(1, 1, 1)};
  const robossis::ContactT<float> c = robossis::sat_contact(a, b);
  ASSERT_TRUE(c.colliding);
  EXPECT_EQ(c.status, robossis::ContactStatus::kOk);
  EXPECT_FLOAT_EQ(c.depth, 0.5f);
  EXPECT_EQ(c.axis, 0);
  EXPECT_TRUE(c.normal.isApprox(Vector3f(1, 0, 0)));
  EXPECT_TRUE(c.point.isApprox(Vector3f(0.75f, 0, 0)));
  EXPECT_TRUE(robossis::sat_overlap(a, b));
  float o[robossis::kSatAxisCount];
  robossis::sat_axis_overlaps(a, b, o);
  EXPECT_FLOAT_EQ(o[0], 0.5f);

  const Obbf apart{Vector3f(0, 2.25f, 0), If, Vector3f(1, 1, 1)};
  const robossis::ContactT<float> d = robossis::sat_contact(a, apart);
  EXPECT_FALSE(d.colliding);
  EXPECT_EQ(d.axis, 1);
  EXPECT_FLOAT_EQ(d.separation, 0.25f);
  EXPECT_FALSE(robossis::sat_overlap(a, apart));

  Obbf bad = b;
  bad.center.x() = std::numeric_limits<float>::quiet_NaN();
  const robossis::ContactT<float> e = robossis::sat_contact(a, bad);
  EXPECT_FALSE(e.colliding);
  EXPECT_EQ(e.status, robossis::ContactStatus::kNonFiniteInput);
  EXPECT_FALSE(robossis::sat_overlap(a, bad));
}

TEST(SatFloat, AgreesWithDoubleWhereThePairIsClearlyDecided) {
  int compared = 0;
  for (const auto& p : robossis::test::make_pairs(Family::kGeneral, 500, 23)) {
    const robossis::ObbT<float> a{p.a.center.cast<float>(), p.a.rotation.cast<float>(), p.a.half_extents.cast<float>()};
    const robossis::ObbT<float> b{p.b.center.cast<float>(), p.b.rotation.cast<float>(), p.b.half_extents.cast<float>()};
    const Contact ref = robossis::sat_contact(p.a, p.b);
    const robossis::ContactT<float> c = robossis::sat_contact(a, b);
    const double scale = (p.a.half_extents + p.b.half_extents).sum();
    if (!ref.colliding || ref.depth < 1e-3 * scale) continue;
    ++compared;
    ASSERT_TRUE(c.colliding);
    EXPECT_NEAR(c.depth, ref.depth, 1e-4 * scale);
    EXPECT_TRUE(c.point.allFinite());
    EXPECT_NEAR(c.normal.cast<double>().norm(), 1.0, 1e-5);
  }
  EXPECT_GT(compared, 100);
}

}  // namespace
