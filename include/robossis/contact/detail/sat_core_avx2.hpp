/// @file
/// SIMD versions of the SAT core for double, AVX2 and AVX-512 (included by sat.hpp; not a public header).
///
/// Four lanes per register: the face axes of a (lanes i) and of b (lanes j) are one register each, and the
/// nine edge axes a_i x b_j are three registers, one per i with lanes j (so lane order is edge order
/// k = 3 i + j). Every value is computed with the same operations in the same order as the generic code in
/// sat.hpp and without fused multiply-add, so all paths give the same bits; the tests check that.
///
/// The code (detail/sat_core_simd.inl) is compiled twice, into namespaces detail::avx2 and detail::avx512:
///   avx2    target("avx2"): 16 vector registers;
///   avx512  target("avx2,avx512f,avx512vl,avx512dq") with FP contraction off: the same 256-bit code with
///           32 registers (no spills), broadcasts folded into the arithmetic, three-input logic
///           (vpternlog), mask registers and unsigned 64-bit minima (measured gain: docs/performance.md).
///           GCC only: Clang has no per-function contraction switch, so it keeps the AVX2 build there.
/// The functions carry target attributes instead of needing -mavx2 for the whole program: code that
/// includes FCL must keep Debian's default flags (object layout), and a binary built for x86-64 baseline
/// still gets the wide path on machines that have it. sat.hpp picks the path once, at run time
/// (sat_avx2_available(), sat_avx512_available()). Lane 3 of every register holds a copy of some input value
/// (or a value derived from them) and is masked out of every decision.
#pragma once

#include <immintrin.h>

#include <limits>

// The AVX-512 build: GCC on x86 (define ROBOSSIS_SAT_AVX512 to 0 to leave it out).
#ifndef ROBOSSIS_SAT_AVX512
#if defined(__GNUC__) && !defined(__clang__)
#define ROBOSSIS_SAT_AVX512 1
#else
#define ROBOSSIS_SAT_AVX512 0
#endif
#endif

namespace robossis::detail {

/// SAT core state of the SIMD paths (AVX2 and AVX-512 builds). Same quantities as SatCore<double>, stored
/// by axis number (0-2 faces of a, 3-5 faces of b, 6 + 3 i + j edge a_i x b_j): the registers (faces of a,
/// faces of b, edge rows i = 0, 1, 2 with lanes j; lane 3 is scratch) are stored in that order with
/// overlapping stores, each overwriting the scratch lane of the one before. The minimum search codes the
/// keys by axis number too, so the winning key's low bits are the axis and index ov, pr, rl directly.
struct SatCoreAvx2 {
  enum State : int { kColliding, kNonFinite, kFaceSeparated, kEdgeSeparated };
  double R[12];  ///< column-major R(i, j) = R[3 j + i] (0-8; the stores write 0-9); kFull only
  double ov[16];  ///< overlaps by axis (0-14; 15 is scratch)
  double pr[16];  ///< projections on the (unnormalised) axes by axis: t (0-2), tb (3-5), edges
  double l2[16];  ///< |L|^2 by axis: 1 for the faces, then the edges; kFull only
  double rl[16];  ///< 1 / |L| = sqrt(1 / |L|^2) by axis (kContact, colliding only)
  int axis = -1;
  double s, len2;  ///< only with kFull (the contact point needs them)
  double dn[4];  ///< depth, then the normal (one vector store)
  int state = kColliding;

  [[nodiscard]] static constexpr int edge_index(int k) noexcept { return 6 + k; }
  [[nodiscard]] const double* edge_o() const noexcept { return ov; }
  [[nodiscard]] const double* edge_l() const noexcept { return l2; }  ///< kFull only
  [[nodiscard]] double face_overlap(int k) const noexcept { return ov[k]; }
  [[nodiscard]] const double* t_a() const noexcept { return pr; }
  [[nodiscard]] const double* t_b() const noexcept { return pr + 3; }
  [[nodiscard]] double depth() const noexcept { return dn[0]; }
  [[nodiscard]] const double* normal() const noexcept { return dn + 1; }
  /// SatCore::result_finite, evaluated in registers by the core (same operations).
  [[nodiscard]] bool result_finite() const noexcept { return finite; }
  bool finite = false;
};

}  // namespace robossis::detail

#define ROBOSSIS_SAT_SIMD_NS avx2
#define ROBOSSIS_SAT_SIMD_TARGET target("avx2")
#define ROBOSSIS_SAT_SIMD_AVX512 0
#include "robossis/contact/detail/sat_core_simd.inl"
#undef ROBOSSIS_SAT_SIMD_NS
#undef ROBOSSIS_SAT_SIMD_TARGET
#undef ROBOSSIS_SAT_SIMD_AVX512

#if ROBOSSIS_SAT_AVX512
// optimize("fp-contract=off"): AVX-512F brings FMA, which GCC would otherwise contract a * b + c into (in
// GNU modes), changing the last bits against the other paths.
#define ROBOSSIS_SAT_SIMD_NS avx512
#define ROBOSSIS_SAT_SIMD_TARGET target("avx2,avx512f,avx512vl,avx512dq"), optimize("fp-contract=off")
#define ROBOSSIS_SAT_SIMD_AVX512 1
#include "robossis/contact/detail/sat_core_simd.inl"
#undef ROBOSSIS_SAT_SIMD_NS
#undef ROBOSSIS_SAT_SIMD_TARGET
#undef ROBOSSIS_SAT_SIMD_AVX512
#endif
