// Cross-check of sat_contact / sat_overlap against FCL 0.7 (Debian libfcl), the oracle, on pairs that are
// drawn and classified without the solver under test.
//
// Pairs come from distributions of poses and extents; where a pair must sit at first contact, the
// contact distance along a direction is computed by geometry (first_contact_distance), and families that
// must collide keep the pairs fcl::collide reports colliding. Every pair is classified by an independent
// reference: the overlap on each of the 15 axes from the projections of the 16 box vertices, in long
// double, with the rounding allowance of a double implementation on that axis. FCL's axis rule (boxBox2:
// a face axis competes with its overlap, an edge axis with 1.05 x its overlap, against the best unfudged
// overlap so far; edge pairs with |a_i x b_j| <= DBL_EPSILON untested; edge extents padded by
// 10 DBL_EPSILON) is run on those overlaps to predict FCL's choice, and the reference is checked against
// FCL on every pair. Our depth is checked against the reference on every colliding pair. Classes of the
// pairs where both report a collision:
//   exact      FCL's predicted axis and ours have the same direction and neither is a near tie: our depth
//              and normal equal FCL's to the tolerance
//   clipped    the same, but FCL's depth is that of a clipped point of the incident face (below the
//              overlap): normal compared, depth bounded
//   FCL face   FCL prefers an axis up to 5% deeper than our minimum (its handicap on edges): each
//              compared with the reference on its own axis
//   ambiguous  a near tie between axes of different directions: depths compared, normals on a tied axis
//   skipped    an edge pair we do not test (|a_i x b_j| < kParallelEdgeEpsilon; FCL tests it) has the
//              smallest overlap: our depth error, and the gap when only that axis separates, measured
//              against the reference and FCL and held to the bound stated in sat.hpp
// The yes/no answers are compared outside a band of the tolerance around touching. Each family prints
// and asserts its class counts: a lower bound on the share of exact comparisons, and for the
// near-parallel edge families a minimum number of pairs that exercise the threshold. fcl::OBBd::overlap
// pads every axis by 1e-6, so it is checked one way only.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <Eigen/Geometry>
#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>

#include "robossis/contact/sat.hpp"
#include "support/random.hpp"

namespace {
using robossis::Contact;
using robossis::kParallelEdgeEpsilon;
using robossis::Matrix3d;
using robossis::Obb;
using robossis::Vector3d;
using robossis::test::Rng;
using robossis::test::uniform;
using robossis::test::uniform_rotation;
using robossis::test::uniform_vector;
using robossis::test::unit_vector;
using Real = long double;
using Vec3r = Eigen::Matrix<Real, 3, 1>;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDepthTol = 1e-12;       ///< depth tolerance in units of L (sum of the six half extents)
constexpr double kTie = 1e-9;             ///< relative difference below which two overlaps are a near tie
constexpr double kSameDirection = 1e-10;  ///< angle [rad] below which two axes count as one direction
constexpr double kFclFudge = 1.05;        ///< boxBox2's handicap on edge axes

/// The bounds sat.hpp states for a skipped near-parallel edge pair, in units of kParallelEdgeEpsilon * L:
/// our depth exceeds the true minimum overlap by at most kSkipDepthBound, and a pair we report colliding
/// is apart along the skipped axis by at most kSkipGapBound.
constexpr double kSkipDepthBound = 3.0;
constexpr double kSkipGapBound = 3.0;

// ---------------------------------------------------------------------------------------------------
// The oracle and the reference.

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

/// The 15 candidate axes of a pair in the world frame (numbered as in sat.hpp and boxBox2), unit, in long
/// double; l = |a_i x b_j| for edge axes (1 for faces), 0 where the edges are exactly parallel.
struct Axes {
  Vec3r n[15];
  Real l[15];
};

Axes axes_of(const Matrix3d& Ra, const Matrix3d& Rb) {
  Axes x;
  const Eigen::Matrix<Real, 3, 3> A = Ra.cast<Real>(), B = Rb.cast<Real>();
  for (int k = 0; k < 3; ++k) {
    x.n[k] = A.col(k).normalized();
    x.n[3 + k] = B.col(k).normalized();
    x.l[k] = x.l[3 + k] = 1;
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Vec3r c = A.col(i).cross(B.col(j));
      const int k = 6 + 3 * i + j;
      x.l[k] = c.norm();
      x.n[k] = x.l[k] > 0 ? Vec3r(c / x.l[k]) : Vec3r::Zero();
    }
  }
  return x;
}

