/// @file
/// Box-box contact by the separating-axis theorem (paper section V.B, eq. 3-5 and Algorithm 2).
///
/// The 15 candidate axes are numbered as in FCL's boxBox2, so results can be compared axis by axis:
///   0-2  face normals of a (a's local x, y, z)
///   3-5  face normals of b
///   6-14 edge axes a_i x b_j, index 6 + 3 i + j
/// On every axis the overlap of the two projected intervals is eq. 5 with the extents of eq. 3-4:
///   overlap = E_a + E_b - |L . (c_b - c_a)|,   E = sum_k w_k |L . A_k|.
/// The boxes are separated iff some axis has overlap < 0; touching (overlap 0) counts as colliding, as
/// in FCL. When colliding, depth = the minimum overlap and normal = its axis oriented from a's centre
/// toward b's centre, so the force on b is +k * depth * normal (eq. 6).
///
/// Departures from the paper's Algorithm 2, on purpose:
/// - Edge axes are normalised. The paper uses the raw cross products, whose overlaps are then scaled by
///   |a_i x b_j| and are not lengths; its "smallest overlap" compares incomparable numbers.
/// - Near-parallel edge pairs, |a_i x b_j| < kParallelEdgeEpsilon (the sine of the angle between the
///   edges), are skipped: their axis is undefined at zero and, when nearly parallel, it duplicates
///   directions that the face axes already test. The error this can cause is below ~epsilon * (sum of
///   half extents) in depth, i.e. sub-micrometre for bone-sized boxes.
/// - The paper's `return` at the first separating axis leaves the whole double loop over box pairs, so
///   later pairs are never tested; here each call tests one pair and early exits only for that pair.
/// - The overlaps of edge axes are computed from the actual cross product (not from cofactors of the
///   relative rotation), so they stay accurate when |a_i x b_j| is small and when the rotations are only
///   orthonormal to the 1e-9 validation tolerance.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "robossis/contact/obb.hpp"
#include "robossis/core/types.hpp"

namespace robossis {

/// Edge pairs whose |a_i x b_j| (sine of the angle between the edges) is below this are not tested.
inline constexpr double kParallelEdgeEpsilon = 1e-9;

/// Which kind of feature the winning (or separating) axis belongs to.
enum class SatAxisKind : std::uint8_t {
  kNone,   ///< no axis (non-finite input)
  kFaceA,  ///< face normal of box a (axis 0-2)
  kFaceB,  ///< face normal of box b (axis 3-5)
  kEdge,   ///< edge-edge cross product a_i x b_j (axis 6-14)
};

[[nodiscard]] constexpr SatAxisKind sat_axis_kind(int axis) noexcept {
  return axis < 0 ? SatAxisKind::kNone
                  : axis < 3 ? SatAxisKind::kFaceA : axis < 6 ? SatAxisKind::kFaceB : SatAxisKind::kEdge;
}

enum class ContactStatus : std::uint8_t {
  kOk,               ///< result valid
  kNonFiniteInput,   ///< a centre, rotation or extent was NaN/Inf: not colliding, zero normal
};

/// Result of sat_contact. All vectors are in the frame the two boxes are expressed in.
template <class S>
struct ContactT {
  bool colliding = false;
  S depth = S(0);                            ///< [m] minimum overlap over the unit axes; 0 when not colliding
  Vector3<S> normal = Vector3<S>::Zero();    ///< unit, from a's centre toward b's; zero when not colliding
  Vector3<S> point = Vector3<S>::Zero();     ///< contact point estimate (for torques); zero when not colliding
  S separation = S(0);                       ///< [m] when not colliding: the gap along the separating axis
                                             ///< found (a lower bound on the distance); 0 otherwise
  int axis = -1;                             ///< winning axis (colliding) or separating axis (not), see @file
  ContactStatus status = ContactStatus::kOk;

  [[nodiscard]] SatAxisKind axis_kind() const noexcept { return sat_axis_kind(axis); }
};

using Contact = ContactT<double>;

namespace detail {

/// b relative to a, in a's axes: R = R_a^T R_b (R(i, j) = a_i . b_j), t = R_a^T (c_b - c_a).
template <class S>
struct SatFrame {
  Matrix3<S> R;
  Matrix3<S> absR;
  Vector3<S> t;
  Vector3<S> tb;  ///< t in b's axes: R^T t

