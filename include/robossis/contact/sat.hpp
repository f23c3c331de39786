/// @file
/// Box-box contact by the separating-axis theorem (paper section V.B, eq. 3-5 and Algorithm 2).
///
/// The 15 candidate axes are numbered as in FCL's boxBox2 (contact_types.hpp), so results can be compared
/// axis by axis: 0-2 the face normals of a, 3-5 those of b, 6 + 3 i + j the edge axis a_i x b_j.
/// On every axis the overlap of the two projected intervals is eq. 5 with the extents of eq. 3-4:
///   overlap = E_a + E_b - |L . (c_b - c_a)|,   E = sum_k w_k |L . A_k|.
/// The boxes are separated iff some axis has overlap < 0; touching (overlap 0) counts as colliding, as
/// in FCL. When colliding, depth = the minimum overlap and normal = its axis oriented from a's centre
/// toward b's centre, so the force on b is +k * depth * normal (eq. 6).
///
/// Contract of every entry point: both boxes expressed in the same frame, rotations orthonormal (as
/// ObbT::checked validates; the edge overlaps use the cofactor identity of a rotation), half extents > 0.
/// Noexcept, no heap, O(1) per pair. Inside the range of kSatMaxMagnitude all entry points and all paths
/// agree bit for bit; a finite pair outside it is refused alike (not colliding, kDegenerateInput,
/// sat_overlap false), NaN / Inf anywhere gives kNonFiniteInput. No result is ever NaN. The departures
/// from the paper and how the paths are built are at the end of this file.
#pragma once

#include <type_traits>

#include "robossis/contact/contact_types.hpp"
#include "robossis/contact/detail/sat_dispatch.hpp"
#include "robossis/contact/detail/sat_portable.hpp"
#include "robossis/contact/obb.hpp"
#include "robossis/core/types.hpp"

namespace robossis {

/// Full SAT contact between boxes a and b (eq. 3-5 on the 15 axes; Algorithm 2 lines 3-24: smallest
/// overlap, normal oriented from a toward b): colliding flag, depth, normal, winning axis and (unless
/// `output` is kDepthNormal) a contact point estimate. Ties keep the lower axis index (as FCL). Not
/// colliding: the first separating axis found and the gap along it (`separation`). Statuses: kOk,
/// kNonFiniteInput (NaN / Inf in the input), kDegenerateInput (outside the range of kSatMaxMagnitude, or a
/// result that overflowed because a matrix is not a rotation); both not colliding with zero outputs.
/// For double on x86 it runs the AVX-512 or AVX2 build of the SIMD core when the CPU has it (chosen once at
/// run time; same bits as the SSE2 and portable cores).
template <class S>
[[nodiscard]] ContactT<S> sat_contact(const ObbT<S>& a, const ObbT<S>& b,
                                      SatOutput output = SatOutput::kWithPoint) noexcept {
  if constexpr (std::is_same_v<S, double>) {
    return detail::sat_contact_dispatch(a, b, output);
  } else {
    return detail::sat_contact_portable(a, b, output);
  }
}

/// Boolean overlap test (eq. 3-5 with an early exit at the first separating axis, faces first); touching
/// counts as overlapping. Same axes and epsilon as sat_contact, so sat_overlap(a, b) ==
/// sat_contact(a, b).colliding for every input. False for non-finite input and outside the range of
/// kSatMaxMagnitude.
template <class S>
[[nodiscard]] bool sat_overlap(const ObbT<S>& a, const ObbT<S>& b) noexcept {
  if constexpr (std::is_same_v<S, double>) {
    return detail::sat_overlap_dispatch(a, b);
  } else {
    return detail::sat_overlap_portable(a, b);
  }
}

/// Overlaps (eq. 5) of all 15 axes (unit axes; +infinity for a skipped near-parallel edge pair), in the
/// axis numbering above. For diagnostics and cross-checks (e.g. emulating another library's axis choice).
template <class S>
void sat_axis_overlaps(const ObbT<S>& a, const ObbT<S>& b, S (&overlaps)[kSatAxisCount]) noexcept {
  if constexpr (std::is_same_v<S, double>) {
    detail::sat_axis_overlaps_sse2(a, b, overlaps);
  } else {
    detail::sat_axis_overlaps_portable(a, b, overlaps);
  }
}

/// Unit direction of axis `axis` (0-14) in the boxes' frame, not oriented; zero for a skipped edge pair.
template <class S>
[[nodiscard]] Vector3<S> sat_axis_direction(const ObbT<S>& a, const ObbT<S>& b, int axis) noexcept {
  if (axis < 0 || axis >= kSatAxisCount) return Vector3<S>::Zero();
  if (axis < kSatFirstFaceAxisOfB) return a.rotation.col(axis);
  if (axis < kSatFirstEdgeAxis) return b.rotation.col(axis - kSatFirstFaceAxisOfB);
  const int i = (axis - kSatFirstEdgeAxis) / 3, j = (axis - kSatFirstEdgeAxis) % 3;
  const Vector3<S> L = a.rotation.col(i).cross(b.rotation.col(j));
  const S l = L.norm();
  return l < S(kParallelEdgeEpsilon) ? Vector3<S>::Zero() : Vector3<S>(L / l);
}

/// The instruction set sat_contact and sat_overlap use for double on this machine: "avx512", "avx2",
/// "sse2" or "scalar" (for reports; every path gives the same bits).
[[nodiscard]] const char* sat_simd_path() noexcept;

}  // namespace robossis

