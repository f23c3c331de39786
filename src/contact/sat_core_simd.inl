// The SIMD SAT core of one build (see sat_core_simd.hpp). Deliberately without include guard: each of
// sat_simd_avx2.cpp and sat_simd_avx512.cpp includes it once, with ROBOSSIS_SAT_SIMD_NS naming the build's
// namespace, ROBOSSIS_SAT_SIMD_TARGET its function attributes and ROBOSSIS_SAT_SIMD_AVX512 whether the
// AVX-512 instructions may be used. A SIMD kernel: its functions are longer than elsewhere, on purpose
// (one register allocation for the whole core). Private to src/contact/.

namespace robossis::detail::ROBOSSIS_SAT_SIMD_NS {

#define ROBOSSIS_SAT_SIMD_FN inline __attribute__((ROBOSSIS_SAT_SIMD_TARGET, always_inline))

ROBOSSIS_SAT_SIMD_FN __m256d simd_abs(__m256d x) noexcept {
  return _mm256_and_pd(x, _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL)));
}
/// Lane i <- lane (i + 1) % 3 (lane 3 kept).
ROBOSSIS_SAT_SIMD_FN __m256d simd_next(__m256d x) noexcept { return _mm256_permute4x64_pd(x, _MM_SHUFFLE(3, 0, 2, 1)); }
/// Lane i <- lane (i + 2) % 3 (lane 3 kept).
ROBOSSIS_SAT_SIMD_FN __m256d simd_prev(__m256d x) noexcept { return _mm256_permute4x64_pd(x, _MM_SHUFFLE(3, 1, 0, 2)); }
/// Minimum of lanes 0-2 of coded keys (all of them >= +0, so they order as their bit patterns).
#if ROBOSSIS_SAT_SIMD_AVX512
// As unsigned 64-bit integers (vpminuq: one cycle, where vminpd takes two).
ROBOSSIS_SAT_SIMD_FN __m256d simd_min(__m256d x, __m256d y) noexcept {
  return _mm256_castsi256_pd(_mm256_min_epu64(_mm256_castpd_si256(x), _mm256_castpd_si256(y)));
}
ROBOSSIS_SAT_SIMD_FN double simd_min3(__m256d x) noexcept {  // min(min(lane 0, lane 1), lane 2): lane 3 left out
  const __m128i lo = _mm256_castsi256_si128(_mm256_castpd_si256(x));
  const __m128i m = _mm_min_epu64(lo, _mm_unpackhi_epi64(lo, lo));
  return _mm_cvtsd_f64(_mm_castsi128_pd(_mm_min_epu64(m, _mm256_extracti128_si256(_mm256_castpd_si256(x), 1))));
}
#else
ROBOSSIS_SAT_SIMD_FN __m256d simd_min(__m256d x, __m256d y) noexcept { return _mm256_min_pd(x, y); }
ROBOSSIS_SAT_SIMD_FN double simd_min3(__m256d x) noexcept {  // min(min(lane 0, lane 1), lane 2): lane 3 left out
  const __m128d lo = _mm256_castpd256_pd128(x);
  return _mm_cvtsd_f64(_mm_min_sd(_mm_min_sd(lo, _mm_unpackhi_pd(lo, lo)), _mm256_extractf128_pd(x, 1)));
}
#endif
/// A blendv mask (the sign bit of every lane) set when x < 0: two instructions, no compare.
ROBOSSIS_SAT_SIMD_FN __m256d simd_mask_negative(int x) noexcept {
  return _mm256_castsi256_pd(_mm256_set1_epi64x(static_cast<long long>(x)));
}
/// sat_coded_key of the four lanes of register r: code 3 r + lane, the axis number (lane 3 never wins).
/// The clamp to the largest double turns +inf and NaN into it (vminpd returns its second operand when one
/// is NaN; as unsigned integers every NaN and +inf are above it, and keys are never negative).
#if ROBOSSIS_SAT_SIMD_AVX512
/// Lanes outside `keep` get the largest double (what an untested edge's +inf becomes).
ROBOSSIS_SAT_SIMD_FN __m256d simd_coded(__m256d k, long long r, __mmask8 keep = 0xf) noexcept {
  const __m256i code = _mm256_set_epi64x(3 * r + 3, 3 * r + 2, 3 * r + 1, 3 * r);
  const __m256i clear = _mm256_set1_epi64x(~static_cast<long long>((1u << kKeyCodeBits) - 1u));
  const __m256i big = _mm256_castpd_si256(_mm256_set1_pd(std::numeric_limits<double>::max()));
  return _mm256_castsi256_pd(
      _mm256_ternarylogic_epi64(_mm256_mask_min_epu64(big, keep, _mm256_castpd_si256(k), big), clear, code, 0xEA));
}
#else
ROBOSSIS_SAT_SIMD_FN __m256d simd_coded(__m256d k, long long r) noexcept {
  const __m256i code = _mm256_set_epi64x(3 * r + 3, 3 * r + 2, 3 * r + 1, 3 * r);
  const __m256i clear = _mm256_set1_epi64x(~static_cast<long long>((1u << kKeyCodeBits) - 1u));
  const __m256d big = _mm256_set1_pd(std::numeric_limits<double>::max());
  return _mm256_or_pd(_mm256_and_pd(_mm256_min_pd(k, big), _mm256_castsi256_pd(clear)), _mm256_castsi256_pd(code));
}
#endif
/// Rows of the 3x3 matrix with columns x0, x1, x2 (lanes 0-2).
ROBOSSIS_SAT_SIMD_FN void simd_transpose3(__m256d x0, __m256d x1, __m256d x2, __m256d& r0, __m256d& r1,
                                          __m256d& r2) noexcept {
  const __m256d lo = _mm256_unpacklo_pd(x0, x1);  // (x0[0], x1[0], x0[2], x1[2])
  const __m256d hi = _mm256_unpackhi_pd(x0, x1);  // (x0[1], x1[1], x0[3], x1[3])
  const __m128d x2lo = _mm256_castpd256_pd128(x2);
  r0 = _mm256_insertf128_pd(lo, x2lo, 1);                         // (x0[0], x1[0], x2[0], x2[1])
  r1 = _mm256_insertf128_pd(hi, _mm_unpackhi_pd(x2lo, x2lo), 1);  // (x0[1], x1[1], x2[1], x2[1])
  r2 = _mm256_permute2f128_pd(lo, x2, 0x31);                      // (x0[2], x1[2], x2[2], x2[3])
}