/// [min, max] of the projections of the box's 8 vertices (box centred at `centre`) onto n.
std::array<Real, 2> projected_interval(const Vec3r& centre, const Matrix3d& R, const Vector3d& w, const Vec3r& n) {
  Real lo = std::numeric_limits<Real>::infinity(), hi = -lo;
  for (int v = 0; v < 8; ++v) {
    Vec3r p = centre;
    for (int k = 0; k < 3; ++k) p += Real((v >> k) & 1 ? w[k] : -w[k]) * R.col(k).cast<Real>();
    const Real s = n.dot(p);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return {lo, hi};
}

/// Overlap of the two boxes on every axis, from the projected vertices (a's centre as the origin, so that
/// boxes far from the world origin lose nothing), and what a double implementation can get wrong there.
struct Reference {
  double o[15];          ///< overlap of the projected intervals; NaN where the axis is undefined (l == 0)
  double fcl_o[15];      ///< the overlap boxBox2 computes: on edge axes it pads the extents (see below)
  double l[15];          ///< |a_i x b_j| (1 for faces)
  double u[15];          ///< rounding allowance of a double implementation on the axis
  double u_ref[15];      ///< rounding allowance of the reference itself
  Vector3d n[15];        ///< unit axis oriented from a's centre toward b's
  bool either_sign[15];  ///< the centre offset is perpendicular to the axis within rounding
  double L = 0;          ///< sum of the six half extents
};

Reference reference_of(const Obb& a, const Obb& b) {
  Reference r;
  const Axes x = axes_of(a.rotation, b.rotation);
  const Vec3r d = b.center.cast<Real>() - a.center.cast<Real>();
  r.L = a.half_extents.sum() + b.half_extents.sum();
  const double scale = r.L + static_cast<double>(d.norm());
  // boxBox2 adds max(1, largest half extent) * 10 DBL_EPSILON to every |R(i, j)| before the edge axes, so
  // its overlap on edge a_i x b_j is larger by that times the four extents that enter it, over |a_i x b_j|.
  const double pad = std::max({a.half_extents.maxCoeff(), b.half_extents.maxCoeff(), 1.0}) * 10.0 * kEps;
  for (int k = 0; k < 15; ++k) {
    r.l[k] = static_cast<double>(x.l[k]);
    if (!(x.l[k] > 0)) {
      r.o[k] = r.fcl_o[k] = std::numeric_limits<double>::quiet_NaN();
      r.u[k] = r.u_ref[k] = kInf;
      r.n[k] = Vector3d::Zero();
      r.either_sign[k] = true;
      continue;
    }
    const auto ia = projected_interval(Vec3r::Zero(), a.rotation, a.half_extents, x.n[k]);
    const auto ib = projected_interval(d, b.rotation, b.half_extents, x.n[k]);
    r.o[k] = static_cast<double>(std::min(ia[1] - ib[0], ib[1] - ia[0]));
    r.fcl_o[k] = r.o[k];
    if (k >= 6) {
      const int i = (k - 6) / 3, j = (k - 6) % 3;
      const double extents = a.half_extents.sum() - a.half_extents[i] + b.half_extents.sum() - b.half_extents[j];
      r.fcl_o[k] += pad * extents / r.l[k];
    }
    // A double implementation forms an edge axis's overlap scaled by |a_i x b_j| and then divides.
    r.u[k] = (k < 6 ? 16.0 : 32.0 / r.l[k]) * kEps * scale;
    r.u_ref[k] = (k < 6 ? 64.0 : 128.0 / r.l[k]) * static_cast<double>(std::numeric_limits<Real>::epsilon()) * scale;
    const Real along = x.n[k].dot(d);
    r.n[k] = (along < 0 ? Vec3r(-x.n[k]) : x.n[k]).cast<double>();
    r.either_sign[k] = std::abs(static_cast<double>(along)) <= r.u[k];
  }
  return r;
}

/// Centre distance along unit `dir` at which b (orientation and extents as given), coming from far away,
/// first touches a: the boxes are apart iff some axis separates them, and on axis k that happens beyond
/// (half width of a + half width of b) / |n_k . dir|, so first contact is the smallest of these.
double first_contact_distance(const Obb& a, const Obb& b, const Vector3d& dir) {
  const Axes x = axes_of(a.rotation, b.rotation);
  const Vec3r u = dir.cast<Real>();
  Real best = std::numeric_limits<Real>::infinity();
  for (int k = 0; k < 15; ++k) {
    if (!(x.l[k] > 0)) continue;
    const auto ia = projected_interval(Vec3r::Zero(), a.rotation, a.half_extents, x.n[k]);
    const auto ib = projected_interval(Vec3r::Zero(), b.rotation, b.half_extents, x.n[k]);
    const Real c = std::abs(x.n[k].dot(u));
    if (c > 0) best = std::min(best, ((ia[1] - ia[0]) + (ib[1] - ib[0])) / (2 * c));
  }
  return static_cast<double>(best);
}

// ---------------------------------------------------------------------------------------------------
// Predictions from the reference.

/// Angle between two axes, as a chord (either orientation).
double axis_angle(const Reference& r, int j, int k) {
  return j == k ? 0.0 : std::min((r.n[j] - r.n[k]).norm(), (r.n[j] + r.n[k]).norm());
}
bool same_direction(const Reference& r, int j, int k) { return axis_angle(r, j, k) <= kSameDirection; }
bool tested_by_us(const Reference& r, int k) { return k < 6 || r.l[k] >= kParallelEdgeEpsilon; }
bool tested_by_fcl(const Reference& r, int k) { return !std::isnan(r.o[k]) && (k < 6 || r.l[k] > kEps); }
/// Within rounding of the threshold: whether we test it depends on the last bits.
bool at_our_threshold(const Reference& r, int k) {
  return k >= 6 && std::abs(r.l[k] - kParallelEdgeEpsilon) <= 1e-9 * kParallelEdgeEpsilon;
}
double near_tie(const Reference& r, double best, int j, int k) { return kTie * std::abs(best) + r.u[j] + r.u[k]; }

struct Prediction {
  int axis = -1;        ///< the winning axis
  double depth = kInf;  ///< its overlap (for ours: the minimum over the axes we test)
  bool tie = false;     ///< another axis of a different direction came within rounding of winning
};

/// Ours: the smallest overlap over the axes we test.
Prediction predict_ours(const Reference& r) {
  Prediction p;
  for (int k = 0; k < 15; ++k) {
    if (!tested_by_us(r, k)) continue;
    if (r.o[k] < p.depth) {
      p.depth = r.o[k];
      p.axis = k;
    }
  }
  for (int k = 0; k < 15; ++k) {
    const bool candidate = tested_by_us(r, k) || at_our_threshold(r, k);
    if (candidate && !same_direction(r, k, p.axis) && r.o[k] - p.depth <= near_tie(r, p.depth, k, p.axis)) {
      p.tie = true;
    }
  }
  return p;
}

/// FCL: boxBox2's walk over the axes in order, with its fudge on edges and its own edge threshold.
Prediction predict_fcl(const Reference& r) {
  Prediction p;
  double best = kInf;
  for (int k = 0; k < 15; ++k) {
    if (!tested_by_fcl(r, k)) continue;
    const double competing = k < 6 ? r.fcl_o[k] : kFclFudge * r.fcl_o[k];
    if (p.axis >= 0 && !same_direction(r, k, p.axis) && std::abs(competing - best) <= near_tie(r, best, k, p.axis)) {
      p.tie = true;
    }
    if (competing < best) {
      best = r.fcl_o[k];
      p.axis = k;
    }
  }
  p.depth = best;
  return p;
}

/// The smallest overlap over every axis FCL tests (a superset of ours), and where it is: the true
/// overlaps, or (`as_fcl`) FCL's padded ones.
Prediction minimum_over_fcl_axes(const Reference& r, bool as_fcl) {
  Prediction p;
  for (int k = 0; k < 15; ++k) {
    const double o = as_fcl ? r.fcl_o[k] : r.o[k];
    if (tested_by_fcl(r, k) && o < p.depth) {
      p.depth = o;
      p.axis = k;
    }
  }
  return p;
}

double normal_tol(const Reference& r, int k) { return 1e-13 + (k < 6 ? 0.0 : 64.0 * kEps / r.l[k]); }
double depth_tol(const Reference& r, int k) { return kDepthTol * r.L + 4.0 * r.u[k]; }

/// Distance of `normal` from axis k oriented from a toward b (either orientation when the offset is
/// perpendicular to the axis).
double normal_error(const Reference& r, int k, const Vector3d& normal) {
  const double e = (normal - r.n[k]).norm();
  return r.either_sign[k] ? std::min(e, (normal + r.n[k]).norm()) : e;
}

// ---------------------------------------------------------------------------------------------------
// Families of pairs.

enum class Family {
  kGeneral,        ///< random boxes and centres, kept when FCL reports a collision
  kShallow,        ///< just past first contact along a random direction (depth 1e-4 to 1e-1 x thinnest)
  kAligned,        ///< axis permutations with perturbations of 0 and 1e-12 to 1e-1 rad; FCL-colliding
  kTouching,       ///< within +-1e-5 L of first contact, either side
  kParallelEdges,  ///< b = a turned about one of a's axes (exactly parallel edges); FCL-colliding
  kMixed,          ///< anything: random centres in [-2, 2]^3, colliding or not
  kNeedle,         ///< a needle (thickness 1e-3 to 1e-2, aspect 30 to 1000) against a needle or a box
  kPlate,          ///< a plate (thickness 1e-3 to 1e-2) against a plate or a box
  kBoneMm,         ///< 0.5-50 mm half extents, a's centre 0.5-2 m from the origin
  kEdgesAboveEps,  ///< a near-parallel edge pair with |a_i x b_j| in (eps, 10 eps), corner against corner
  kEdgesBelowEps,  ///< the same with |a_i x b_j| in (eps / 10, eps): the pair is skipped
};

const char* family_name(Family f) {
  switch (f) {
    case Family::kGeneral: return "general";
    case Family::kShallow: return "shallow";
    case Family::kAligned: return "aligned";
    case Family::kTouching: return "touching";
    case Family::kParallelEdges: return "parallel_edges";
    case Family::kMixed: return "mixed";
    case Family::kNeedle: return "needle";
    case Family::kPlate: return "plate";
    case Family::kBoneMm: return "bone_mm";
    case Family::kEdgesAboveEps: return "edges_above_eps";
    case Family::kEdgesBelowEps: return "edges_below_eps";
  }
  return "?";
}

struct BoxPair {
  Obb a, b;
};

/// A number for a failure message (std::to_string prints 6 decimals, which hides small differences).
std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6e", x);
  return buf;
}

