/// @file
/// The portable SAT core: every quantity the separating-axis test needs about a pair of boxes (eq. 3-5),
/// the early exits and the minimum-overlap search, for any scalar type. It is the reference the SSE2 and
/// SIMD cores of the compiled part (src/contact/) reproduce bit for bit. Not a public header.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "robossis/contact/contact_types.hpp"
#include "robossis/contact/detail/sat_keys.hpp"
#include "robossis/contact/obb.hpp"

#include "robossis/contact/detail/sat_attributes_begin.hpp"

namespace robossis::detail {

/// How far a core goes.
enum class SatCoreMode {
  kOverlap,  ///< stop at the first separation (flags only)
  kContact,  ///< also the argmin when colliding
  kAll,      ///< all 15 axes, no early exit, no argmin
};

/// Edge k = 3 i + j (axis 6 + k) is stored at slot kEdgeSlot[k]; slot order (0, 3, 1, 4, 2, 5, 6, 7, 8)
/// is the order in which the SSE2 core produces the edges (pairs (i = 0, 1) per column j, then i = 2), so
/// that it stores them two at a time.
inline constexpr signed char kEdgeSlot[9] = {0, 2, 4, 1, 3, 5, 6, 7, 8};

/// Component tables of the (unnormalised) axes in a's axes: component c of axis k is
/// kAxisSign[k][c] * R[kAxisIndex[k][c]] with R column-major (0-8), 0 (index 9), 1 (index 10). Faces of a:
/// unit vectors; faces of b: columns of R; edge a_i x b_j: L_i = 0, L_i1 = -R(i2, j), L_i2 = R(i1, j).
inline constexpr signed char kAxisIndex[15][3] = {
    {10, 9, 9}, {9, 10, 9}, {9, 9, 10},  // a_0, a_1, a_2
    {0, 1, 2},  {3, 4, 5},  {6, 7, 8},   // b_0, b_1, b_2
    {9, 2, 1},  {9, 5, 4},  {9, 8, 7},   // a_0 x b_j: (0, -R(2, j), R(1, j))
    {2, 9, 0},  {5, 9, 3},  {8, 9, 6},   // a_1 x b_j: (R(2, j), 0, -R(0, j))
    {1, 0, 9},  {4, 3, 9},  {7, 6, 9},   // a_2 x b_j: (-R(1, j), R(0, j), 0)
};
inline constexpr double kAxisSign[15][3] = {
    {1, 1, 1},  {1, 1, 1},  {1, 1, 1},  {1, 1, 1},  {1, 1, 1},  {1, 1, 1},  {1, -1, 1}, {1, -1, 1},
    {1, -1, 1}, {1, 1, -1}, {1, 1, -1}, {1, 1, -1}, {-1, 1, 1}, {-1, 1, 1}, {-1, 1, 1},
};

/// +1 for x >= 0 (a zero projection orients the axis as +L, as FCL does), -1 for x < 0; branch-free
/// (x + 0 turns -0 into +0). Finite x only.
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE S sign_of(S x) noexcept {
  return std::copysign(S(1), x + S(0));
}

/// Everything the SAT needs about a pair, computed by a core:
///   R = R_a^T R_b (R(i, j) = a_i . b_j), t = R_a^T (c_b - c_a), tb = R_b^T (c_b - c_a)
///   face a_i: overlap = ea_i + sum_j |R(i, j)| eb_j - |t_i|
///   face b_j: overlap = eb_j + sum_i ea_i |R(i, j)| - |tb_j|
///   edge L_ij = a_i x b_j, with (i, i1, i2) and (j, j1, j2) cyclic:
///     |L_ij|^2 = R(i1, j)^2 + R(i2, j)^2,   L_ij . (c_b - c_a) = t_i2 R(i1, j) - t_i1 R(i2, j)
///     E_a = ea_i1 |R(i2, j)| + ea_i2 |R(i1, j)|,   E_b = eb_j1 |R(i, j2)| + eb_j2 |R(i, j1)|
///   (E_b uses the cofactor identity of a rotation, so the inputs must be rotations; see kRotationTolerance.)
///   Edge overlaps and projections are scaled by |L_ij|; divide by sqrt(|L_ij|^2) for lengths.
/// Every quantity is evaluated in the same order by the portable, SSE2 and SIMD cores (SatCoreSimd in
/// src/contact/ is the SIMD cores' layout of the same quantities), so all give the same bits.
template <class S>
struct SatCore {
  /// kNonFinite: NaN / Inf in the input, or a pair outside the documented range (sat_out_of_range).
  enum State : int { kColliding, kNonFinite, kFaceSeparated, kEdgeSeparated };
  S R[9];              ///< column-major: R[3 j + i] = R(i, j)
  S t[6];              ///< t (0-2), then tb (3-5): the projections of the centre offset on the face axes
  S face_overlaps[6];  ///< overlaps of axes 0-5 (lengths)
  /// The edges by slot (kEdgeSlot): overlap, projection of the centre offset on L, and |L|^2.
  S edge_overlaps[9], edge_projections[9], edge_lengths2[9];
  // kContact, colliding: the winner (sat_finish), the sign that oriented its axis from a toward b, its
  // |L|^2 (1 for faces), the depth and the unit normal in the boxes' frame.
  int axis = -1;
  S axis_sign, axis_length2;
  S contact_depth, contact_normal[3];
  int state = kColliding;