/// Column j of R = Ra^T Rb from the rows RA_m of Ra and column b_j of Rb:
/// R(., j) = (RA_0 Rb(0, j) + RA_1 Rb(1, j)) + RA_2 Rb(2, j) (the portable core's order).
ROBOSSIS_SAT_SIMD_FN __m256d simd_column(__m256d r0, __m256d r1, __m256d r2, const double* bj) noexcept {
  return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(r0, _mm256_broadcast_sd(bj)),
                                     _mm256_mul_pd(r1, _mm256_broadcast_sd(bj + 1))),
                       _mm256_mul_pd(r2, _mm256_broadcast_sd(bj + 2)));
}
/// Edges a_i x b_j of one i, lanes j: w1 = R(i1, .), w2 = R(i2, .) (aw*: their absolute values, aw: of
/// R(i, .)), t1 = t_i1, t2 = t_i2, ea1/ea2 = ea_i1/ea_i2 (broadcast), s1 = w1^2, s2 = w2^2,
/// ebn/ebp = (eb_j1)/(eb_j2) by lane. Stores overlap, projection and |L|^2 (unless length2_out is null),
/// accumulates the separation sign bits of tested lanes into sep, sets inv_len2 = 1 / |L|^2 and returns the
/// coded keys of register r (sat_edge_key, simd_coded).
ROBOSSIS_SAT_SIMD_FN __m256d simd_edge_row(__m256d w1, __m256d w2, __m256d aw, __m256d aw1, __m256d aw2, __m256d t1,
                                           __m256d t2, __m256d ea1, __m256d ea2, __m256d s1, __m256d s2, __m256d ebn,
                                           __m256d ebp, double* overlap_out, double* projection_out,
                                           double* length2_out, __m256d& sep, __m256d& inv_len2, long long r) noexcept {
  const __m256d proj = _mm256_sub_pd(_mm256_mul_pd(t2, w1), _mm256_mul_pd(t1, w2));
  const __m256d ra = _mm256_add_pd(_mm256_mul_pd(ea1, aw2), _mm256_mul_pd(ea2, aw1));
  const __m256d rb = _mm256_add_pd(_mm256_mul_pd(ebn, simd_prev(aw)), _mm256_mul_pd(ebp, simd_next(aw)));
  const __m256d overlap = _mm256_sub_pd(_mm256_add_pd(ra, rb), simd_abs(proj));
  const __m256d len2 = _mm256_add_pd(s1, s2);
#if ROBOSSIS_SAT_SIMD_AVX512
  const __mmask8 tested = _mm256_cmp_pd_mask(len2, _mm256_set1_pd(kParallelEdgeEpsilon2), _CMP_NLT_UQ);
  sep = _mm256_mask_or_pd(sep, tested, sep, overlap);
#else
  const __m256d untested = _mm256_cmp_pd(len2, _mm256_set1_pd(kParallelEdgeEpsilon2), _CMP_LT_OQ);
  sep = _mm256_or_pd(sep, _mm256_andnot_pd(untested, overlap));
#endif
  _mm256_storeu_pd(overlap_out, overlap);
  _mm256_storeu_pd(projection_out, proj);
  if (length2_out != nullptr) _mm256_storeu_pd(length2_out, len2);
  // sat_edge_key: (o * o) * (1 / len2) on tested lanes, +inf on the others; the
  // reciprocal (and r = sqrt of it, the factor of sat_finish) needs only len2, so the divider starts
  // before the overlaps are known.
  inv_len2 = _mm256_div_pd(_mm256_set1_pd(1.0), len2);
  const __m256d q = _mm256_mul_pd(_mm256_mul_pd(overlap, overlap), inv_len2);
  // A NaN key needs no test here: simd_coded's min turns it into the largest double, as sat_coded_key does
  // with sat_edge_key's +inf for it.
#if ROBOSSIS_SAT_SIMD_AVX512
  return simd_coded(q, r, tested);
#else
  return simd_coded(_mm256_blendv_pd(q, _mm256_set1_pd(std::numeric_limits<double>::infinity()), untested), r);
#endif
}