double log_uniform(Rng& rng, double lo, double hi) { return std::exp(uniform(rng, std::log(lo), std::log(hi))); }
int uniform_int(Rng& rng, int n) { return std::min(n - 1, static_cast<int>(uniform(rng, 0, n))); }
bool coin(Rng& rng, double p) { return uniform(rng, 0, 1) < p; }

Obb random_box(Rng& rng, const Matrix3d& R) { return {Vector3d::Zero(), R, uniform_vector(rng, 0.05, 1.0)}; }

/// Extents with one (needle: two) of them `thin` and the others `wide`, in random order.
Vector3d shaped_extents(Rng& rng, bool needle, double thin_lo, double thin_hi, double wide_lo, double wide_hi) {
  Vector3d w;
  w[0] = uniform(rng, wide_lo, wide_hi);
  w[1] = needle ? log_uniform(rng, thin_lo, thin_hi) : uniform(rng, wide_lo, wide_hi);
  w[2] = log_uniform(rng, thin_lo, thin_hi);
  std::swap(w[2], w[uniform_int(rng, 3)]);
  return w;
}

/// A proper signed permutation matrix (det +1), uniformly among the 24.
Matrix3d axis_permutation(Rng& rng) {
  int p[3] = {0, 1, 2};
  std::swap(p[0], p[uniform_int(rng, 3)]);
  if (coin(rng, 0.5)) std::swap(p[1], p[2]);
  Matrix3d M = Matrix3d::Zero();
  for (int r = 0; r < 3; ++r) M(r, p[r]) = coin(rng, 0.5) ? -1.0 : 1.0;
  if (M.determinant() < 0) M.row(0) *= -1.0;
  return M;
}