  SatFrame(const ObbT<S>& a, const ObbT<S>& b) noexcept
      : R(a.rotation.transpose() * b.rotation), absR(R.cwiseAbs()), t(a.rotation.transpose() * (b.center - a.center)),
        tb(R.transpose() * t) {}
};

/// Raw data of one edge axis L = a_i x b_j (in a's axes, not normalised): overlap and projection are
/// scaled by |L|; len2 = |L|^2.
template <class S>
struct EdgeAxis {
  S overlap;
  S proj;
  S len2;
};

template <class S>
[[nodiscard]] inline EdgeAxis<S> edge_axis(const SatFrame<S>& f, const Vector3<S>& ea, const Vector3<S>& eb, int i,
                                           int j) noexcept {
  const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
  // L = e_i x r_j: L[i] = 0, L[i1] = -R(i2, j), L[i2] = R(i1, j).
  const S L1 = -f.R(i2, j), L2 = f.R(i1, j);
  const S proj = L1 * f.t[i1] + L2 * f.t[i2];
  const S ra = ea[i1] * std::abs(L1) + ea[i2] * std::abs(L2);
  // L . r_k for the two other columns of b, from the cross product itself (L . r_j = 0 exactly).
  const S lb1 = L1 * f.R(i1, j1) + L2 * f.R(i2, j1);
  const S lb2 = L1 * f.R(i1, j2) + L2 * f.R(i2, j2);
  const S rb = eb[j1] * std::abs(lb1) + eb[j2] * std::abs(lb2);
  return {ra + rb - std::abs(proj), proj, L1 * L1 + L2 * L2};
}

template <class S>
[[nodiscard]] inline S sign_of(S x) noexcept {
  return x >= S(0) ? S(1) : S(-1);  // a zero projection orients the axis as +L, as FCL does
}

template <class S>
[[nodiscard]] inline bool finite_input(const ObbT<S>& a, const ObbT<S>& b, const SatFrame<S>& f) noexcept {
  // One sum: NaN or Inf anywhere in the inputs makes it non-finite.
  return std::isfinite(f.R.sum() + f.t.sum() + a.half_extents.sum() + b.half_extents.sum());
}

/// Contact point for a face axis: the reference box owns the face (normal s * e_k in its own axes); the
/// incident box has centre c and axes Q (columns) in the reference box's axes. Every incident corner is
/// weighted by how far it has passed the reference face (max(0, penetration)), after clamping it into the
/// face rectangle; the point lies halfway through the depth. This is continuous in the poses (no jump
/// between corners when faces become parallel), and exact (the patch centre) for parallel faces.
template <class S>
[[nodiscard]] inline Vector3<S> face_point(const Vector3<S>& c, const Matrix3<S>& Q, const Vector3<S>& e_ref,
                                           const Vector3<S>& e_inc, int k, S s, S depth) noexcept {
  const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  const Vector3<S> q0 = Q.col(0) * e_inc[0], q1 = Q.col(1) * e_inc[1], q2 = Q.col(2) * e_inc[2];
  S w_sum = S(0), u_sum = S(0), v_sum = S(0);
  S best_pen = -std::numeric_limits<S>::infinity(), best_u = S(0), best_v = S(0);
  for (int m = 0; m < 8; ++m) {
    const Vector3<S> p = c + ((m & 1) ? q0 : Vector3<S>(-q0)) + ((m & 2) ? q1 : Vector3<S>(-q1)) +
                         ((m & 4) ? q2 : Vector3<S>(-q2));
    const S pen = e_ref[k] - s * p[k];
    const S u = std::min(e_ref[k1], std::max(-e_ref[k1], p[k1]));
    const S v = std::min(e_ref[k2], std::max(-e_ref[k2], p[k2]));
    if (pen > best_pen) {
      best_pen = pen;
      best_u = u;
      best_v = v;
    }
    if (pen > S(0)) {
      w_sum += pen;
      u_sum += pen * u;
      v_sum += pen * v;
    }
  }
  Vector3<S> point;
  point[k] = s * (e_ref[k] - depth / S(2));
  if (w_sum > S(0)) {
    point[k1] = u_sum / w_sum;
    point[k2] = v_sum / w_sum;
  } else {  // touching (depth 0): the deepest corner
    point[k1] = best_u;
    point[k2] = best_v;
  }
  return point;
}

/// Contact point for edge axis a_i x b_j with unit normal n (a's axes, from a toward b): the midpoint of
/// the closest points of the two contacting edges (a's edge furthest along +n, b's furthest along -n),
/// each clamped to its edge.
template <class S>
[[nodiscard]] inline Vector3<S> edge_point(const SatFrame<S>& f, const Vector3<S>& ea, const Vector3<S>& eb, int i,
                                           int j, const Vector3<S>& n) noexcept {
  Vector3<S> pa = Vector3<S>::Zero();
  for (int m = 0; m < 3; ++m)
    if (m != i) pa[m] = ea[m] * sign_of(n[m]);
  Vector3<S> pb = f.t;
  for (int m = 0; m < 3; ++m)
    if (m != j) pb -= eb[m] * sign_of(n.dot(f.R.col(m))) * f.R.col(m);
  const Vector3<S> c = f.R.col(j);
  const Vector3<S> d = pb - pa;
  const S bij = f.R(i, j), ad = d[i], cd = c.dot(d);
  const S denom = S(1) - bij * bij;  // = |a_i x b_j|^2 > 0 for a tested edge axis
  S s = (ad - bij * cd) / denom, u = (bij * ad - cd) / denom;
  s = std::min(ea[i], std::max(-ea[i], s));
  u = std::min(eb[j], std::max(-eb[j], u));
  Vector3<S> qa = pa;
  qa[i] += s;
  return (qa + pb + u * c) / S(2);
}

}  // namespace detail

/// Boolean overlap test with early exit at the first separating axis; touching counts as overlapping.
/// Same axes and epsilon as sat_contact, so sat_overlap(a, b) == sat_contact(a, b).colliding.
/// Returns false for non-finite input. Noexcept, no heap.
template <class S>
[[nodiscard]] bool sat_overlap(const ObbT<S>& a, const ObbT<S>& b) noexcept {
  const detail::SatFrame<S> f(a, b);
  const Vector3<S>& ea = a.half_extents;
  const Vector3<S>& eb = b.half_extents;
  if (!detail::finite_input(a, b, f)) return false;
  for (int i = 0; i < 3; ++i)
    if (ea[i] + f.absR.row(i).dot(eb) - std::abs(f.t[i]) < S(0)) return false;
  for (int j = 0; j < 3; ++j)
    if (eb[j] + f.absR.col(j).dot(ea) - std::abs(f.tb[j]) < S(0)) return false;
  const S eps2 = S(kParallelEdgeEpsilon * kParallelEdgeEpsilon);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const detail::EdgeAxis<S> e = detail::edge_axis(f, ea, eb, i, j);
      if (e.len2 >= eps2 && e.overlap < S(0)) return false;
    }
  }
  return true;
}