/// The SAT core (modes kOverlap and kContact). Reads four doubles from the columns of the rotations and
/// from the centres and one double before the extents, all inside the Obb (center, rotation,
/// half_extents are contiguous: static_assert in sat_core_simd.hpp).
/// kFull = false (depth + normal output): R and the winner's |L|^2, needed only for the contact point, are
/// not stored.
// structure: simd-kernel (the 15 axis tests unrolled in registers; splitting it would spill them)
template <SatCoreMode kMode, bool kFull = true>
ROBOSSIS_SAT_SIMD_FN void sat_core_simd(const ObbT<double>& a, const ObbT<double>& b, SatCoreSimd& c) noexcept {
  static_assert(kMode != SatCoreMode::kAll, "kAll uses the SSE2 or portable core");
  const double* A = a.rotation.data();  // column-major: A[3 i + m] = Ra(m, i)
  const double* B = b.rotation.data();
  const double* ea = a.half_extents.data();
  const double* eb = b.half_extents.data();

  // Rows of the rotations: RA_m = (Ra(m, 0), Ra(m, 1), Ra(m, 2)).
  __m256d RA0, RA1, RA2, RB0, RB1, RB2;
  simd_transpose3(_mm256_loadu_pd(A), _mm256_loadu_pd(A + 3), _mm256_loadu_pd(A + 6), RA0, RA1, RA2);
  simd_transpose3(_mm256_loadu_pd(B), _mm256_loadu_pd(B + 3), _mm256_loadu_pd(B + 6), RB0, RB1, RB2);
  // Columns of R = Ra^T Rb: C_j = Ra(0, .) Rb(0, j) + Ra(1, .) Rb(1, j) + Ra(2, .) Rb(2, j).
  const __m256d C0 = simd_column(RA0, RA1, RA2, B), C1 = simd_column(RA0, RA1, RA2, B + 3),
                C2 = simd_column(RA0, RA1, RA2, B + 6);
  const __m256d d = _mm256_sub_pd(_mm256_loadu_pd(b.center.data()), _mm256_loadu_pd(a.center.data()));
  const __m256d D0 = _mm256_permute4x64_pd(d, 0x00), D1 = _mm256_permute4x64_pd(d, 0x55),
                D2 = _mm256_permute4x64_pd(d, 0xAA);
  const __m256d T =
      _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(RA0, D0), _mm256_mul_pd(RA1, D1)), _mm256_mul_pd(RA2, D2));
  const __m256d TB =
      _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(RB0, D0), _mm256_mul_pd(RB1, D1)), _mm256_mul_pd(RB2, D2));
  // Rows of R: W_i = (R(i, 0), R(i, 1), R(i, 2)).
  __m256d W0, W1, W2;
  simd_transpose3(C0, C1, C2, W0, W1, W2);
  const __m256d aC0 = simd_abs(C0), aC1 = simd_abs(C1), aC2 = simd_abs(C2);
  const __m256d aW0 = simd_abs(W0), aW1 = simd_abs(W1), aW2 = simd_abs(W2);

  // Extents: (e0, e1, e2, e2) from the double before them (the last entry of the rotation).
  const __m256d EA = _mm256_permute4x64_pd(_mm256_loadu_pd(ea - 1), _MM_SHUFFLE(3, 3, 2, 1));
  const __m256d EB = _mm256_permute4x64_pd(_mm256_loadu_pd(eb - 1), _MM_SHUFFLE(3, 3, 2, 1));
  const __m256d EA0 = _mm256_broadcast_sd(ea), EA1 = _mm256_broadcast_sd(ea + 1), EA2 = _mm256_broadcast_sd(ea + 2);
  const __m256d EB0 = _mm256_broadcast_sd(eb), EB1 = _mm256_broadcast_sd(eb + 1), EB2 = _mm256_broadcast_sd(eb + 2);
  // face a_i: ea_i + sum_j |R(i, j)| eb_j - |t_i|;  face b_j: eb_j + sum_i |R(i, j)| ea_i - |tb_j|.
  const __m256d FA =
      _mm256_sub_pd(_mm256_add_pd(_mm256_add_pd(_mm256_add_pd(EA, _mm256_mul_pd(aC0, EB0)), _mm256_mul_pd(aC1, EB1)),
                                  _mm256_mul_pd(aC2, EB2)),
                    simd_abs(T));
  const __m256d FB =
      _mm256_sub_pd(_mm256_add_pd(_mm256_add_pd(_mm256_add_pd(EB, _mm256_mul_pd(aW0, EA0)), _mm256_mul_pd(aW1, EA1)),
                                  _mm256_mul_pd(aW2, EA2)),
                    simd_abs(TB));

  if (kFull) {
    _mm256_storeu_pd(c.R, C0);  // overlapping stores, in order: lane 3 of each is overwritten by the next
    _mm256_storeu_pd(c.R + 3, C1);
    _mm256_storeu_pd(c.R + 6, C2);
  }
  _mm256_storeu_pd(c.projections, T);  // by axis, in order (see SatCoreSimd)
  _mm256_storeu_pd(c.projections + 3, TB);
  _mm256_storeu_pd(c.overlaps, FA);
  _mm256_storeu_pd(c.overlaps + 3, FB);
  if (kFull) {  // faces: |L|^2 = 1 (before the edges, whose stores overwrite lane 3)
    _mm256_storeu_pd(c.lengths2, _mm256_set1_pd(1.0));
    _mm256_storeu_pd(c.lengths2 + 3, _mm256_set1_pd(1.0));
  }

  // NaN, Inf or beyond the documented range (sat_out_of_range in detail/sat_core.hpp) in a face overlap or a
  // projection (not <= is true for NaN); then separation by a sign bit (an overlap is never -0, see sat_core_sse2.hpp).
  const __m256d lim = _mm256_set1_pd(kSatMaxMagnitude);
  const __m256d out_of_range = _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(simd_abs(FA), lim, _CMP_NLE_UQ),
                                                         _mm256_cmp_pd(simd_abs(FB), lim, _CMP_NLE_UQ)),
                                            _mm256_cmp_pd(simd_abs(T), lim, _CMP_NLE_UQ));