Matrix3d small_rotation(Rng& rng, double angle) {
  return Eigen::AngleAxisd(angle, unit_vector(rng)).toRotationMatrix();
}

/// b's centre at a's centre + dir * (first contact distance - push): push > 0 overlaps.
void place(BoxPair& p, const Vector3d& dir, double push) {
  p.b.center = p.a.center + (first_contact_distance(p.a, p.b, dir) - push) * dir;
}
/// ... anywhere from just past first contact (fraction 1e-6 of the way in) to concentric.
void place_inside(BoxPair& p, Rng& rng) {
  const Vector3d dir = unit_vector(rng);
  p.b.center = p.a.center + (1.0 - log_uniform(rng, 1e-6, 1.0)) * first_contact_distance(p.a, p.b, dir) * dir;
}

/// Two boxes whose edges a_i and b_j make an angle of asin(sine), placed corner against corner in the
/// plane across a_i (where that edge pair's axis can have the smallest overlap: it cuts a sliver about
/// angle x length wide off that corner of the Minkowski difference), pushed in or held apart by up to
/// 100 eps L.
BoxPair near_parallel_edges(Rng& rng, double sine) {
  BoxPair p;
  const Matrix3d Ra = uniform_rotation(rng);
  const int i = uniform_int(rng, 3), j = uniform_int(rng, 3);
  // Rb0: a turned about a_i, then its axes permuted so that column j is +-a_i.
  const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
  Matrix3d P = Matrix3d::Zero();
  const bool swap = coin(rng, 0.5);
  P(i, j) = coin(rng, 0.5) ? -1.0 : 1.0;
  P(swap ? i2 : i1, j1) = coin(rng, 0.5) ? -1.0 : 1.0;
  P(swap ? i1 : i2, j2) = 1.0;
  if (P.determinant() < 0) P(swap ? i1 : i2, j2) = -1.0;
  const Matrix3d Rb0 = Ra * Eigen::AngleAxisd(uniform(rng, -M_PI, M_PI), Vector3d::Unit(i)).toRotationMatrix() * P;
  // Tilt by asin(sine) about an axis perpendicular to a_i: then |a_i x b_j| = sine.
  const Vector3d ai = Ra.col(i);
  const double psi = uniform(rng, 0, 2 * M_PI), phi = uniform(rng, 0, 2 * M_PI);
  const Vector3d tilt_axis = std::cos(psi) * Ra.col(i1) + std::sin(psi) * Ra.col(i2);
  p.a = random_box(rng, Ra);
  p.b = random_box(rng, Eigen::AngleAxisd(std::asin(sine), tilt_axis).toRotationMatrix() * Rb0);
  // In the plane across a_i, the corner of a furthest along dir meets the corner of b furthest along -dir.
  const Vector3d dir = std::cos(phi) * Ra.col(i1) + std::sin(phi) * Ra.col(i2);
  Vector3d corner_a = Vector3d::Zero(), corner_b = Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    if (k != i) corner_a += (dir.dot(Ra.col(k)) >= 0 ? 1.0 : -1.0) * p.a.half_extents[k] * Ra.col(k);
    const Vector3d bk = p.b.rotation.col(k);
    if (k != j) corner_b -= (dir.dot(bk) >= 0 ? 1.0 : -1.0) * p.b.half_extents[k] * bk;
  }
  // Along a_i, the edges overlap over most of the shorter one.
  const double along = uniform(rng, -0.5, 0.5) * std::min(p.a.half_extents[i], p.b.half_extents[j]);
  const double L = p.a.half_extents.sum() + p.b.half_extents.sum();
  const double sign = coin(rng, 0.75) ? 1.0 : -1.0;
  const double push = sign * log_uniform(rng, 1e-2, 1e2) * kParallelEdgeEpsilon * L;
  p.b.center = corner_a - corner_b + along * ai - push * dir;
  return p;
}

