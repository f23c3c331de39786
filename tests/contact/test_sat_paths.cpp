// The three SAT cores (portable scalar, SSE2, AVX2 chosen at run time) must give the same bits on every
// output, so results do not depend on the machine a simulation runs on. Checked on all box families, on
// separated, touching and degenerate (non-finite, overflowing, non-rotation) input.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "robossis/contact/detail/sat_test_hooks.hpp"
#include "robossis/contact/sat.hpp"
#include "robossis/contact/sat_batch.hpp"
#include "support/box_families.hpp"

namespace {
using robossis::Contact;
using robossis::Obb;
using robossis::SatOutput;
using robossis::detail::SatPath;
using robossis::test::Family;

std::uint64_t bits(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

/// Empty when equal bit for bit, else the first differing field.
std::string compare(const Contact& x, const Contact& y) {
  if (x.colliding != y.colliding) return "colliding";
  if (x.axis != y.axis) return "axis " + std::to_string(x.axis) + " vs " + std::to_string(y.axis);
  if (x.status != y.status) return "status";
  if (bits(x.depth) != bits(y.depth)) return "depth";
  if (bits(x.separation) != bits(y.separation)) return "separation";
  for (int m = 0; m < 3; ++m) {
    if (bits(x.normal[m]) != bits(y.normal[m])) return "normal[" + std::to_string(m) + "]";
    if (bits(x.point[m]) != bits(y.point[m])) return "point[" + std::to_string(m) + "]";
  }
  return {};
}

std::vector<SatPath> available_paths() {
  std::vector<SatPath> paths{SatPath::kScalar, SatPath::kSse2};
  for (const SatPath p : {SatPath::kAvx2, SatPath::kAvx512}) {
    if (robossis::detail::sat_path_available(p)) paths.push_back(p);
  }
  return paths;
}

/// Every available path against the scalar one; returns the number of pairs compared.
std::size_t expect_same_bits(const Obb& a, const Obb& b, const std::string& where) {
  for (const SatOutput out : {SatOutput::kWithPoint, SatOutput::kDepthNormal}) {
    const Contact ref = robossis::detail::sat_contact_on(SatPath::kScalar, a, b, out);
    const bool ref_hit = robossis::detail::sat_overlap_on(SatPath::kScalar, a, b);
    EXPECT_EQ(ref_hit, ref.colliding) << where;
    for (const SatPath p : available_paths()) {
      const std::string diff = compare(robossis::detail::sat_contact_on(p, a, b, out), ref);
      EXPECT_TRUE(diff.empty()) << where << ": path " << static_cast<int>(p) << " differs from scalar in " << diff;
      EXPECT_EQ(robossis::detail::sat_overlap_on(p, a, b), ref_hit) << where << ": path " << static_cast<int>(p);
      if (!diff.empty()) return 0;
    }
  }
  // The public entry points run one of the paths.
  EXPECT_TRUE(compare(robossis::sat_contact(a, b), robossis::detail::sat_contact_on(SatPath::kScalar, a, b)).empty())
      << where;
  return 1;
}

TEST(SatPaths, ReportsThePathInUse) {
  const std::string path = robossis::sat_simd_path();
  const bool avx2 = robossis::detail::sat_path_available(SatPath::kAvx2);
  const bool avx512 = robossis::detail::sat_path_available(SatPath::kAvx512);
  EXPECT_TRUE(path == "avx512" || path == "avx2" || path == "sse2" || path == "scalar") << path;
  EXPECT_EQ(path == "avx512", avx512);  // the widest available build is the one in use
  EXPECT_EQ(path == "avx2", avx2 && !avx512);
  EXPECT_TRUE(!avx512 || avx2);  // AVX-512 F implies AVX2
  if (!avx512) GTEST_LOG_(INFO) << "no AVX-512 here: its build is not compared";
  if (!avx2) GTEST_LOG_(INFO) << "no AVX2 here: only scalar vs SSE2";
}

TEST(SatPaths, SameBitsOnEveryFamily) {
  std::size_t compared = 0, colliding = 0, edge_wins = 0;
  for (const Family f : {Family::kGeneral, Family::kShallow, Family::kAligned, Family::kTouching,
                         Family::kParallelEdges, Family::kMixed}) {
    const auto pairs = robossis::test::make_pairs(f, 4000, 1234);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const std::string where = robossis::test::family_name(f) + " pair " + std::to_string(k);
      compared += expect_same_bits(pairs[k].a, pairs[k].b, where);
      compared += expect_same_bits(pairs[k].b, pairs[k].a, where + " (swapped)");
      const Contact c = robossis::sat_contact(pairs[k].a, pairs[k].b);
      colliding += c.colliding;
      edge_wins += c.colliding && c.axis >= 6;
    }
  }
  EXPECT_EQ(compared, 6u * 2u * 4000u);
  // The families exercise both outcomes and both axis kinds (else the comparison proves little).
  EXPECT_GT(colliding, 5000u);
  EXPECT_GT(edge_wins, 100u);
}

TEST(SatPaths, SameBitsOnDegenerateInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::size_t compared = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Obb a, b;
    a.center = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.1;
    b.center = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.1;
    a.rotation =
        Eigen::AngleAxisd(3.0 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    b.rotation =
        Eigen::AngleAxisd(3.0 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    a.half_extents = Eigen::Vector3d(0.06, 0.02, 0.03);
    b.half_extents = Eigen::Vector3d(0.05, 0.04, 0.01);
    // Corrupt one of the 30 values with NaN, +-Inf, a huge or a tiny value, or scale a rotation (not a
    // rotation any more).
    Obb& x = trial % 2 ? a : b;
    const int k = (trial / 2) % 15;
    double* v = k < 3 ? &x.center[k] : k < 12 ? x.rotation.data() + (k - 3) : &x.half_extents[k - 12];
    switch (trial % 6) {
      case 0: *v = nan; break;
      case 1: *v = inf; break;
      case 2: *v = -inf; break;
      case 3: *v = 1e300; break;
      case 4: *v = 1e-300; break;
      default: x.rotation *= 1e155; break;
    }
    compared += expect_same_bits(a, b, "degenerate trial " + std::to_string(trial));
    const Contact c = robossis::sat_contact(a, b);
    EXPECT_TRUE(std::isfinite(c.depth) && c.normal.allFinite() && c.point.allFinite()) << "trial " << trial;
  }
  EXPECT_EQ(compared, 3000u);
}

TEST(SatPaths, NonFiniteInputIsReportedOnEveryPath) {
  Obb a, b;
  b.center << 1.5, 0.0, 0.0;
  b.half_extents[1] = std::numeric_limits<double>::quiet_NaN();
  for (const SatPath p : available_paths()) {
    const Contact c = robossis::detail::sat_contact_on(p, a, b);
    EXPECT_EQ(c.status, robossis::ContactStatus::kNonFiniteInput) << static_cast<int>(p);
    EXPECT_FALSE(c.colliding);
    EXPECT_FALSE(robossis::detail::sat_overlap_on(p, a, b));
  }
}

}  // namespace

// sat_contact_batch against the scalar path pair by pair: every family, both outputs, separated and
// degenerate pairs mixed in.
TEST(SatPaths, BatchGivesTheSameBits) {
  std::vector<Obb> a, b;
  for (const Family f : {Family::kGeneral, Family::kShallow, Family::kAligned, Family::kTouching,
                         Family::kParallelEdges, Family::kMixed}) {
    for (const auto& p : robossis::test::make_pairs(f, 1001, 4321)) {
      a.push_back(p.a);
      b.push_back(p.b);
    }
  }
  // Degenerate pairs between regular ones: NaN, Inf, huge and tiny values, a scaled rotation.
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), 1e300,
                        1e-300};
  for (std::size_t k = 0; k < a.size(); k += 37) {
    double* v = (k / 37) % 2 ? a[k].rotation.data() + (k % 9) : b[k].center.data() + (k % 3);
    if ((k / 37) % 5 == 4) {
      a[k].rotation *= 1e155;
    } else {
      *v = bad[(k / 37) % 4];
    }
  }
  std::vector<Contact> out(a.size());
  std::size_t colliding = 0, separated = 0, invalid = 0;
  for (const SatOutput output : {SatOutput::kWithPoint, SatOutput::kDepthNormal}) {
    robossis::sat_contact_batch(a.data(), b.data(), a.size(), out.data(), output);
    for (std::size_t k = 0; k < a.size(); ++k) {
      const Contact ref = robossis::detail::sat_contact_on(SatPath::kScalar, a[k], b[k], output);
      const std::string diff = compare(out[k], ref);
      ASSERT_TRUE(diff.empty()) << "pair " << k << " output " << static_cast<int>(output) << ": " << diff;
      colliding += ref.colliding;
      separated += !ref.colliding && ref.status == robossis::ContactStatus::kOk;
      invalid += ref.status != robossis::ContactStatus::kOk;
    }
  }
  EXPECT_GT(colliding, 2000u);
  EXPECT_GT(separated, 1000u);
  EXPECT_GT(invalid, 100u);
}