#if ROBOSSIS_SAT_SIMD_AVX512
  if (_mm256_movemask_pd(out_of_range) & 7) {
    c.state = SatCoreSimd::kNonFinite;
    return;
  }
  // A sign bit in lanes 0-2: -0 or negative (vfpclasspd 0x44; NaN and Inf are gone by now).
  if (_mm256_mask_fpclass_pd_mask(0x7, FA, 0x44) | _mm256_mask_fpclass_pd_mask(0x7, FB, 0x44)) {
    c.state = SatCoreSimd::kFaceSeparated;
    return;
  }
#else
  if (_mm256_movemask_pd(out_of_range) & 7) {
    c.state = SatCoreSimd::kNonFinite;
    return;
  }
  if (_mm256_movemask_pd(_mm256_or_pd(FA, FB)) & 7) {
    c.state = SatCoreSimd::kFaceSeparated;
    return;
  }
#endif

  // Edges a_i x b_j, lanes j: r1 = R(i1, j) = W_i1, r2 = R(i2, j) = W_i2;
  //   proj = t_i2 r1 - t_i1 r2, E_a = ea_i1 |r2| + ea_i2 |r1|, E_b = eb_j1 |R(i, j2)| + eb_j2 |R(i, j1)|.
  const __m256d T0 = _mm256_permute4x64_pd(T, 0x00), T1 = _mm256_permute4x64_pd(T, 0x55),
                T2 = _mm256_permute4x64_pd(T, 0xAA);
  const __m256d EBn = simd_next(EB), EBp = simd_prev(EB);  // eb_j1, eb_j2
  const __m256d S0 = _mm256_mul_pd(W0, W0), S1 = _mm256_mul_pd(W1, W1), S2 = _mm256_mul_pd(W2, W2);
  __m256d sep = _mm256_setzero_pd(), I0, I1, I2;
  const __m256d q0 = simd_edge_row(W1, W2, aW0, aW1, aW2, T1, T2, EA1, EA2, S1, S2, EBn, EBp, c.overlaps + 6,
                                   c.projections + 6, kFull ? c.lengths2 + 6 : nullptr, sep, I0, 2);
  const __m256d q1 = simd_edge_row(W2, W0, aW1, aW2, aW0, T2, T0, EA2, EA0, S2, S0, EBn, EBp, c.overlaps + 9,
                                   c.projections + 9, kFull ? c.lengths2 + 9 : nullptr, sep, I1, 3);
  const __m256d q2 = simd_edge_row(W0, W1, aW2, aW0, aW1, T0, T1, EA0, EA1, S0, S1, EBn, EBp, c.overlaps + 12,
                                   c.projections + 12, kFull ? c.lengths2 + 12 : nullptr, sep, I2, 4);
  if (kMode == SatCoreMode::kContact) {
    // Issue the divisions (1 / |L|^2) before the separation branch: the compiler would otherwise sink them
    // below it, and the divider (then the square roots) would start late on the critical path.
    __asm__("" : "+x"(I0), "+x"(I1), "+x"(I2));
  }
  if (_mm256_movemask_pd(sep) & 7) {
    c.state = SatCoreSimd::kEdgeSeparated;
    return;
  }
  if (kMode != SatCoreMode::kContact) return;
  // r = sqrt(1 / |L|^2) of every edge now, in parallel with the minimum search: after it only
  // multiplications are left (sat_finish). Faces: 1.
  _mm256_storeu_pd(c.inverse_lengths, _mm256_set1_pd(1.0));
  _mm256_storeu_pd(c.inverse_lengths + 3, _mm256_set1_pd(1.0));
  _mm256_storeu_pd(c.inverse_lengths + 6, _mm256_sqrt_pd(I0));
  _mm256_storeu_pd(c.inverse_lengths + 9, _mm256_sqrt_pd(I1));
  _mm256_storeu_pd(c.inverse_lengths + 12, _mm256_sqrt_pd(I2));

  // Coded keys (sat_coded_key) with code = axis number (simd_coded); their minimum's low bits are the
  // winning axis w and index overlaps, projections and inverse_lengths.
  const __m256d cA = simd_coded(_mm256_mul_pd(FA, FA), 0), cB = simd_coded(_mm256_mul_pd(FB, FB), 1);
  const int w = sat_key_code(simd_min3(simd_min(simd_min(simd_min(cA, cB), simd_min(q0, q1)), q2)));
  // Branch-free from here: the winner's kind is data (a branch on it would be mispredicted often).
  if (kFull) c.axis_length2 = c.lengths2[w];
  // sat_finish in vector registers: depth = o r, normal = L f with f = sign(p) r = copysign(r, p + 0)
  // (r > 0).
  const __m128d o = _mm_load_sd(c.overlaps + w), r = _mm_load_sd(c.inverse_lengths + w);
  const __m128d f =
      _mm_or_pd(_mm_and_pd(_mm_add_sd(_mm_load_sd(c.projections + w), _mm_setzero_pd()), _mm_set_sd(-0.0)), r);
  const __m128d depth = _mm_mul_sd(o, r);
  // Columns loaded for axis w, 3 times the column index in 4-bit fields of a constant: ai = column 3 w of
  // Ra for a face of a, column i of Ra for edge a_i x b_j; bj = column w - 3 of Rb for a face of b,
  // column j of Rb for an edge. L = ai (w < 3), bj (w < 6) or ai x bj.
  constexpr unsigned long long kI3 = 0x666333000000630ull, kJ3 = 0x630630630630000ull;
  const __m256d ai = _mm256_loadu_pd(A + ((kI3 >> (4 * w)) & 0xf));
  const __m256d bj = _mm256_loadu_pd(B + ((kJ3 >> (4 * w)) & 0xf));
  const __m256d cross =
      _mm256_sub_pd(_mm256_mul_pd(simd_next(ai), simd_prev(bj)), _mm256_mul_pd(simd_prev(ai), simd_next(bj)));
  const __m256d L =
      _mm256_blendv_pd(_mm256_blendv_pd(cross, bj, simd_mask_negative(w - 6)), ai, simd_mask_negative(w - 3));
  const __m256d n = _mm256_mul_pd(L, _mm256_broadcastsd_pd(f));
  // (depth, n0, n1, n2) in one store, the layout of ContactT's depth and normal.
  _mm256_storeu_pd(c.depth_normal, _mm256_blend_pd(_mm256_permute4x64_pd(n, _MM_SHUFFLE(2, 1, 0, 3)),
                                                   _mm256_castpd128_pd256(depth), 0x1));
  // result_finite from the registers: depth + ((n0 + n1) + n2), without the round trip through c.normal.
  const __m128d n01 = _mm256_castpd256_pd128(n);
  const __m128d sum =
      _mm_add_sd(depth, _mm_add_sd(_mm_add_sd(n01, _mm_unpackhi_pd(n01, n01)), _mm256_extractf128_pd(n, 1)));
  c.finite = _mm_comilt_sd(_mm_and_pd(sum, _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffffLL))),
                           _mm_set_sd(std::numeric_limits<double>::infinity()));
  c.axis = w;
  if (kFull) c.axis_sign = _mm_cvtsd_f64(_mm_or_pd(_mm_and_pd(f, _mm_set_sd(-0.0)), _mm_set_sd(1.0)));  // sign_of(p)
}