BoxPair make_pair(Family family, Rng& rng) {
  for (;;) {
    BoxPair p;
    bool keep_if_fcl_collides = false;
    switch (family) {
      case Family::kGeneral:
      case Family::kMixed:
        p.a = random_box(rng, uniform_rotation(rng));
        p.b = random_box(rng, uniform_rotation(rng));
        p.b.center = family == Family::kGeneral ? uniform_vector(rng, -1.5, 1.5) : uniform_vector(rng, -2.0, 2.0);
        if (family == Family::kMixed) return p;
        keep_if_fcl_collides = true;
        break;
      case Family::kShallow: {
        p.a = random_box(rng, uniform_rotation(rng));
        p.b = random_box(rng, uniform_rotation(rng));
        const Vector3d dir = unit_vector(rng);
        const double thinnest = std::min(p.a.half_extents.minCoeff(), p.b.half_extents.minCoeff());
        place(p, dir, log_uniform(rng, 1e-4, 1e-1) * thinnest);
        return p;
      }
      case Family::kAligned: {
        const auto draw = [&] {
          const int band = uniform_int(rng, 4);
          static const double bands[4][2] = {{0, 0}, {1e-12, 1e-9}, {1e-8, 1e-5}, {1e-4, 1e-1}};
          const double angle = band == 0 ? 0.0 : log_uniform(rng, bands[band][0], bands[band][1]);
          const Matrix3d permutation = axis_permutation(rng);
          return Matrix3d(permutation * small_rotation(rng, angle));
        };
        p.a = random_box(rng, draw());
        p.b = random_box(rng, draw());
        p.b.center = uniform_vector(rng, -1.5, 1.5);
        keep_if_fcl_collides = true;
        break;
      }
      case Family::kTouching: {
        p.a = random_box(rng, uniform_rotation(rng));
        p.b = random_box(rng, uniform_rotation(rng));
        const double L = p.a.half_extents.sum() + p.b.half_extents.sum();
        const Vector3d dir = unit_vector(rng);
        place(p, dir, uniform(rng, -1e-5, 1e-5) * L);
        return p;
      }
      case Family::kParallelEdges: {
        const Matrix3d Ra = uniform_rotation(rng);
        const int axis = uniform_int(rng, 3);
        const double angle = coin(rng, 0.3) ? 0.0 : uniform(rng, -M_PI, M_PI);
        Matrix3d Rb = Ra * Eigen::AngleAxisd(angle, Vector3d::Unit(axis)).toRotationMatrix();
        if (coin(rng, 0.5)) Rb = Rb * small_rotation(rng, log_uniform(rng, 1e-15, 1e-12));
        p.a = random_box(rng, Ra);
        p.b = random_box(rng, Rb);
        p.b.center = uniform_vector(rng, -1.5, 1.5);
        keep_if_fcl_collides = true;
        break;
      }
      case Family::kNeedle:
      case Family::kPlate: {
        const bool needle = family == Family::kNeedle;
        p.a = {Vector3d::Zero(), uniform_rotation(rng), shaped_extents(rng, needle, 1e-3, 1e-2, 0.3, 1.0)};
        if (coin(rng, 0.5)) {
          p.b = {Vector3d::Zero(), uniform_rotation(rng), shaped_extents(rng, needle, 1e-3, 1e-2, 0.3, 1.0)};
        } else {
          p.b = random_box(rng, uniform_rotation(rng));
        }
        if (coin(rng, 0.5)) std::swap(p.a, p.b);
        place_inside(p, rng);
        return p;
      }
      case Family::kBoneMm: {
        const auto mm_box = [&] {
          const Matrix3d R = uniform_rotation(rng);
          Vector3d extents;
          for (int k = 0; k < 3; ++k) extents[k] = log_uniform(rng, 5e-4, 5e-2);
          return Obb{Vector3d::Zero(), R, extents};
        };
        p.a = mm_box();
        p.b = mm_box();
        p.a.center = uniform(rng, 0.5, 2.0) * unit_vector(rng);
        place_inside(p, rng);
        return p;
      }
      case Family::kEdgesAboveEps:
      case Family::kEdgesBelowEps: {
        const double sine = family == Family::kEdgesAboveEps ? log_uniform(rng, 1.0, 10.0) * kParallelEdgeEpsilon
                                                             : log_uniform(rng, 0.1, 1.0) * kParallelEdgeEpsilon;
        if (std::abs(sine / kParallelEdgeEpsilon - 1.0) < 1e-6) continue;  // keep clear of the threshold
        return near_parallel_edges(rng, sine);
      }
    }
    if (keep_if_fcl_collides && fcl_collide(p.a, p.b).colliding) return p;
  }
}

// ---------------------------------------------------------------------------------------------------
// The check.

struct Tally {
  int pairs = 0, band = 0, flag_compared = 0, both_colliding = 0;
  int exact = 0, clipped = 0, fcl_face = 0, ambiguous = 0, skipped = 0, skipped_fcl_axis = 0, skipped_apart = 0;
  int failures = 0;
  double max_exact_depth = 0, max_exact_normal = 0;               ///< exact class: |depth - FCL| / L, |n - n_FCL|
  double max_ref_depth = 0;                                       ///< all colliding: |depth - reference| / L
  double max_skip_depth = 0, max_skip_fcl = 0, max_skip_gap = 0;  ///< skipped class, in eps * L
  int near_edge_wins = 0;        ///< our axis is an edge pair with |a_i x b_j| < 10 kParallelEdgeEpsilon
  double max_near_edge_ref = 0;  ///< ... there, |depth - reference| / L
};