/// Full SAT contact between boxes a and b (both expressed in the same frame): colliding flag, depth,
/// normal from a toward b, winning axis, contact point estimate. Ties keep the lower axis index (as FCL).
/// Noexcept, no heap; O(1) (15 axes, early exit when separated).
template <class S>
[[nodiscard]] ContactT<S> sat_contact(const ObbT<S>& a, const ObbT<S>& b) noexcept {
  ContactT<S> out;
  const detail::SatFrame<S> f(a, b);
  const Vector3<S>& ea = a.half_extents;
  const Vector3<S>& eb = b.half_extents;
  if (!detail::finite_input(a, b, f)) {
    out.status = ContactStatus::kNonFiniteInput;
    return out;
  }
  S best = std::numeric_limits<S>::infinity();
  int best_axis = -1;
  for (int i = 0; i < 3; ++i) {
    const S o = ea[i] + f.absR.row(i).dot(eb) - std::abs(f.t[i]);
    if (o < S(0)) {
      out.separation = -o;
      out.axis = i;
      return out;
    }
    if (o < best) {
      best = o;
      best_axis = i;
    }
  }
  for (int j = 0; j < 3; ++j) {
    const S o = eb[j] + f.absR.col(j).dot(ea) - std::abs(f.tb[j]);
    if (o < S(0)) {
      out.separation = -o;
      out.axis = 3 + j;
      return out;
    }
    if (o < best) {
      best = o;
      best_axis = 3 + j;
    }
  }
  // Edge axes: compare o / l < best as o^2 < best^2 l^2 (both sides >= 0), so only the winner needs a
  // square root.
  const S eps2 = S(kParallelEdgeEpsilon * kParallelEdgeEpsilon);
  S best_len2 = S(1), best_proj = S(0);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const detail::EdgeAxis<S> e = detail::edge_axis(f, ea, eb, i, j);
      if (e.len2 < eps2) continue;
      if (e.overlap < S(0)) {
        out.separation = -e.overlap / std::sqrt(e.len2);
        out.axis = 6 + 3 * i + j;
        return out;
      }
      if (e.overlap * e.overlap * best_len2 < best * best * e.len2) {
        best = e.overlap;
        best_len2 = e.len2;
        best_proj = e.proj;
        best_axis = 6 + 3 * i + j;
      }
    }
  }

  out.colliding = true;
  out.axis = best_axis;
  if (best_axis < 3) {
    const int k = best_axis;
    const S s = detail::sign_of(f.t[k]);
    out.depth = best;
    out.normal = s * a.rotation.col(k);
    out.point = a.center + a.rotation * detail::face_point(f.t, f.R, ea, eb, k, s, best);
  } else if (best_axis < 6) {
    const int k = best_axis - 3;
    const S s = detail::sign_of(f.tb[k]);
    out.depth = best;
    out.normal = s * b.rotation.col(k);
    // Reference box b; a's centre in b's axes is -tb and a's axes are the columns of R^T. b's face that
    // faces a has outward normal -s * e_k.
    out.point = b.center + b.rotation * detail::face_point(Vector3<S>(-f.tb), Matrix3<S>(f.R.transpose()), eb, ea,
                                                           k, -s, best);
  } else {
    const int i = (best_axis - 6) / 3, j = (best_axis - 6) % 3;
    const S l = std::sqrt(best_len2);
    const S s = detail::sign_of(best_proj);
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    Vector3<S> n_a = Vector3<S>::Zero();
    n_a[i1] = -f.R(i2, j);
    n_a[i2] = f.R(i1, j);
    n_a *= s / l;
    out.depth = best / l;
    out.normal = a.rotation * n_a;
    out.point = a.center + a.rotation * detail::edge_point(f, ea, eb, i, j, n_a);
  }
  return out;
}

