/// @file
/// Seeded families of box pairs for cross-checks and benchmarks:
/// GENERAL (deep), SHALLOW (just past first contact), ALIGNED (axis permutations with tiny perturbations),
/// TOUCHING (within +-1e-5 L of first contact), PARALLEL_EDGES (exactly parallel edges), MIXED (anything).
/// Box a always sits at the origin with a random rotation; L = sum of all six half extents. Pairs are
/// selected by boxes_overlap_by_projection, never by the solver under test.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "robossis/contact/obb.hpp"
#include "support/random.hpp"

namespace robossis::test {

enum class Family { kGeneral, kShallow, kAligned, kTouching, kParallelEdges, kMixed };

inline std::string family_name(Family f) {
  switch (f) {
    case Family::kGeneral: return "general";
    case Family::kShallow: return "shallow";
    case Family::kAligned: return "aligned";
    case Family::kTouching: return "touching";
    case Family::kParallelEdges: return "parallel_edges";
    case Family::kMixed: return "mixed";
  }
  return "?";
}

struct BoxPair {
  Obb a, b;
  [[nodiscard]] double scale() const { return a.half_extents.sum() + b.half_extents.sum(); }
};

/// One of the 24 proper axis permutations (signed permutation matrices with det +1).
inline Eigen::Matrix3d axis_permutation(int index) {
  static const std::array<Eigen::Matrix3d, 24> perms = [] {
    std::array<Eigen::Matrix3d, 24> out{};
    int n = 0;
    const int p[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& perm : p) {
      for (int signs = 0; signs < 8; ++signs) {
        Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
        for (int r = 0; r < 3; ++r) M(r, perm[r]) = (signs >> r) & 1 ? -1.0 : 1.0;
        if (M.determinant() > 0) out[n++] = M;
      }
    }
    return out;
  }();
  return perms[index % 24];
}

/// Small rotation about a random axis by `angle`.
inline Eigen::Matrix3d perturbation(Rng& rng, double angle) {
  return Eigen::AngleAxisd(angle, unit_vector(rng)).toRotationMatrix();
}

/// Do the boxes overlap? Written independently of the solver under test, so that pair selection does not
/// depend on it: the 8 corners of each box are projected, in long double, on the 15 candidate axes (6 face
/// normals, 9 edge cross products; an edge pair whose cross product is below 1e-12 of |a_i||b_j| is
/// parallel and already covered by the face axes), and the boxes overlap when no axis separates the two
/// corner intervals.
inline bool boxes_overlap_by_projection(const Obb& a, const Obb& b) {
  using V = Eigen::Matrix<long double, 3, 1>;
  auto corners = [](const Obb& o) {
    std::array<V, 8> c{};
    for (int k = 0; k < 8; ++k) {
      V p = o.center.cast<long double>();
      for (int i = 0; i < 3; ++i) {
        const long double s = (k >> i) & 1 ? 1.0L : -1.0L;
        p += s * static_cast<long double>(o.half_extents[i]) * o.rotation.col(i).cast<long double>();
      }
      c[k] = p;
    }
    return c;
  };
  const auto ca = corners(a), cb = corners(b);
  auto separates = [&](const V& axis) {
    constexpr long double inf = std::numeric_limits<long double>::infinity();
    long double lo_a = inf, hi_a = -inf, lo_b = inf, hi_b = -inf;
    for (const V& c : ca) lo_a = std::min(lo_a, axis.dot(c)), hi_a = std::max(hi_a, axis.dot(c));
    for (const V& c : cb) lo_b = std::min(lo_b, axis.dot(c)), hi_b = std::max(hi_b, axis.dot(c));
    return hi_a < lo_b || hi_b < lo_a;
  };
  for (int i = 0; i < 3; ++i) {
    if (separates(a.rotation.col(i).cast<long double>()) || separates(b.rotation.col(i).cast<long double>())) {
      return false;
    }
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const V ai = a.rotation.col(i).cast<long double>(), bj = b.rotation.col(j).cast<long double>();
      const V axis = ai.cross(bj);
      if (axis.norm() <= 1e-12L * ai.norm() * bj.norm()) continue;
      if (separates(axis)) return false;
    }
  }
  return true;
}

inline double log_uniform(Rng& rng, double lo, double hi) { return std::exp(uniform(rng, std::log(lo), std::log(hi))); }