/// Checks one pair against FCL and the reference; records failures through ADD_FAILURE.
void check(const BoxPair& p, Tally& t) {
  ++t.pairs;
  const Reference r = reference_of(p.a, p.b);
  const double epsL = kParallelEdgeEpsilon * r.L;
  const Contact ours = robossis::sat_contact(p.a, p.b);
  const FclResult fcl = fcl_collide(p.a, p.b);
  const Prediction po = predict_ours(r), pf = predict_fcl(r), all = minimum_over_fcl_axes(r, false),
                   all_fcl = minimum_over_fcl_axes(r, true);
  const auto fail = [&t](const std::string& what) {
    ++t.failures;
    ADD_FAILURE() << what;
  };

  // Yes/no: ours and FCL each against the reference outside the band, then against each other.
  const bool band_ours = std::abs(po.depth) <= depth_tol(r, po.axis);
  const bool band_fcl = std::abs(all_fcl.depth) <= depth_tol(r, all_fcl.axis);
  if (!band_ours && ours.colliding != (po.depth >= 0)) {
    fail("colliding " + std::to_string(ours.colliding) + ", reference minimum overlap " + num(po.depth / r.L) +
         " L on axis " + std::to_string(po.axis));
  }
  if (!band_fcl && fcl.colliding != (all_fcl.depth >= 0)) {
    fail("FCL colliding " + std::to_string(fcl.colliding) + " but the reference minimum overlap is " +
         num(all_fcl.depth / r.L) + " L on axis " + std::to_string(all_fcl.axis));
  }
  if (band_ours || band_fcl) {
    ++t.band;
  } else {
    ++t.flag_compared;
    if (ours.colliding && !fcl.colliding) {
      // Allowed only when a skipped edge pair is the one axis that separates.
      ++t.skipped_apart;
      const double gap = -all.depth / epsL;
      t.max_skip_gap = std::max(t.max_skip_gap, gap);
      if (tested_by_us(r, all.axis) || gap > kSkipGapBound) {
        fail("colliding, FCL apart: reference gap " + num(gap) + " eps L on axis " + std::to_string(all.axis) +
             " (|a_i x b_j| = " + num(r.l[all.axis]) + ")");
      }
    } else if (!ours.colliding && fcl.colliding) {
      fail("apart, FCL colliding: reference minimum overlap " + num(po.depth / r.L) + " L");
    }
  }
  if (ours.colliding && !fcl_obb_overlap(p.a, p.b)) fail("colliding but fcl::OBBd::overlap says disjoint");
  if (!ours.colliding || !fcl.colliding) return;
  ++t.both_colliding;

  // Our depth is the minimum over the axes we test, whatever the ties: always against the reference.
  const double ref_err = std::abs(ours.depth - po.depth);
  t.max_ref_depth = std::max(t.max_ref_depth, ref_err / r.L);
  if (ref_err > depth_tol(r, po.axis)) {
    fail("depth " + num(ours.depth) + ", reference " + num(po.depth) + " on axis " + std::to_string(po.axis));
  }
  // Our normal on our axis (or on an axis tied with it).
  bool normal_ok = false;
  for (int k = 0; k < 15; ++k) {
    if (!tested_by_us(r, k) && !at_our_threshold(r, k)) continue;
    if (r.o[k] - po.depth > near_tie(r, po.depth, k, po.axis)) continue;
    if (normal_error(r, k, ours.normal) <= normal_tol(r, k)) normal_ok = true;
  }
  if (!normal_ok) fail("normal not on the axis of the smallest overlap (" + std::to_string(po.axis) + ")");

  // FCL on its predicted axis, against the reference. On an edge axis FCL reports the overlap; on a face
  // it reports the deepest point of the incident face clipped to the reference face, which is the overlap
  // when that point lies over the face (`exact`) and otherwise lies between our minimum and the overlap.
  const auto fcl_on_predicted_axis = [&](const char* cls) {
    const bool exact = std::string(cls) == "exact";
    const double dn = normal_error(r, pf.axis, fcl.normal), tol = depth_tol(r, pf.axis);
    const bool depth_ok = exact || pf.axis >= 6
                              ? std::abs(fcl.depth - r.fcl_o[pf.axis]) <= tol
                              : fcl.depth >= std::min(po.depth, all.depth) - tol && fcl.depth <= r.o[pf.axis] + tol;
    if (!depth_ok || dn > normal_tol(r, pf.axis)) {
      fail(std::string(cls) + ": FCL off its predicted axis " + std::to_string(pf.axis) + ": depth " + num(fcl.depth) +
           ", FCL's overlap there " + num(r.fcl_o[pf.axis]) + ", our minimum " + num(po.depth) + ", |n - axis| = " +
           num(dn) + ", smallest overlap " + num(all.depth) + " on axis " + std::to_string(all.axis));
    }
  };

  if (po.axis >= 6 && r.l[po.axis] < 10.0 * kParallelEdgeEpsilon) {
    ++t.near_edge_wins;
    t.max_near_edge_ref = std::max(t.max_near_edge_ref, ref_err / r.L);
  }
  if (!tested_by_us(r, all.axis) && all.depth < po.depth - (kDepthTol * r.L + r.u_ref[all.axis])) {
    // A skipped edge pair has the smallest overlap: our depth is too large by at most the stated bound.
    ++t.skipped;
    const double err = (ours.depth - all.depth) / epsL;
    t.max_skip_depth = std::max(t.max_skip_depth, err);
    if (err > kSkipDepthBound) {
      fail("skipped edge axis " + std::to_string(all.axis) + " (|a_i x b_j| = " + num(r.l[all.axis]) +
           "): depth too large by " + num(err) + " eps L");
    }
    if (!pf.tie) {
      fcl_on_predicted_axis("skipped");
      if (!tested_by_us(r, pf.axis)) {  // FCL reports the skipped axis itself
        ++t.skipped_fcl_axis;
        const double err_fcl = (ours.depth - fcl.depth) / epsL;
        t.max_skip_fcl = std::max(t.max_skip_fcl, err_fcl);
        if (err_fcl > kSkipDepthBound) fail("depth exceeds FCL's by " + num(err_fcl) + " eps L");
      }
    }
  } else if (!po.tie && !pf.tie && same_direction(r, po.axis, pf.axis) && pf.axis < 6 &&
             fcl.depth < r.o[pf.axis] - depth_tol(r, pf.axis)) {
    // Our axis, but FCL's depth is that of a clipped point of the incident face, below the overlap.
    ++t.clipped;
    fcl_on_predicted_axis("clipped");
  } else if (!po.tie && !pf.tie && same_direction(r, po.axis, pf.axis)) {
    ++t.exact;
    const double dd = std::abs(ours.depth - fcl.depth), dn = (ours.normal - fcl.normal).norm();
    const double dn_either = r.either_sign[po.axis] ? std::min(dn, (ours.normal + fcl.normal).norm()) : dn;
    t.max_exact_depth = std::max(t.max_exact_depth, dd / r.L);
    t.max_exact_normal = std::max(t.max_exact_normal, dn_either);
    // Two axes of one direction within rounding (e.g. a face normal and the cross product of edges
    // parallel to it) may differ by up to kSameDirection.
    if (dd > depth_tol(r, po.axis) ||
        dn_either > normal_tol(r, po.axis) + normal_tol(r, pf.axis) + axis_angle(r, po.axis, pf.axis)) {
      fail("axis " + std::to_string(po.axis) + ": |depth - FCL| = " + num(dd / r.L) +
           " L, |n - n_FCL| = " + num(dn_either) + " (FCL's axis " + std::to_string(pf.axis) + ")");
    }
    fcl_on_predicted_axis("exact");
  } else if (!po.tie && !pf.tie) {
    ++t.fcl_face;
    fcl_on_predicted_axis("FCL face");
    if (!(r.o[pf.axis] >= po.depth - depth_tol(r, pf.axis))) fail("FCL's axis shallower than our minimum");
  } else {
    ++t.ambiguous;
    // FCL's answer is the overlap on some axis it tests, no more than 5% above the smallest.
    bool on_some_axis = false;
    for (int k = 0; k < 15; ++k) {
      if (!tested_by_fcl(r, k) || !(r.fcl_o[k] <= kFclFudge * all_fcl.depth + depth_tol(r, k))) continue;
      const bool depth_ok = k >= 6 ? std::abs(fcl.depth - r.fcl_o[k]) <= depth_tol(r, k)
                                   : fcl.depth >= all.depth - depth_tol(r, k) && fcl.depth <= r.o[k] + depth_tol(r, k);
      if (depth_ok && normal_error(r, k, fcl.normal) <= normal_tol(r, k)) {
        on_some_axis = true;
      }
    }
    if (!on_some_axis) {
      fail("near tie: FCL's depth " + num(fcl.depth) + " and normal match no candidate axis; ours " +
           std::to_string(po.axis) + " (" + num(po.depth) + "), FCL's predicted " + std::to_string(pf.axis) + " (" +
           num(r.fcl_o[pf.axis]) + "), true minimum " + std::to_string(all.axis) + " (" + num(all.depth) + ")");
    }
  }
}

