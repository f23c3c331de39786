/// @file
/// The SIMD SAT core for double, AVX2 and AVX-512: its state SatCoreSimd and what its two builds
/// (sat_simd_avx2.cpp, sat_simd_avx512.cpp, both from sat_core_simd.inl) need. Private to src/contact/.
///
/// Four lanes per register: the face axes of a (lanes i) and of b (lanes j) are one register each, and the
/// nine edge axes a_i x b_j are three registers, one per i with lanes j (so lane order is edge order
/// k = 3 i + j). Every value is computed with the same operations in the same order as the portable core
/// (contact/detail/sat_core.hpp) and without fused multiply-add, so all paths give the same bits; the
/// tests check that.
///
/// The code is compiled twice, into namespaces detail::avx2 and detail::avx512:
///   avx2    target("avx2"): 16 vector registers;
///   avx512  target("avx2,avx512f,avx512vl,avx512dq") with FP contraction off: the same 256-bit code with
///           32 registers (no spills), broadcasts folded into the arithmetic, three-input logic
///           (vpternlog), mask registers and unsigned 64-bit minima (measured gain: docs/performance.md).
///           GCC only: Clang has no per-function contraction switch, so it keeps the AVX2 build there.
/// The functions carry target attributes instead of needing -mavx2 for the whole library: code that
/// includes FCL must keep Debian's default flags (object layout), inline functions shared with other
/// translation units must stay baseline code, and a binary built for x86-64 baseline still gets the wide
/// path on machines that have it. sat_dispatch.cpp picks the build once, at run time. Lane 3 of every
/// register holds a copy of some input value (or a value derived from them) and is masked out of every
/// decision.
#pragma once

#include <immintrin.h>

#include <limits>

#include "robossis/contact/contact_types.hpp"
#include "robossis/contact/detail/sat_core.hpp"
#include "robossis/contact/detail/sat_dispatch.hpp"
#include "robossis/contact/detail/sat_keys.hpp"
#include "robossis/contact/detail/sat_result.hpp"
#include "robossis/contact/obb.hpp"
#include "sat_math_sse2.hpp"

namespace robossis::detail {

// The layout the SIMD core's loads rely on: center, rotation, half_extents contiguous, no padding.
static_assert(sizeof(ObbT<double>) == 15 * sizeof(double), "Obb must hold 15 contiguous doubles");

/// SAT core state of the SIMD builds. Same quantities as SatCore<double>, stored by axis number (0-2 faces
/// of a, 3-5 faces of b, 6 + 3 i + j edge a_i x b_j): the registers (faces of a, faces of b, edge rows
/// i = 0, 1, 2 with lanes j; lane 3 is scratch) are stored in that order with overlapping stores, each
/// overwriting the scratch lane of the one before. The minimum search codes the keys by axis number too,
/// so the winning key's low bits are the axis and index overlaps, projections and inverse_lengths directly.
struct SatCoreSimd {
  enum State : int { kColliding, kNonFinite, kFaceSeparated, kEdgeSeparated };
  double R[12];                ///< column-major R(i, j) = R[3 j + i] (0-8; the stores write 0-9); kFull only
  double overlaps[16];         ///< overlaps by axis (0-14; 15 is scratch)
  double projections[16];      ///< projections on the (unnormalised) axes by axis: t (0-2), tb (3-5), edges
  double lengths2[16];         ///< |L|^2 by axis: 1 for the faces, then the edges; kFull only
  double inverse_lengths[16];  ///< 1 / |L| = sqrt(1 / |L|^2) by axis (kContact, colliding only)
  int axis = -1;
  double axis_sign, axis_length2;  ///< only with kFull (the contact point needs them)
  double depth_normal[4];          ///< depth, then the normal (one vector store)
  int state = kColliding;

  // What sat_contact_from_core reads (the same functions as SatCore's).
  [[nodiscard]] double face_overlap(int k) const noexcept { return overlaps[k]; }
  [[nodiscard]] double edge_overlap(int k) const noexcept { return overlaps[kSatFirstEdgeAxis + k]; }
  [[nodiscard]] double edge_length2(int k) const noexcept { return lengths2[kSatFirstEdgeAxis + k]; }  ///< kFull
  [[nodiscard]] const double* offset_in_a() const noexcept { return projections; }
  [[nodiscard]] const double* offset_in_b() const noexcept { return projections + 3; }
  [[nodiscard]] double depth() const noexcept { return depth_normal[0]; }
  [[nodiscard]] const double* normal() const noexcept { return depth_normal + 1; }
  /// SatCore::result_finite, evaluated in registers by the core (same operations).
  [[nodiscard]] bool result_finite() const noexcept { return finite; }
  bool finite = false;
};

}  // namespace robossis::detail