/// Distance along `dir` (from a's centre) at which b, moving inward from far away, first touches a.
inline double first_contact_distance(const Obb& a, Obb b, const Eigen::Vector3d& dir) {
  double inside = 0.0, outside = 2.0 * (a.half_extents.norm() + b.half_extents.norm());
  for (int it = 0; it < 200 && outside - inside > 1e-16 * outside; ++it) {
    const double mid = 0.5 * (inside + outside);
    b.center = a.center + mid * dir;
    (boxes_overlap_by_projection(a, b) ? inside : outside) = mid;
  }
  return 0.5 * (inside + outside);
}

inline Obb random_box(Rng& rng, const Eigen::Matrix3d& R) {
  return {Eigen::Vector3d::Zero(), R, uniform_vector(rng, 0.05, 1.0)};
}

/// A pair of `family`. Overlapping families (general, shallow, aligned, parallel edges) retry until the
/// pair overlaps; touching pairs may be on either side of first contact.
inline BoxPair make_pair(Family family, Rng& rng) {
  for (;;) {
    BoxPair p;
    switch (family) {
      case Family::kGeneral:
      case Family::kMixed: {
        p.a = random_box(rng, uniform_rotation(rng));
        p.b = random_box(rng, uniform_rotation(rng));
        const double range = family == Family::kGeneral ? 1.5 : 2.0;
        p.b.center = uniform_vector(rng, -range, range);
        if (family == Family::kMixed) return p;
        break;
      }
      case Family::kShallow: {
        p.a = random_box(rng, uniform_rotation(rng));
        p.b = random_box(rng, uniform_rotation(rng));
        const Eigen::Vector3d dir = unit_vector(rng);
        const double d0 = first_contact_distance(p.a, p.b, dir);
        const double push =
            log_uniform(rng, 1e-4, 1e-1) * std::min(p.a.half_extents.minCoeff(), p.b.half_extents.minCoeff());
        p.b.center = (d0 - push) * dir;
        break;
      }
      case Family::kAligned: {
        static const double bands[4][2] = {{0, 0}, {1e-12, 1e-9}, {1e-8, 1e-5}, {1e-4, 1e-1}};
        const auto draw = [&] {
          const int band = static_cast<int>(uniform(rng, 0, 4)) % 4;
          const double angle = band == 0 ? 0.0 : log_uniform(rng, bands[band][0], bands[band][1]);
          return Eigen::Matrix3d(axis_permutation(static_cast<int>(uniform(rng, 0, 24))) * perturbation(rng, angle));
        };
        p.a = random_box(rng, draw());
        p.b = random_box(rng, draw());
        p.b.center = uniform_vector(rng, -1.5, 1.5);
        break;
      }
      case Family::kTouching: {
        p.a = random_box(rng, uniform_rotation(rng));
        p.b = random_box(rng, uniform_rotation(rng));
        const Eigen::Vector3d dir = unit_vector(rng);
        const double d0 = first_contact_distance(p.a, p.b, dir);
        p.b.center = (d0 + uniform(rng, -1e-5, 1e-5) * p.scale()) * dir;
        return p;
      }
      case Family::kParallelEdges: {
        // b = a rotated about one of a's axes (so that axis's edges are exactly parallel), sometimes with
        // a perturbation far below the parallel-edge epsilon.
        const Eigen::Matrix3d Ra = uniform_rotation(rng);
        const int axis = static_cast<int>(uniform(rng, 0, 3)) % 3;
        const double angle = uniform(rng, 0, 1) < 0.3 ? 0.0 : uniform(rng, -M_PI, M_PI);
        Eigen::Matrix3d Rb = Ra * Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
        if (uniform(rng, 0, 1) < 0.5) Rb = Rb * perturbation(rng, log_uniform(rng, 1e-15, 1e-12));
        p.a = random_box(rng, Ra);
        p.b = random_box(rng, Rb);
        p.b.center = uniform_vector(rng, -1.5, 1.5);
        break;
      }
    }
    if (boxes_overlap_by_projection(p.a, p.b)) return p;
  }
}

inline std::vector<BoxPair> make_pairs(Family family, std::size_t n, unsigned long long seed) {
  Rng rng(seed);
  std::vector<BoxPair> out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) out.push_back(make_pair(family, rng));
  return out;
}

}  // namespace robossis::test
