// Cross-check of sat_contact / sat_overlap against FCL 0.7 (Debian libfcl), following the oracle rules of
// docs/conventions.md ("How the contact solver is checked against FCL"): fcl::collide's yes/no answer must
// match outside a +-1e-12 L band; depth and normal are compared against FCL after emulating FCL's own axis
// choice (boxBox2 prefers a face axis over an edge axis unless the edge overlap is more than 5% smaller),
// exactly where FCL picks our axis and with bounds elsewhere. fcl::OBBd::overlap pads every axis by 1e-6, so it is checked one way only.
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>

#include "robossis/contact/sat.hpp"
#include "support/box_families.hpp"

namespace {
using robossis::Contact;
using robossis::Obb;
using robossis::Vector3d;
using robossis::test::BoxPair;
using robossis::test::Family;

struct FclResult {
  bool colliding = false;
  double depth = 0;
  Vector3d normal = Vector3d::Zero();
};

fcl::Transform3d transform_of(const Obb& box) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.linear() = box.rotation;
  X.translation() = box.center;
  return X;
}

FclResult fcl_collide(const Obb& a, const Obb& b) {
  const fcl::Boxd box_a(2.0 * a.half_extents), box_b(2.0 * b.half_extents);  // fcl::Box takes full sides
  fcl::CollisionRequestd request(1, true);
  fcl::CollisionResultd result;
  fcl::collide(&box_a, transform_of(a), &box_b, transform_of(b), request, result);
  FclResult out;
  out.colliding = result.isCollision();
  if (out.colliding && result.numContacts() > 0) {
    const auto& c = result.getContact(0);
    out.depth = c.penetration_depth;
    out.normal = c.normal;
  }
  return out;
}

bool fcl_obb_overlap(const Obb& a, const Obb& b) {
  fcl::OBBd oa, ob;
  oa.axis = a.rotation;
  oa.To = a.center;
  oa.extent = a.half_extents;
  ob.axis = b.rotation;
  ob.To = b.center;
  ob.extent = b.half_extents;
  return oa.overlap(ob);
}

/// FCL's axis rule (docs/conventions.md) run on our own overlaps: walk the axes in boxBox2's order;
/// a face axis competes with its overlap, an edge axis with 1.05 x its overlap, against the best
/// *unfudged* overlap so far; strictly smaller replaces. So a face beats an edge that is up to 5% smaller,
/// and an earlier edge beats a later one up to 5% smaller. `ambiguous` when some comparison was within
/// 1e-9 relative (the outcome then depends on rounding).
struct Emulated {
  int axis = -1;
  bool ambiguous = false;
};

Emulated emulate_fcl_axis(const double (&o)[15]) {
  constexpr double kFudge = 1.05, kAmbiguity = 1e-9;
  Emulated e;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 15; ++k) {
    if (!std::isfinite(o[k])) continue;  // skipped near-parallel edge pair
    const double competing = k < 6 ? o[k] : kFudge * o[k];
    if (std::isfinite(best) && std::abs(competing - best) <= kAmbiguity * std::max(std::abs(best), 1e-300)) {
      e.ambiguous = true;
    }
    if (competing < best) {
      best = o[k];
      e.axis = k;
    }
  }
  return e;
}

struct Tally {
  int pairs = 0, flag_compared = 0, flag_band = 0, exact = 0, fcl_face_preference = 0, ambiguous = 0, failures = 0;
  double max_depth_diff = 0, max_normal_diff = 0;  ///< over the exact class, depth in units of L
};

class FclCrossCheck : public ::testing::Test {
 protected:
  static std::map<std::string, Tally>& tallies() {
    static std::map<std::string, Tally> t;
    return t;
  }
  static void TearDownTestSuite() {
    for (const auto& [name, t] : tallies()) {
      std::printf("[fcl cross-check] %-15s pairs %6d | flag compared %6d (band %d) | depth+normal exact %6d, "
                  "FCL face preference %5d, ambiguous %5d | failures %d | exact class: max |dd| %.1e L, max 1-n.n %.1e\n",
                  name.c_str(), t.pairs, t.flag_compared, t.flag_band, t.exact, t.fcl_face_preference, t.ambiguous,
                  t.failures, t.max_depth_diff, t.max_normal_diff);
    }
  }