/// What a family must exercise: lower bounds on class counts (a family that stops producing them fails).
struct Expectation {
  double min_exact_share;      ///< exact comparisons among the pairs where both report a collision
  int min_skipped = 0;         ///< pairs where a skipped edge pair has the smallest overlap
  int min_skipped_fcl = 0;     ///< ... and FCL reports that axis
  int min_near_edge_wins = 0;  ///< pairs won by a tested edge pair with |a_i x b_j| < 10 kParallelEdgeEpsilon
};

class FclCrossCheck : public ::testing::Test {
 protected:
  static void run(Family family, std::size_t n, unsigned long long seed, const Expectation& expect) {
    Rng rng(seed);
    Tally t;
    for (std::size_t k = 0; k < n; ++k) check(make_pair(family, rng), t);
    std::printf(
        "[fcl cross-check] %-15s pairs %6d | yes/no compared %6d, band %5d | both colliding %6d: exact %6d "
        "(%5.1f%%), FCL clipped %4d, FCL face %5d, ambiguous %5d, skipped edge %4d (FCL on it %4d) | "
        "apart only on a skipped edge %4d | failures %d\n",
        family_name(family), t.pairs, t.flag_compared, t.band, t.both_colliding, t.exact,
        t.both_colliding ? 100.0 * t.exact / t.both_colliding : 0.0, t.clipped, t.fcl_face, t.ambiguous, t.skipped,
        t.skipped_fcl_axis, t.skipped_apart, t.failures);
    std::printf(
        "[fcl cross-check] %-15s exact: max |dd| %.1e L, max |dn| %.1e | max |depth - reference| %.1e L | "
        "skipped: depth error max %.3f eps L (vs FCL %.3f), gap max %.3f eps L | our axis a near-parallel "
        "edge pair %d: max |depth - reference| %.1e L\n",
        family_name(family), t.max_exact_depth, t.max_exact_normal, t.max_ref_depth, t.max_skip_depth, t.max_skip_fcl,
        t.max_skip_gap, t.near_edge_wins, t.max_near_edge_ref);
    EXPECT_EQ(t.failures, 0);
    // The band must stay a band: nearly every yes/no answer is compared.
    EXPECT_GE(t.flag_compared, 0.95 * t.pairs) << family_name(family);
    EXPECT_GE(t.exact, expect.min_exact_share * t.both_colliding) << family_name(family);
    EXPECT_GE(t.skipped, expect.min_skipped) << family_name(family);
    EXPECT_GE(t.skipped_fcl_axis, expect.min_skipped_fcl) << family_name(family);
    EXPECT_GE(t.near_edge_wins, expect.min_near_edge_wins) << family_name(family);
  }
};