/// sat_contact on this build, one instance per output (below), so that the depth + normal call carries
/// none of the contact point code.
template <SatOutput kOutput>
[[nodiscard]] ROBOSSIS_SAT_SIMD_FN Contact sat_contact_simd(const Obb& a, const Obb& b) noexcept {
  SatCoreSimd c;
  sat_core_simd<SatCoreMode::kContact, kOutput == SatOutput::kWithPoint>(a, b, c);
  // Depth + normal keeps no edge |L|^2 for the report of an edge separation: the SSE2 core gives it (same
  // bits).
  if (kOutput == SatOutput::kDepthNormal && c.state == SatCoreSimd::kEdgeSeparated) {
    return sat_contact_sse2(a, b, kOutput);
  }
  return sat_contact_from_core<SatSse2Math>(a, b, c, kOutput);
}

// The build's entry points (declared in sat_dispatch.hpp). Out of line by nature: a function with a target
// attribute cannot be inlined into code built for the baseline.
__attribute__((ROBOSSIS_SAT_SIMD_TARGET)) Contact sat_contact_depth_normal(const Obb& a, const Obb& b) noexcept {
  return sat_contact_simd<SatOutput::kDepthNormal>(a, b);
}
__attribute__((ROBOSSIS_SAT_SIMD_TARGET)) Contact sat_contact_with_point(const Obb& a, const Obb& b) noexcept {
  return sat_contact_simd<SatOutput::kWithPoint>(a, b);
}
__attribute__((ROBOSSIS_SAT_SIMD_TARGET)) bool sat_overlap(const Obb& a, const Obb& b) noexcept {
  SatCoreSimd c;
  sat_core_simd<SatCoreMode::kOverlap>(a, b, c);
  return c.state == SatCoreSimd::kColliding;
}

#undef ROBOSSIS_SAT_SIMD_FN

}  // namespace robossis::detail::ROBOSSIS_SAT_SIMD_NS
