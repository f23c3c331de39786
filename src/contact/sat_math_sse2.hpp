/// @file
/// SatSse2Math: the helpers the generic SAT code (sat_finish, sat_edge_point, sat_contact_from_core) takes
/// as its Math parameter, in SSE2 for double: the operations of SatPortableMath in the same order, so the
/// same bits. The SSE2 and SIMD paths use it. Private to src/contact/; needs ROBOSSIS_SAT_SSE2.
#pragma once

#include <emmintrin.h>

#include <limits>

#include "robossis/core/types.hpp"

#include "robossis/contact/detail/sat_attributes_begin.hpp"

namespace robossis::detail {

struct SatSse2Math {
  /// std::sqrt without the errno branch for negative input (callers pass x >= 0).
  [[nodiscard]] static ROBOSSIS_SAT_INLINE double sqrt(double x) noexcept {
    const __m128d v = _mm_set_sd(x);
    return _mm_cvtsd_f64(_mm_sqrt_sd(v, v));
  }
  /// x when keep, else +0, with a mask instead of a branch.
  [[nodiscard]] static ROBOSSIS_SAT_INLINE double keep_if(bool keep, double x) noexcept {
    return _mm_cvtsd_f64(_mm_and_pd(_mm_castsi128_pd(_mm_set1_epi64x(-static_cast<long long>(keep))), _mm_set_sd(x)));
  }
  /// portable_face_point in SSE2: the two in-face components (k1, k2) share a register, the normal
  /// component k is duplicated in both lanes (so the weights need no broadcast). Same operations per value.
  [[nodiscard]] static ROBOSSIS_SAT_INLINE Vector3<double> face_point(const double* c, const double* q, int q_row,
                                                                      int q_col, const double* e_ref,
                                                                      const double* e_inc, int k, double s,
                                                                      double depth) noexcept {
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    __m128d K[3], UV[3];
    for (int m = 0; m < 3; ++m) {
      const __m128d e = _mm_set1_pd(e_inc[m]);
      K[m] = _mm_mul_pd(_mm_set1_pd(q[k * q_row + m * q_col]), e);
      UV[m] = _mm_mul_pd(_mm_set_pd(q[k2 * q_row + m * q_col], q[k1 * q_row + m * q_col]), e);
    }
    // Corner m (bit b of m: sign of offset b) = ((c + +-q0) + +-q1) + +-q2, shared through a sum tree.
    const __m128d ck = _mm_set1_pd(c[k]), cuv = _mm_set_pd(c[k2], c[k1]);
    const __m128d k1s[2] = {_mm_sub_pd(ck, K[0]), _mm_add_pd(ck, K[0])};
    const __m128d uv1[2] = {_mm_sub_pd(cuv, UV[0]), _mm_add_pd(cuv, UV[0])};
    __m128d k2s[4], uv2[4];
    for (int m = 0; m < 4; ++m) {
      k2s[m] = (m & 2) ? _mm_add_pd(k1s[m & 1], K[1]) : _mm_sub_pd(k1s[m & 1], K[1]);
      uv2[m] = (m & 2) ? _mm_add_pd(uv1[m & 1], UV[1]) : _mm_sub_pd(uv1[m & 1], UV[1]);
    }
    // pen = e_k - s * p_k (s = +-1: a sign flip), w = max(0, pen), (u, v) clamped into the face.
    const __m128d flip = _mm_and_pd(_mm_set1_pd(s), _mm_set1_pd(-0.0));
    const __m128d ek = _mm_set1_pd(e_ref[k]), euv = _mm_set_pd(e_ref[k2], e_ref[k1]);
    const __m128d neg_euv = _mm_xor_pd(euv, _mm_set1_pd(-0.0));
    const __m128d zero = _mm_setzero_pd();
    __m128d w_sum = zero, uv_sum = zero;
    for (int m = 0; m < 8; ++m) {
      const __m128d pk = (m & 4) ? _mm_add_pd(k2s[m & 3], K[2]) : _mm_sub_pd(k2s[m & 3], K[2]);
      const __m128d puv = (m & 4) ? _mm_add_pd(uv2[m & 3], UV[2]) : _mm_sub_pd(uv2[m & 3], UV[2]);
      const __m128d w = _mm_max_pd(_mm_sub_pd(ek, _mm_xor_pd(pk, flip)), zero);
      w_sum = _mm_add_pd(w_sum, w);
      uv_sum = _mm_add_pd(uv_sum, _mm_mul_pd(w, _mm_min_pd(_mm_max_pd(puv, neg_euv), euv)));
    }
    Vector3<double> point;
    point[k] = s * (e_ref[k] - depth / 2.0);
    if (_mm_comigt_sd(w_sum, zero)) {
      const __m128d uv = _mm_div_pd(uv_sum, w_sum);
      point[k1] = _mm_cvtsd_f64(uv);
      point[k2] = _mm_cvtsd_f64(_mm_unpackhi_pd(uv, uv));
    } else {  // touching (depth 0): the deepest corner (the first one of the deepest)
      double best_pen = -std::numeric_limits<double>::infinity(), best_u = 0.0, best_v = 0.0;
      for (int m = 0; m < 8; ++m) {
        const __m128d pk = (m & 4) ? _mm_add_pd(k2s[m & 3], K[2]) : _mm_sub_pd(k2s[m & 3], K[2]);
        const __m128d puv = (m & 4) ? _mm_add_pd(uv2[m & 3], UV[2]) : _mm_sub_pd(uv2[m & 3], UV[2]);
        const double pen = _mm_cvtsd_f64(_mm_sub_pd(ek, _mm_xor_pd(pk, flip)));
        if (pen > best_pen) {
          const __m128d uv = _mm_min_pd(_mm_max_pd(puv, neg_euv), euv);
          best_pen = pen;
          best_u = _mm_cvtsd_f64(uv);
          best_v = _mm_cvtsd_f64(_mm_unpackhi_pd(uv, uv));
        }
      }
      point[k1] = best_u;
      point[k2] = best_v;
    }
    return point;
  }
};

}  // namespace robossis::detail

#include "robossis/contact/detail/sat_attributes_end.hpp"