  /// Checks one pair; returns false (and records a failure message) when a rule is broken.
  static void check(const BoxPair& p, Tally& t) {
    ++t.pairs;
    const double L = p.scale();
    const double tol = 1e-12 * L;
    const Contact ours = robossis::sat_contact(p.a, p.b);
    const FclResult theirs = fcl_collide(p.a, p.b);
    double o[15];
    robossis::sat_axis_overlaps(p.a, p.b, o);
    double min_o = std::numeric_limits<double>::infinity();
    for (double v : o) min_o = std::min(min_o, v);

    // Yes/no against fcl::collide, outside the +-1e-12 L band.
    if (std::abs(min_o) <= tol) {
      ++t.flag_band;
    } else {
      ++t.flag_compared;
      if (ours.colliding != theirs.colliding) {
        ++t.failures;
        ADD_FAILURE() << "colliding: ours " << ours.colliding << ", fcl " << theirs.colliding << ", min overlap "
                      << min_o / L << " L";
        return;
      }
    }
    // OBBd::overlap pads by 1e-6, so only: ours => OBB, !OBB => !ours.
    if (ours.colliding && !fcl_obb_overlap(p.a, p.b)) {
      ++t.failures;
      ADD_FAILURE() << "sat says colliding but fcl::OBBd::overlap says disjoint";
    }
    if (!ours.colliding || !theirs.colliding) return;

    const Emulated e = emulate_fcl_axis(o);
    const Vector3d offset = p.b.center - p.a.center;
    // Our own minimum may itself be a near tie; then only the weak rule applies.
    bool our_tie = false;
    for (int k = 0; k < 15; ++k)
      if (k != ours.axis && std::abs(o[k] - ours.depth) <= 1e-9 * std::max(ours.depth, 1e-300)) our_tie = true;

    if (!e.ambiguous && !our_tie && e.axis == ours.axis) {
      ++t.exact;
      const double dd = std::abs(theirs.depth - ours.depth), dn = 1.0 - theirs.normal.dot(ours.normal);
      t.max_depth_diff = std::max(t.max_depth_diff, dd / L);
      t.max_normal_diff = std::max(t.max_normal_diff, dn);
      if (dd > tol || dn > 1e-12) {
        ++t.failures;
        ADD_FAILURE() << "same axis " << ours.axis << ": |depth diff| = " << dd / L << " L, 1 - n.n_fcl = " << dn;
      }
    } else if (!e.ambiguous && !our_tie) {
      ++t.fcl_face_preference;
      Vector3d axis = robossis::sat_axis_direction(p.a, p.b, e.axis);
      const double along = offset.dot(axis);
      if (along < 0) axis = -axis;
      const bool either_sign = std::abs(along) <= 1e-9 * offset.norm();
      const double dn = either_sign ? 1.0 - std::abs(theirs.normal.dot(axis)) : 1.0 - theirs.normal.dot(axis);
      if (dn > 1e-12 || theirs.depth < ours.depth - tol || theirs.depth > o[e.axis] + tol) {
        ++t.failures;
        ADD_FAILURE() << "FCL axis " << e.axis << " (ours " << ours.axis << "): 1 - n_fcl.L = " << dn
                      << ", depth fcl " << theirs.depth << " in [" << ours.depth << ", " << o[e.axis] << "]?";
      }
    } else {
      ++t.ambiguous;
      bool on_some_axis = false;
      for (int k = 0; k < 15; ++k) {
        if (!(o[k] <= 1.05 * ours.depth + tol)) continue;
        const Vector3d axis = robossis::sat_axis_direction(p.a, p.b, k);
        if (1.0 - std::abs(theirs.normal.dot(axis)) <= 1e-9) on_some_axis = true;
      }
      if (theirs.depth < ours.depth - tol || theirs.depth > 1.05 * ours.depth + tol || !on_some_axis ||
          theirs.normal.dot(offset) < -tol) {
        ++t.failures;
        ADD_FAILURE() << "ambiguous pair: depth fcl " << theirs.depth << " vs ours " << ours.depth
                      << ", normal on a candidate axis: " << on_some_axis;
      }
    }
  }

  static void run(Family family, std::size_t n, unsigned long long seed) {
    Tally& t = tallies()[robossis::test::family_name(family)];
    const auto pairs = robossis::test::make_pairs(family, n, seed);
    for (const auto& p : pairs) check(p, t);
    EXPECT_EQ(t.failures, 0);
  }
};

// >= 100k pairs in all.
TEST_F(FclCrossCheck, Shallow) { run(Family::kShallow, 40000, 101); }
TEST_F(FclCrossCheck, General) { run(Family::kGeneral, 20000, 102); }
TEST_F(FclCrossCheck, NearAxisAligned) { run(Family::kAligned, 20000, 103); }
TEST_F(FclCrossCheck, TouchingBand) { run(Family::kTouching, 10000, 104); }
TEST_F(FclCrossCheck, DegenerateParallelEdges) { run(Family::kParallelEdges, 10000, 105); }
TEST_F(FclCrossCheck, Mixed) { run(Family::kMixed, 20000, 106); }

TEST(FclCrossCheckCases, ConventionsOfTheBriefTable) {
  // The conventions table of docs/conventions.md (FCL section): A cube side 2 at the origin.
  const Obb a{Vector3d::Zero(), Eigen::Matrix3d::Identity(), Vector3d(1, 1, 1)};
  const Obb b{Vector3d(1.5, 0, 0), Eigen::Matrix3d::Identity(), Vector3d(1, 1, 1)};
  const FclResult f = fcl_collide(a, b);
  const Contact c = robossis::sat_contact(a, b);
  EXPECT_DOUBLE_EQ(f.depth, c.depth);
  EXPECT_EQ(f.normal, c.normal);
  const FclResult g = fcl_collide(b, a);
  EXPECT_EQ(g.normal, robossis::sat_contact(b, a).normal);
}
}  // namespace
