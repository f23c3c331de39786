/// @file
/// The contact point estimates of the SAT (the point sat_contact reports for torques), in portable C++,
/// and SatPortableMath, the set of helpers the portable path passes to the generic code. Not a public
/// header.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "robossis/contact/detail/sat_core.hpp"
#include "robossis/core/types.hpp"

#include "robossis/contact/detail/sat_attributes_begin.hpp"

namespace robossis::detail {

/// Contact point for a face axis: the reference box owns the face (normal s * e_k in its own axes); the
/// incident box has centre c and axes Q (columns) in the reference box's axes. Every incident corner is
/// weighted by how far it has passed the reference face (max(0, penetration)), after clamping it into the
/// face rectangle; the point lies halfway through the depth. This is continuous in the poses (no jump
/// between corners when faces become parallel), and exact (the patch centre) for parallel faces.
/// Q is given as Q(r, col) = q[r * q_row + col * q_col], so R and R^T share the code.
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE Vector3<S> portable_face_point(const S* c, const S* q, int q_row, int q_col,
                                                                 const S* e_ref, const S* e_inc, int k, S s,
                                                                 S depth) noexcept {
  const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  // Rows k, k1, k2 of Q scaled by the incident extents (the corner offsets along the three components).
  S qk[3], qu[3], qv[3];
  for (int m = 0; m < 3; ++m) {
    qk[m] = q[k * q_row + m * q_col] * e_inc[m];
    qu[m] = q[k1 * q_row + m * q_col] * e_inc[m];
    qv[m] = q[k2 * q_row + m * q_col] * e_inc[m];
  }
  // Corner m (bit b of m: sign of offset b) = ((c + +-q0) + +-q1) + +-q2, shared through a sum tree.
  S pk[8], pu[8], pv[8];
  {
    S k1s[2], u1[2], v1[2];
    for (int b0 = 0; b0 < 2; ++b0) {
      k1s[b0] = c[k] + (b0 ? qk[0] : -qk[0]);
      u1[b0] = c[k1] + (b0 ? qu[0] : -qu[0]);
      v1[b0] = c[k2] + (b0 ? qv[0] : -qv[0]);
    }
    S k2s[4], u2[4], v2[4];
    for (int m = 0; m < 4; ++m) {
      const bool b1 = (m & 2) != 0;
      k2s[m] = k1s[m & 1] + (b1 ? qk[1] : -qk[1]);
      u2[m] = u1[m & 1] + (b1 ? qu[1] : -qu[1]);
      v2[m] = v1[m & 1] + (b1 ? qv[1] : -qv[1]);
    }
    for (int m = 0; m < 8; ++m) {
      const bool b2 = (m & 4) != 0;
      pk[m] = k2s[m & 3] + (b2 ? qk[2] : -qk[2]);
      pu[m] = u2[m & 3] + (b2 ? qu[2] : -qu[2]);
      pv[m] = v2[m & 3] + (b2 ? qv[2] : -qv[2]);
    }
  }
  const S ek = e_ref[k], eu = e_ref[k1], ev = e_ref[k2];
  S w_sum = S(0), u_sum = S(0), v_sum = S(0);
  for (int m = 0; m < 8; ++m) {
    const S pen = ek - s * pk[m];
    const S w = pen > S(0) ? pen : S(0);
    const S u = std::min(eu, std::max(-eu, pu[m]));
    const S v = std::min(ev, std::max(-ev, pv[m]));
    w_sum += w;
    u_sum += w * u;
    v_sum += w * v;
  }
  Vector3<S> point;
  point[k] = s * (ek - depth / S(2));
  if (w_sum > S(0)) {
    point[k1] = u_sum / w_sum;
    point[k2] = v_sum / w_sum;
  } else {  // touching (depth 0): the deepest corner (the first one of the deepest)
    S best_pen = -std::numeric_limits<S>::infinity(), best_u = S(0), best_v = S(0);
    for (int m = 0; m < 8; ++m) {
      const S pen = ek - s * pk[m];
      if (pen > best_pen) {
        best_pen = pen;
        best_u = std::min(eu, std::max(-eu, pu[m]));
        best_v = std::min(ev, std::max(-ev, pv[m]));
      }
    }
    point[k1] = best_u;
    point[k2] = best_v;
  }
  return point;
}

/// The helpers the generic code (sat_finish, sat_edge_point, sat_contact_from_core) takes as its Math
/// parameter, in portable C++. The SSE2 and SIMD paths pass SatSse2Math (src/contact/), the same operations
/// in SSE2 registers and the same bits. A parameter rather than overloads so that which helpers a path uses
/// does not depend on what happens to be declared before the generic code.
struct SatPortableMath {
  template <class S>
  [[nodiscard]] static ROBOSSIS_SAT_INLINE S sqrt(S x) noexcept {
    return std::sqrt(x);
  }
  /// x when keep, else +0 (branch-free where the compiler can).
  template <class S>
  [[nodiscard]] static ROBOSSIS_SAT_INLINE S keep_if(bool keep, S x) noexcept {
    return keep ? x : S(0);
  }
  template <class S>
  [[nodiscard]] static ROBOSSIS_SAT_INLINE Vector3<S> face_point(const S* c, const S* q, int q_row, int q_col,
                                                                 const S* e_ref, const S* e_inc, int k, S s,
                                                                 S depth) noexcept {
    return portable_face_point(c, q, q_row, q_col, e_ref, e_inc, k, s, depth);
  }
};

/// Contact point for edge axis a_i x b_j with unit normal n (a's axes, from a toward b): the midpoint of
/// the closest points of the two contacting edges (a's edge furthest along +n, b's furthest along -n),
/// each clamped to its edge. R is the relative rotation (column-major), t = R_a^T (c_b - c_a).
template <class Math, class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE Vector3<S> sat_edge_point(const S* R, const S* t, S length2, const S* ea, const S* eb,
                                                            int i, int j, const S* n) noexcept {
  S pa[3], pb[3] = {t[0], t[1], t[2]};
  for (int m = 0; m < 3; ++m) pa[m] = Math::keep_if(m != i, ea[m] * sign_of(n[m]));
  for (int m = 0; m < 3; ++m) {
    const S* col = R + 3 * m;
    const S g = eb[m] * sign_of(n[0] * col[0] + n[1] * col[1] + n[2] * col[2]);
    for (int r = 0; r < 3; ++r) pb[r] -= Math::keep_if(m != j, g * col[r]);  // x - (+0) == x
  }
  const S* c = R + 3 * j;
  const S d[3] = {pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]};
  const S bij = c[i], ad = d[i], cd = c[0] * d[0] + c[1] * d[1] + c[2] * d[2];
  const S denom = length2;  // = 1 - (a_i . b_j)^2 > 0 for a tested edge axis
  S s = (ad - bij * cd) / denom, u = (bij * ad - cd) / denom;
  s = std::min(ea[i], std::max(-ea[i], s));
  u = std::min(eb[j], std::max(-eb[j], u));
  Vector3<S> p;
  // pa[m] != 0 for m != i (extents > 0), so adding +0 there changes nothing.
  for (int r = 0; r < 3; ++r) p[r] = (pa[r] + Math::keep_if(r == i, s) + pb[r] + u * c[r]) / S(2);
  return p;
}

}  // namespace robossis::detail

#include "robossis/contact/detail/sat_attributes_end.hpp"