  // What sat_contact_from_core reads; SatCoreSimd has the same functions over its own layout.
  [[nodiscard]] S face_overlap(int k) const noexcept { return face_overlaps[k]; }  ///< axis k < 6
  /// Overlap and |L|^2 of edge k = 3 i + j (axis 6 + k).
  [[nodiscard]] S edge_overlap(int k) const noexcept { return edge_overlaps[kEdgeSlot[k]]; }
  [[nodiscard]] S edge_length2(int k) const noexcept { return edge_lengths2[kEdgeSlot[k]]; }
  [[nodiscard]] const S* offset_in_a() const noexcept { return t; }      ///< t (3 values)
  [[nodiscard]] const S* offset_in_b() const noexcept { return t + 3; }  ///< tb (3 values)
  [[nodiscard]] S depth() const noexcept { return contact_depth; }
  [[nodiscard]] const S* normal() const noexcept { return contact_normal; }
  /// kContact, colliding: depth + ((n_0 + n_1) + n_2) is finite (false only for junk input, whose
  /// results overflow; one test so that no NaN or Inf reaches a force).
  [[nodiscard]] bool result_finite() const noexcept {
    return std::isfinite(contact_depth + ((contact_normal[0] + contact_normal[1]) + contact_normal[2]));
  }
};

/// kSatMaxMagnitude for double; 1e15 for float (whose squares overflow beyond 1.8e19).
template <class S>
[[nodiscard]] constexpr S sat_max_magnitude() noexcept {
  return std::is_same_v<S, double> ? S(kSatMaxMagnitude) : S(1e15);
}

/// True when one of the six face overlaps or the three components of t is NaN, Inf or beyond
/// +-sat_max_magnitude() (the documented range, see kSatMaxMagnitude). Every entry of R, t, tb and both
/// extents enters the overlaps, so this catches NaN/Inf anywhere in the inputs; edge overlaps derive from
/// the same values. |t| = |c_b - c_a| and overlap + |t| >= each extent bound the rest.
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE bool sat_out_of_range(const S* face_overlaps, const S* t) noexcept {
  bool out = false;
  for (int k = 0; k < 6; ++k) out |= !(std::abs(face_overlaps[k]) <= sat_max_magnitude<S>());
  for (int k = 0; k < 3; ++k) out |= !(std::abs(t[k]) <= sat_max_magnitude<S>());
  return out;
}

/// Depth and normal of the winning axis w, from its overlap, projection (its sign orients the axis from a
/// toward b) and |L|^2 (1 for faces): with r = sqrt(1 / |L|^2), depth = overlap r and normal =
/// L sign(projection) r, L taken from the inputs (a column of R_a or R_b, or the cross product a_i x b_j),
/// so a face normal is exactly a column of the input rotation (r = 1). r from 1 / |L|^2 (the edge key's
/// reciprocal) lets the SIMD cores take it for every edge off the critical path: after the minimum search
/// only multiplications are left. Each product adds at most one rounding (depth within 2 ulp of
/// overlap / |L|). A, B: the rotations, column-major. Math supplies the square root (SatPortableMath or
/// the SSE2 one, same bits). The SIMD cores do the same operations in vector registers.
template <class Math, class S>
ROBOSSIS_SAT_INLINE void sat_finish(const S* A, const S* B, int w, S overlap, S projection, S length2,
                                    SatCore<S>& c) noexcept {
  const S r = Math::sqrt(S(1) / length2);
  const S sgn = sign_of(projection);
  const S f = sgn * r;
  const S* col = (w < 3 ? A : B) + 3 * (w % 3);  // the face axis (valid memory for any w)
  const int i = w < 6 ? 0 : (w - 6) / 3, j = w < 6 ? 0 : (w - 6) % 3;
  const S* ai = A + 3 * i;
  const S* bj = B + 3 * j;
  const S cross[3] = {ai[1] * bj[2] - ai[2] * bj[1], ai[2] * bj[0] - ai[0] * bj[2], ai[0] * bj[1] - ai[1] * bj[0]};
  for (int m = 0; m < 3; ++m) c.contact_normal[m] = (w < 6 ? col[m] : cross[m]) * f;
  c.axis = w;
  c.contact_depth = overlap * r;
  c.axis_sign = sgn;
  c.axis_length2 = length2;
}

/// The portable core. The minimum-overlap search, for colliding pairs (all overlaps >= 0): the lowest axis
/// in 0-14 with the smallest key (sat_face_key, sat_edge_key) on the squared overlap per unit length,
/// compared as coded keys (sat_coded_key). Comparing the rounded, coded keys instead of the overlaps can
/// differ from comparing exact lengths only where two axes agree to about 1e-14 relative (then the lower
/// axis wins, and the depths differ by about that much). The SIMD cores take the minimum of the coded keys
/// without branches and read the winner from its low bits.
template <SatCoreMode kMode, class Math, class S>
ROBOSSIS_SAT_INLINE void sat_core_portable(const ObbT<S>& a, const ObbT<S>& b, SatCore<S>& c) noexcept {
  const Matrix3<S>& Ra = a.rotation;
  const Matrix3<S>& Rb = b.rotation;
  const S* ea = a.half_extents.data();
  const S* eb = b.half_extents.data();
  const S d[3] = {b.center[0] - a.center[0], b.center[1] - a.center[1], b.center[2] - a.center[2]};
  S absR[9];
  for (int i = 0; i < 3; ++i) {
    c.t[i] = Ra(0, i) * d[0] + Ra(1, i) * d[1] + Ra(2, i) * d[2];
    c.t[3 + i] = Rb(0, i) * d[0] + Rb(1, i) * d[1] + Rb(2, i) * d[2];
    for (int j = 0; j < 3; ++j) {
      c.R[3 * j + i] = Ra(0, i) * Rb(0, j) + Ra(1, i) * Rb(1, j) + Ra(2, i) * Rb(2, j);
      absR[3 * j + i] = std::abs(c.R[3 * j + i]);
    }
  }
  for (int i = 0; i < 3; ++i) {
    c.face_overlaps[i] = ea[i] + absR[i] * eb[0] + absR[3 + i] * eb[1] + absR[6 + i] * eb[2] - std::abs(c.t[i]);
    c.face_overlaps[3 + i] =
        eb[i] + absR[3 * i] * ea[0] + absR[3 * i + 1] * ea[1] + absR[3 * i + 2] * ea[2] - std::abs(c.t[3 + i]);
  }
  if (kMode != SatCoreMode::kAll) {
    if (sat_out_of_range(c.face_overlaps, c.t)) {
      c.state = SatCore<S>::kNonFinite;
      return;
    }
    bool sep = false;
    for (int k = 0; k < 6; ++k) sep |= c.face_overlaps[k] < S(0);
    if (sep) {
      c.state = SatCore<S>::kFaceSeparated;
      return;
    }
  }
  bool sep = false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3, slot = kEdgeSlot[3 * i + j];
      const S r1 = c.R[3 * j + i1], r2 = c.R[3 * j + i2];
      const S proj = c.t[i2] * r1 - c.t[i1] * r2;
      const S ra = ea[i1] * absR[3 * j + i2] + ea[i2] * absR[3 * j + i1];
      const S rb = eb[j1] * absR[3 * j2 + i] + eb[j2] * absR[3 * j1 + i];
      c.edge_overlaps[slot] = ra + rb - std::abs(proj);
      c.edge_projections[slot] = proj;
      c.edge_lengths2[slot] = r1 * r1 + r2 * r2;
      sep |= (c.edge_lengths2[slot] >= S(kParallelEdgeEpsilon2)) & std::signbit(c.edge_overlaps[slot]);
    }
  }
  if (kMode == SatCoreMode::kAll) return;
  if (sep) {
    c.state = SatCore<S>::kEdgeSeparated;
    return;
  }
  if (kMode != SatCoreMode::kContact) return;
  // The winner: the smallest coded key (code = axis number; see sat_coded_key).
  S best = sat_coded_key(sat_face_key(c.face_overlaps[0]), 0u);
  for (int k = 1; k < 6; ++k) best = std::min(best, sat_coded_key(sat_face_key(c.face_overlaps[k]), unsigned(k)));
  for (int k = 0; k < 9; ++k) {
    const int slot = kEdgeSlot[k];
    best = std::min(best, sat_coded_key(sat_edge_key(c.edge_overlaps[slot], c.edge_lengths2[slot]), unsigned(6 + k)));
  }
  const int w = sat_key_code(best);
  const int slot = kEdgeSlot[w < 6 ? 0 : w - 6];
  const bool face = w < 6;
  sat_finish<Math>(a.rotation.data(), b.rotation.data(), w, face ? c.face_overlaps[w] : c.edge_overlaps[slot],
                   face ? c.t[w] : c.edge_projections[slot], face ? S(1) : c.edge_lengths2[slot], c);
}

}  // namespace robossis::detail

#include "robossis/contact/detail/sat_attributes_end.hpp"
