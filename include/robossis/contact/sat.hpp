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
inline constexpr double kParallelEdgeEpsilon = 1e-6;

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

inline constexpr double kParallelEdgeEpsilon2 = kParallelEdgeEpsilon * kParallelEdgeEpsilon;

/// b relative to a in a's axes, and the overlaps of the 15 axes before normalisation.
///   R = R_a^T R_b (R(i, j) = a_i . b_j), t = R_a^T (c_b - c_a), tb = R_b^T (c_b - c_a)
///   face a_i: overlap = ea_i + sum_j |R(i, j)| eb_j - |t_i|
///   face b_j: overlap = eb_j + sum_i ea_i |R(i, j)| - |tb_j|
///   edge L_ij = a_i x b_j, with (i, i1, i2) and (j, j1, j2) cyclic:
///     |L_ij|^2 = R(i1, j)^2 + R(i2, j)^2,   L_ij . (c_b - c_a) = t_i2 R(i1, j) - t_i1 R(i2, j)
///     E_a = ea_i1 |R(i2, j)| + ea_i2 |R(i1, j)|,   E_b = eb_j1 |R(i, j2)| + eb_j2 |R(i, j1)|
///   (E_b uses the cofactor identity of a rotation, so the inputs must be rotations; see kRotationTolerance.)
/// Edge overlaps and projections are scaled by |L_ij|; divide by sqrt(len2) for lengths.
template <class S>
struct SatAxes {
  Matrix3<S> R;
  Vector3<S> t, tb;
  S overlap[15];  ///< faces: lengths; edges: scaled by |L_ij|
  S proj[15];     ///< signed projection of c_b - c_a (edges scaled by |L_ij|)
  S len2[15];     ///< |L|^2: 1 for faces

  Matrix3<S> absR;
  const Vector3<S>& ea;
  const Vector3<S>& eb;

  /// Computes the frame and the six face axes (0-5); compute_edges() adds 6-14.
  SatAxes(const ObbT<S>& a, const ObbT<S>& b) noexcept : ea(a.half_extents), eb(b.half_extents) {
    // Written out by hand: the compiler schedules these 3x3 products better than the generic ones.
    const Matrix3<S>& Ra = a.rotation;
    const Matrix3<S>& Rb = b.rotation;
    const S d[3] = {b.center[0] - a.center[0], b.center[1] - a.center[1], b.center[2] - a.center[2]};
    for (int i = 0; i < 3; ++i) {
      t[i] = Ra(0, i) * d[0] + Ra(1, i) * d[1] + Ra(2, i) * d[2];
      tb[i] = Rb(0, i) * d[0] + Rb(1, i) * d[1] + Rb(2, i) * d[2];
      for (int j = 0; j < 3; ++j) {
        R(i, j) = Ra(0, i) * Rb(0, j) + Ra(1, i) * Rb(1, j) + Ra(2, i) * Rb(2, j);
        absR(i, j) = std::abs(R(i, j));
      }
    }
    for (int i = 0; i < 3; ++i) {
      overlap[i] = ea[i] + absR(i, 0) * eb[0] + absR(i, 1) * eb[1] + absR(i, 2) * eb[2] - std::abs(t[i]);
      proj[i] = t[i];
      overlap[3 + i] = eb[i] + absR(0, i) * ea[0] + absR(1, i) * ea[1] + absR(2, i) * ea[2] - std::abs(tb[i]);
      proj[3 + i] = tb[i];
      len2[i] = len2[3 + i] = S(1);
    }
  }

  [[nodiscard]] bool face_separated() const noexcept {
    bool sep = false;
    for (int k = 0; k < 6; ++k) sep |= overlap[k] < S(0);
    return sep;
  }

  void compute_edges() noexcept {
    for (int i = 0; i < 3; ++i) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
      for (int j = 0; j < 3; ++j) {
        const int j1 = (j + 1) % 3, j2 = (j + 2) % 3, k = 6 + 3 * i + j;
        proj[k] = t[i2] * R(i1, j) - t[i1] * R(i2, j);
        const S ra = ea[i1] * absR(i2, j) + ea[i2] * absR(i1, j);
        const S rb = eb[j1] * absR(i, j2) + eb[j2] * absR(i, j1);
        overlap[k] = ra + rb - std::abs(proj[k]);
        len2[k] = R(i1, j) * R(i1, j) + R(i2, j) * R(i2, j);
      }
    }
  }

  /// After compute_edges(): some tested edge axis separates.
  [[nodiscard]] bool edge_separated() const noexcept {
    bool sep = false;
    for (int k = 6; k < 15; ++k) sep |= (len2[k] >= S(kParallelEdgeEpsilon2)) & (overlap[k] < S(0));
    return sep;
  }

  /// True when NaN or Inf appears anywhere in the inputs: every entry of R, t, tb and both extents enters
  /// the six face overlaps, so their sum is non-finite exactly then (edge overlaps derive from the same).
  [[nodiscard]] bool non_finite() const noexcept {
    return !std::isfinite(overlap[0] + overlap[1] + overlap[2] + overlap[3] + overlap[4] + overlap[5]);
  }
  /// Unit direction of axis k in a's axes (not oriented).
  [[nodiscard]] Vector3<S> local_axis(int k) const noexcept {
    if (k < 3) return Vector3<S>::Unit(k);
    if (k < 6) return R.col(k - 3);
    const int i = (k - 6) / 3, j = (k - 6) % 3, i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    Vector3<S> L = Vector3<S>::Zero();
    L[i1] = -R(i2, j);
    L[i2] = R(i1, j);
    return L / std::sqrt(len2[k]);
  }
};