/// Overlaps of all 15 axes (unit axes; +infinity for a skipped near-parallel edge pair), in the axis
/// numbering above. For diagnostics and cross-checks (e.g. emulating another library's axis choice).
template <class S>
void sat_axis_overlaps(const ObbT<S>& a, const ObbT<S>& b, S (&overlaps)[15]) noexcept {
  const detail::SatFrame<S> f(a, b);
  const Vector3<S>& ea = a.half_extents;
  const Vector3<S>& eb = b.half_extents;
  for (int i = 0; i < 3; ++i) overlaps[i] = ea[i] + f.absR.row(i).dot(eb) - std::abs(f.t[i]);
  for (int j = 0; j < 3; ++j) overlaps[3 + j] = eb[j] + f.absR.col(j).dot(ea) - std::abs(f.tb[j]);
  const S eps2 = S(kParallelEdgeEpsilon * kParallelEdgeEpsilon);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const detail::EdgeAxis<S> e = detail::edge_axis(f, ea, eb, i, j);
      overlaps[6 + 3 * i + j] = e.len2 < eps2 ? std::numeric_limits<S>::infinity() : e.overlap / std::sqrt(e.len2);
    }
  }
}

/// Unit direction of axis `axis` (0-14) in the boxes' frame, not oriented; zero for a skipped edge pair.
template <class S>
[[nodiscard]] Vector3<S> sat_axis_direction(const ObbT<S>& a, const ObbT<S>& b, int axis) noexcept {
  if (axis < 0 || axis >= 15) return Vector3<S>::Zero();
  if (axis < 3) return a.rotation.col(axis);
  if (axis < 6) return b.rotation.col(axis - 3);
  const int i = (axis - 6) / 3, j = (axis - 6) % 3;
  const Vector3<S> L = a.rotation.col(i).cross(b.rotation.col(j));
  const S l = L.norm();
  return l < S(kParallelEdgeEpsilon) ? Vector3<S>::Zero() : Vector3<S>(L / l);
}

}  // namespace robossis