// Departures from the paper's Algorithm 2, on purpose:
// - Edge axes are normalised. The paper uses the raw cross products, whose overlaps are then scaled by
//   |a_i x b_j| and are not lengths; its "smallest overlap" compares incomparable numbers.
// - Near-parallel edge pairs, |a_i x b_j| < kParallelEdgeEpsilon (the sine of the angle between the
//   edges), are skipped: their axis is undefined at zero, and for exactly parallel edges the other axes
//   decide (across the edges the problem is two-dimensional, where face normals suffice). Turning b by
//   the angle theta < asin(epsilon) that makes the edges parallel moves every overlap by at most theta
//   times (sum of half extents + centre distance), so a skipped axis can make the depth too large, or
//   let a pair that it alone separates count as colliding with a gap, by at most 3 * epsilon * L, where
//   L is the sum of the six half extents: 0.7 um for the default femur's largest pair (L = 0.23 m). The FCL
//   cross-check (tests/contact/test_sat_fcl_crosscheck.cpp) asserts this bound and measures about
//   0.1 * epsilon * L at most, on corner-against-corner pairs built so that the skipped axis matters.
// - The paper's `return` at the first separating axis leaves the whole double loop over box pairs, so
//   later pairs are never tested; here each call tests one pair and early exits only for that pair.
// - The overlaps of edge axes are computed from the actual cross product (not from cofactors of the
//   relative rotation), so they stay accurate when |a_i x b_j| is small and when the rotations are only
//   orthonormal to the 1e-9 validation tolerance.
//
// Four implementations of the same arithmetic: portable C++ (contact/detail/, the reference, and the only
// one for scalar types other than double), and, compiled once in src/contact/ so that no includer sees
// intrinsics, SSE2 (x86-64 baseline) and one SIMD core built twice, for AVX2 and (GCC) for AVX-512
// F/VL/DQ, with function-level target attributes; the widest one the CPU has is chosen once at run time,
// so no -m flags are needed and FCL-facing code keeps the default flags. They perform the same IEEE
// operations in the same order, without fused multiply-add, and give the same bits
// (tests/contact/test_sat_paths.cpp), so a result does not depend on the machine. That holds at the
// default floating-point flags: -ffast-math, or -mfma with contraction of the portable code, can change
// the last bits of the portable path. sat_simd_path() names the path in use.