template <class S>
[[nodiscard]] inline S sign_of(S x) noexcept {
  return x >= S(0) ? S(1) : S(-1);  // a zero projection orients the axis as +L, as FCL does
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
[[nodiscard]] inline Vector3<S> edge_point(const SatAxes<S>& f, const Vector3<S>& ea, const Vector3<S>& eb, int i,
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
  const S denom = f.len2[6 + 3 * i + j];  // = 1 - (a_i . b_j)^2 > 0 for a tested edge axis
  S s = (ad - bij * cd) / denom, u = (bij * ad - cd) / denom;
  s = std::min(ea[i], std::max(-ea[i], s));
  u = std::min(eb[j], std::max(-eb[j], u));
  Vector3<S> qa = pa;
  qa[i] += s;
  return (qa + pb + u * c) / S(2);
}

}  // namespace detail

/// What sat_contact computes besides the flag, depth, normal and axis.
enum class SatOutput : std::uint8_t {
  kWithPoint,    ///< also the contact point estimate (needed for torques); the default
  kDepthNormal,  ///< skip the contact point (point stays zero): depth and normal only
};

/// Boolean overlap test with early exit after the face axes; touching counts as overlapping.
/// Same axes and epsilon as sat_contact, so sat_overlap(a, b) == sat_contact(a, b).colliding.
/// Returns false for non-finite input. Noexcept, no heap.
template <class S>
[[nodiscard]] bool sat_overlap(const ObbT<S>& a, const ObbT<S>& b) noexcept {
  detail::SatAxes<S> f(a, b);
  if (f.face_separated() || f.non_finite()) return false;
  f.compute_edges();
  return !f.edge_separated();
}

/// Full SAT contact between boxes a and b (both expressed in the same frame): colliding flag, depth,
/// normal from a toward b, winning axis and (unless `output` is kDepthNormal) a contact point estimate.
/// Ties keep the lower axis index (as FCL). Noexcept, no heap, no loops over data: O(1).
template <class S>
[[nodiscard]] ContactT<S> sat_contact(const ObbT<S>& a, const ObbT<S>& b,
                                      SatOutput output = SatOutput::kWithPoint) noexcept {
  ContactT<S> out;
  detail::SatAxes<S> f(a, b);
  if (f.non_finite()) {
    out.status = ContactStatus::kNonFiniteInput;
    return out;
  }
  const bool face_sep = f.face_separated();
  if (!face_sep) f.compute_edges();
  if (face_sep || f.edge_separated()) {
    // Report the first separating axis and its gap.
    const int last = face_sep ? 6 : 15;
    for (int k = 0; k < last; ++k) {
      if (f.overlap[k] < S(0) && f.len2[k] >= S(detail::kParallelEdgeEpsilon2)) {
        out.axis = k;
        out.separation = -f.overlap[k] / std::sqrt(f.len2[k]);
        break;
      }
    }
    return out;
  }
  // Minimum of overlap / |L| over the axes without dividing: o_k^2 |L_best|^2 < o_best^2 |L_k|^2 (all
  // o >= 0 here). Strictly smaller replaces, so ties keep the lower index; selects are branch-free.
  S best = f.overlap[0], best_len2 = S(1);
  int axis = 0;
  for (int k = 1; k < 6; ++k) {
    const bool lt = f.overlap[k] < best;
    best = lt ? f.overlap[k] : best;
    axis = lt ? k : axis;
  }
  for (int k = 6; k < 15; ++k) {
    const S o = f.overlap[k], l2 = f.len2[k];
    const bool lt = (l2 >= S(detail::kParallelEdgeEpsilon2)) & (o * o * best_len2 < best * best * l2);
    best = lt ? o : best;
    best_len2 = lt ? l2 : best_len2;
    axis = lt ? k : axis;
  }
  const S l = std::sqrt(best_len2);
  const S s = detail::sign_of(f.proj[axis]);
  const Vector3<S> n_a = s * f.local_axis(axis);
  out.colliding = true;
  out.axis = axis;
  out.depth = best / l;
  out.normal.noalias() = a.rotation * n_a;
  if (output == SatOutput::kDepthNormal) return out;

  const Vector3<S>& ea = a.half_extents;
  const Vector3<S>& eb = b.half_extents;
  if (axis < 3) {
    out.point = a.center + a.rotation * detail::face_point(f.t, f.R, ea, eb, axis, s, out.depth);
  } else if (axis < 6) {
    // Reference box b: a's centre in b's axes is -tb and a's axes are the columns of R^T. b's face that
    // faces a has outward normal -s * e_k.
    out.point = b.center + b.rotation * detail::face_point(Vector3<S>(-f.tb), Matrix3<S>(f.R.transpose()), eb, ea,
                                                           axis - 3, -s, out.depth);
  } else {
    out.point = a.center + a.rotation * detail::edge_point(f, ea, eb, (axis - 6) / 3, (axis - 6) % 3, n_a);
  }
  return out;
}

/// Overlaps of all 15 axes (unit axes; +infinity for a skipped near-parallel edge pair), in the axis
/// numbering above. For diagnostics and cross-checks (e.g. emulating another library's axis choice).
template <class S>
void sat_axis_overlaps(const ObbT<S>& a, const ObbT<S>& b, S (&overlaps)[15]) noexcept {
  detail::SatAxes<S> f(a, b);
  f.compute_edges();
  for (int k = 0; k < 15; ++k) {
    overlaps[k] = f.len2[k] < S(detail::kParallelEdgeEpsilon2) ? std::numeric_limits<S>::infinity()
                                                                : f.overlap[k] / std::sqrt(f.len2[k]);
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
