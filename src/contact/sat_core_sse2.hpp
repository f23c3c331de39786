/// @file
/// The SSE2 SAT core for double: the portable core's quantities (SatCore<double>) two lanes per register,
/// the same operations in the same order per lane, so the same bits. The x86-64 baseline path, and the one
/// the SIMD builds fall back to for their rare reports. Private to src/contact/; needs ROBOSSIS_SAT_SSE2.
#pragma once

#include <emmintrin.h>

#include <cmath>
#include <limits>

#include "robossis/contact/detail/sat_core.hpp"
#include "robossis/contact/detail/sat_keys.hpp"
#include "robossis/contact/obb.hpp"
#include "sat_math_sse2.hpp"

#include "robossis/contact/detail/sat_attributes_begin.hpp"

namespace robossis::detail {

/// sat_edge_key on two lanes (untested: the mask of lanes with |L|^2 < epsilon^2).
[[nodiscard]] ROBOSSIS_SAT_INLINE __m128d sse2_edge_key(__m128d o, __m128d len2, __m128d untested,
                                                        __m128d inf) noexcept {
  const __m128d q = _mm_mul_pd(_mm_mul_pd(o, o), _mm_div_pd(_mm_set1_pd(1.0), len2));
  const __m128d valid = _mm_andnot_pd(untested, _mm_cmpord_pd(q, q));
  return _mm_or_pd(_mm_and_pd(valid, q), _mm_andnot_pd(valid, inf));
}

/// The SSE2 core for double: two lanes per register, the same operations in the same order per lane as
/// sat_core_portable.
// structure: simd-kernel (the 15 axis tests unrolled in registers; splitting it would spill them)
template <SatCoreMode kMode>
ROBOSSIS_SAT_INLINE void sat_core_sse2(const ObbT<double>& a, const ObbT<double>& b, SatCore<double>& c) noexcept {
  const double* A = a.rotation.data();  // column-major: A[3 i + m] = Ra(m, i)
  const double* B = b.rotation.data();
  const double* ea = a.half_extents.data();
  const double* eb = b.half_extents.data();
  const __m128d sign_mask = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffffLL));
  const auto abs = [&](__m128d x) { return _mm_and_pd(x, sign_mask); };
  const auto add = [](__m128d x, __m128d y) { return _mm_add_pd(x, y); };
  const auto sub = [](__m128d x, __m128d y) { return _mm_sub_pd(x, y); };
  const auto mul = [](__m128d x, __m128d y) { return _mm_mul_pd(x, y); };
  const auto lo = [](__m128d x) { return _mm_cvtsd_f64(x); };
  // Lane broadcasts with pshufd: one non-destructive instruction (unpck*pd needs a copy first).
  const auto dup_lo = [](__m128d x) { return _mm_castsi128_pd(_mm_shuffle_epi32(_mm_castpd_si128(x), 0x44)); };
  const auto dup_hi = [](__m128d x) { return _mm_castsi128_pd(_mm_shuffle_epi32(_mm_castpd_si128(x), 0xEE)); };
  const auto hi = [](__m128d x) { return _mm_cvtsd_f64(_mm_unpackhi_pd(x, x)); };

  const __m128d d01 = _mm_sub_pd(_mm_loadu_pd(b.center.data()), _mm_loadu_pd(a.center.data()));
  const double d2 = b.center[2] - a.center[2];
  const __m128d D0 = dup_lo(d01), D1 = dup_hi(d01), D2 = _mm_set1_pd(d2);
  // Rows m of the first two columns: Am = (Ra(m, 0), Ra(m, 1)), Bm = (Rb(m, 0), Rb(m, 1)).
  const __m128d A0 = _mm_set_pd(A[3], A[0]), A1 = _mm_set_pd(A[4], A[1]), A2 = _mm_set_pd(A[5], A[2]);
  const __m128d B0 = _mm_set_pd(B[3], B[0]), B1 = _mm_set_pd(B[4], B[1]), B2 = _mm_set_pd(B[5], B[2]);
  // Cj = (R(0, j), R(1, j)); R2 = (R(2, 0), R(2, 1)); r22 = R(2, 2).
  const auto col = [&](int j) {
    const __m128d b01 = _mm_loadu_pd(B + 3 * j);
    return add(add(mul(A0, dup_lo(b01)), mul(A1, dup_hi(b01))), mul(A2, _mm_set1_pd(B[3 * j + 2])));
  };
  const __m128d C0 = col(0), C1 = col(1), C2 = col(2);
  const __m128d a67 = _mm_loadu_pd(A + 6);
  const __m128d R2 = add(add(mul(dup_lo(a67), B0), mul(dup_hi(a67), B1)), mul(_mm_set1_pd(A[8]), B2));
  const double r22 = A[6] * B[6] + A[7] * B[7] + A[8] * B[8];
  const __m128d T01 = add(add(mul(A0, D0), mul(A1, D1)), mul(A2, D2));
  const double t2 = A[6] * lo(D0) + A[7] * lo(D1) + A[8] * d2;
  const __m128d TB01 = add(add(mul(B0, D0), mul(B1, D1)), mul(B2, D2));
  const double tb2 = B[6] * lo(D0) + B[7] * lo(D1) + B[8] * d2;
  // Rows 0 and 1 of the first two columns.
  const __m128d Row0 = _mm_unpacklo_pd(C0, C1), Row1 = _mm_unpackhi_pd(C0, C1);
  const __m128d aC0 = abs(C0), aC1 = abs(C1), aC2 = abs(C2), aR2 = abs(R2), aRow0 = abs(Row0), aRow1 = abs(Row1);
  const double ar20 = lo(aR2), ar21 = hi(aR2), ar22 = std::abs(r22), ar02 = lo(aC2), ar12 = hi(aC2);

  const __m128d EA01 = _mm_loadu_pd(ea), EB01 = _mm_loadu_pd(eb);
  const __m128d EA0 = dup_lo(EA01), EA1 = dup_hi(EA01), EA2 = _mm_set1_pd(ea[2]);
  const __m128d EB0 = dup_lo(EB01), EB1 = dup_hi(EB01), EB2 = _mm_set1_pd(eb[2]);
  const __m128d FA = sub(add(add(add(EA01, mul(aC0, EB0)), mul(aC1, EB1)), mul(aC2, EB2)), abs(T01));
  const double fa2 = ea[2] + ar20 * eb[0] + ar21 * eb[1] + ar22 * eb[2] - std::abs(t2);
  const __m128d FB = sub(add(add(add(EB01, mul(aRow0, EA0)), mul(aRow1, EA1)), mul(aR2, EA2)), abs(TB01));
  const double fb2 = eb[2] + ar02 * ea[0] + ar12 * ea[1] + ar22 * ea[2] - std::abs(tb2);

  _mm_storeu_pd(c.R, C0);
  c.R[2] = lo(R2);
  _mm_storeu_pd(c.R + 3, C1);
  c.R[5] = hi(R2);
  _mm_storeu_pd(c.R + 6, C2);
  c.R[8] = r22;
  _mm_storeu_pd(c.t, T01);
  c.t[2] = t2;
  _mm_storeu_pd(c.t + 3, TB01);
  c.t[3 + 2] = tb2;
  _mm_storeu_pd(c.face_overlaps, FA);
  c.face_overlaps[2] = fa2;
  _mm_storeu_pd(c.face_overlaps + 3, FB);
  c.face_overlaps[5] = fb2;

  const __m128d zero = _mm_setzero_pd();
  const __m128d F25 = _mm_set_pd(fb2, fa2);
  if (kMode != SatCoreMode::kAll) {
    // NaN, Inf or beyond the documented range in a face overlap or a projection (not <= is true for NaN).
    const __m128d lim = _mm_set1_pd(kSatMaxMagnitude);
    const __m128d out = _mm_or_pd(_mm_or_pd(_mm_cmpnle_pd(abs(FA), lim), _mm_cmpnle_pd(abs(FB), lim)),
                                  _mm_or_pd(_mm_or_pd(_mm_cmpnle_pd(abs(F25), lim), _mm_cmpnle_pd(abs(T01), lim)),
                                            _mm_cmpnle_sd(abs(_mm_set_sd(t2)), lim)));
    if (_mm_movemask_pd(out)) {
      c.state = SatCore<double>::kNonFinite;
      return;
    }
    if (_mm_movemask_pd(_mm_or_pd(_mm_or_pd(FA, FB), F25))) {  // a sign bit: overlap < 0 (never -0)
      c.state = SatCore<double>::kFaceSeparated;
      return;
    }
  }

  // Edges (i = 0, 1) of column j: R(i1, j) = (R(1, j), R(2, j)), R(i2, j) = (R(2, j), R(0, j)).
  const __m128d T_i1 = _mm_shuffle_pd(T01, _mm_set_sd(t2), 1);  // (t1, t2)
  const __m128d T_i2 = _mm_unpacklo_pd(_mm_set_sd(t2), T01);    // (t2, t0)
  const __m128d EA_i1 = _mm_loadu_pd(ea + 1);                   // (ea1, ea2)
  const __m128d EA_i2 = _mm_unpacklo_pd(EA2, EA01);             // (ea2, ea0)
  const __m128d eps2 = _mm_set1_pd(kParallelEdgeEpsilon2), inf = _mm_set1_pd(std::numeric_limits<double>::infinity());
  // Separation: a tested edge with overlap < 0, read from the sign bit (an overlap is never -0: it is
  // (E_a + E_b) - |p| with E_a + E_b >= +0, and x - x = +0).
  __m128d sep = zero;
  // Key for the minimum search (kContact, sse2_edge_key). Unused (and removed by the compiler) in the
  // other modes.
  const auto edge_pair = [&](__m128d r1, __m128d r2, __m128d t_i1, __m128d t_i2, __m128d ea_i1, __m128d ea_i2,
                             __m128d eb_j1, __m128d ar_j2, __m128d eb_j2, __m128d ar_j1, int slot) {
    const __m128d proj = sub(mul(t_i2, r1), mul(t_i1, r2));
    const __m128d ra = add(mul(ea_i1, abs(r2)), mul(ea_i2, abs(r1)));
    const __m128d rb = add(mul(eb_j1, ar_j2), mul(eb_j2, ar_j1));
    const __m128d ov = sub(add(ra, rb), abs(proj));
    const __m128d len2 = add(mul(r1, r1), mul(r2, r2));
    const __m128d untested = _mm_cmplt_pd(len2, eps2);
    sep = _mm_or_pd(sep, _mm_andnot_pd(untested, ov));
    _mm_storeu_pd(c.edge_overlaps + slot, ov);
    _mm_storeu_pd(c.edge_projections + slot, proj);
    _mm_storeu_pd(c.edge_lengths2 + slot, len2);
    return sse2_edge_key(ov, len2, untested, inf);
  };
  const __m128d X0 = R2, X1 = dup_hi(R2), X2 = _mm_set_sd(r22);  // R(2, j) in the low lane
  const __m128d q0 =
      edge_pair(_mm_shuffle_pd(C0, X0, 1), _mm_unpacklo_pd(X0, C0), T_i1, T_i2, EA_i1, EA_i2, EB1, aC2, EB2, aC1, 0);
  const __m128d q1 =
      edge_pair(_mm_shuffle_pd(C1, X1, 1), _mm_unpacklo_pd(X1, C1), T_i1, T_i2, EA_i1, EA_i2, EB2, aC0, EB0, aC2, 2);
  const __m128d q2 =
      edge_pair(_mm_shuffle_pd(C2, X2, 1), _mm_unpacklo_pd(X2, C2), T_i1, T_i2, EA_i1, EA_i2, EB0, aC1, EB1, aC0, 4);
  // Edges (2, 0) and (2, 1): R(i1, j) = R(0, j), R(i2, j) = R(1, j).
  const __m128d aX2 = _mm_set_sd(ar22);
  const __m128d q3 = edge_pair(Row0, Row1, dup_lo(T01), dup_hi(T01), EA0, EA1, _mm_loadu_pd(eb + 1),
                               _mm_unpacklo_pd(aX2, aR2), _mm_unpacklo_pd(EB2, EB01), _mm_shuffle_pd(aR2, aX2, 1), 6);
  // Edge (2, 2) (slot 8): R(i1, j) = R(0, 2), R(i2, j) = R(1, 2).
  double o8s, l8s;
  {
    const double r1 = lo(C2), r2 = hi(C2), t0 = lo(T01), t1 = hi(T01);
    const double proj = t1 * r1 - t0 * r2;
    const double ra = ea[0] * std::abs(r2) + ea[1] * std::abs(r1);
    const double rb = eb[0] * ar21 + eb[1] * ar20;
    o8s = ra + rb - std::abs(proj);
    l8s = r1 * r1 + r2 * r2;
    c.edge_overlaps[8] = o8s;
    c.edge_projections[8] = proj;
    c.edge_lengths2[8] = l8s;
  }
  const __m128d o8 = _mm_set1_pd(o8s), l8 = _mm_set1_pd(l8s);
  const __m128d untested8 = _mm_cmplt_pd(l8, eps2);
  sep = _mm_or_pd(sep, _mm_andnot_pd(untested8, o8));
  if (kMode == SatCoreMode::kAll) return;
  if (_mm_movemask_pd(sep)) {
    c.state = SatCore<double>::kEdgeSeparated;
    return;
  }
  if (kMode != SatCoreMode::kContact) return;

  // Coded keys (see sat_coded_key; code = axis number) and their minimum, whose low bits name the winner.
  const __m128d q8 = sse2_edge_key(o8, l8, untested8, inf);
  const __m128d big = _mm_set1_pd(std::numeric_limits<double>::max());
  const __m128d clear = _mm_castsi128_pd(_mm_set1_epi64x(~static_cast<long long>((1u << kKeyCodeBits) - 1u)));
  const auto coded = [&](__m128d k, long long lo, long long hi) {  // min(k, max): +inf and NaN give max
    return _mm_or_pd(_mm_and_pd(_mm_min_pd(k, big), clear), _mm_castsi128_pd(_mm_set_epi64x(hi, lo)));
  };
  // Lanes: faces (0, 1), (3, 4), (2, 5); edge slots (0, 3), (1, 4), (2, 5), (6, 7), 8 (both lanes).
  const __m128d cA = coded(mul(FA, FA), 0, 1), cB = coded(mul(FB, FB), 3, 4), c25 = coded(mul(F25, F25), 2, 5);
  const __m128d c0 = coded(q0, 6, 9), c1 = coded(q1, 7, 10), c2 = coded(q2, 8, 11), c3 = coded(q3, 12, 13),
                c8 = coded(q8, 14, 14);
  __m128d km = _mm_min_pd(_mm_min_pd(_mm_min_pd(cA, cB), _mm_min_pd(c25, c8)),
                          _mm_min_pd(_mm_min_pd(c0, c1), _mm_min_pd(c2, c3)));
  km = _mm_min_pd(km, _mm_shuffle_pd(km, km, 1));
  const int w = static_cast<int>(_mm_cvtsi128_si32(_mm_castpd_si128(km)) & ((1 << kKeyCodeBits) - 1));
  const bool face = w < 6;
  const int slot = kEdgeSlot[face ? 0 : w - 6];
  sat_finish<SatSse2Math>(A, B, w, face ? c.face_overlaps[w] : c.edge_overlaps[slot],
                          face ? c.t[w] : c.edge_projections[slot], face ? 1.0 : c.edge_lengths2[slot], c);
}

}  // namespace robossis::detail

#include "robossis/contact/detail/sat_attributes_end.hpp"