// 140k pairs in all. The bounds on the exact share sit a few points below the shares measured with these
// seeds; the other pairs are FCL preferring a face (its 5% handicap on edges), near ties, or FCL's clipped
// face depth.
TEST_F(FclCrossCheck, Shallow) { run(Family::kShallow, 20000, 101, {0.98}); }
TEST_F(FclCrossCheck, General) { run(Family::kGeneral, 20000, 102, {0.80}); }
TEST_F(FclCrossCheck, NearAxisAligned) { run(Family::kAligned, 20000, 103, {0.50}); }
TEST_F(FclCrossCheck, TouchingBand) { run(Family::kTouching, 10000, 104, {0.98}); }
TEST_F(FclCrossCheck, DegenerateParallelEdges) { run(Family::kParallelEdges, 10000, 105, {0.60}); }
TEST_F(FclCrossCheck, Mixed) { run(Family::kMixed, 10000, 106, {0.80}); }
TEST_F(FclCrossCheck, Needles) { run(Family::kNeedle, 10000, 107, {0.96}); }
TEST_F(FclCrossCheck, Plates) { run(Family::kPlate, 10000, 108, {0.94}); }
TEST_F(FclCrossCheck, MillimetreBoxesFarFromTheOrigin) { run(Family::kBoneMm, 10000, 109, {0.95}); }
TEST_F(FclCrossCheck, EdgePairsJustAboveTheParallelEpsilon) {
  run(Family::kEdgesAboveEps, 10000, 110, {0.70, 0, 0, 700});
}
TEST_F(FclCrossCheck, EdgePairsJustBelowTheParallelEpsilon) {
  run(Family::kEdgesBelowEps, 10000, 111, {0.50, 300, 50});
}

TEST(FclCrossCheckCases, FaceContactOfTwoCubes) {
  // Cube of side 2 at the origin, box of side 2 at x = 1.5: overlap 0.5 along +x, as FCL reports it.
  const Obb a{Vector3d::Zero(), Matrix3d::Identity(), Vector3d(1, 1, 1)};
  const Obb b{Vector3d(1.5, 0, 0), Matrix3d::Identity(), Vector3d(1, 1, 1)};
  const FclResult f = fcl_collide(a, b);
  const Contact c = robossis::sat_contact(a, b);
  EXPECT_DOUBLE_EQ(f.depth, 0.5);
  EXPECT_DOUBLE_EQ(c.depth, 0.5);
  EXPECT_EQ(f.normal, Vector3d(1, 0, 0));
  EXPECT_EQ(c.normal, f.normal);
  const FclResult g = fcl_collide(b, a);
  EXPECT_EQ(g.normal, Vector3d(-1, 0, 0));
  EXPECT_EQ(robossis::sat_contact(b, a).normal, g.normal);
}

TEST(FclCrossCheckCases, ReferenceFirstContactIsTheClosedForm) {
  // Unit cube and a cube of half side 0.5 turned 45 degrees about z, approaching along x: first contact
  // when b's corner, sqrt(2)/2 from its centre, reaches a's face: 1 + sqrt(2)/2.
  const Obb a{Vector3d::Zero(), Matrix3d::Identity(), Vector3d(1, 1, 1)};
  const Obb b{Vector3d::Zero(), Eigen::AngleAxisd(M_PI / 4, Vector3d::UnitZ()).toRotationMatrix(),
              Vector3d(0.5, 0.5, 0.5)};
  EXPECT_NEAR(first_contact_distance(a, b, Vector3d::UnitX()), 1.0 + std::sqrt(0.5), 1e-15);
  // Along the diagonal (1, 1, 0) / sqrt(2): a's corner region, a's half width sqrt(2) there plus b's 0.5.
  EXPECT_NEAR(first_contact_distance(a, b, Vector3d(1, 1, 0).normalized()), std::sqrt(2.0) + 0.5, 1e-15);
  // And FCL agrees on either side of it.
  Obb near = b, far = b;
  near.center = Vector3d(1.0 + std::sqrt(0.5) - 1e-9, 0.1, 0.2);
  far.center = Vector3d(1.0 + std::sqrt(0.5) + 1e-9, 0.1, 0.2);
  EXPECT_TRUE(fcl_collide(a, near).colliding);
  EXPECT_FALSE(fcl_collide(a, far).colliding);
}
}  // namespace
