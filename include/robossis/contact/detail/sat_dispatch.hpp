/// @file
/// How the SAT entry points reach the compiled double paths (src/contact/): the SIMD build the CPU runs,
/// chosen once, and one compiled function per path and output, so that an entry point is a load, a compare
/// and a direct call. The cores' intrinsics and macros stay in the compiled part. Not a public header.
#pragma once

#include <cstdint>

#include "robossis/contact/contact_types.hpp"
#include "robossis/contact/obb.hpp"

namespace robossis::detail {

/// The SIMD builds of the double SAT core (src/contact/sat_core_simd.inl) the CPU dispatch can choose.
enum class SatSimd : std::uint8_t { kNone, kAvx2, kAvx512 };

/// The widest SIMD build this CPU runs (AVX-512 before AVX2), or kNone. Decided during the static
/// initialisation of the compiled part, so that a call reads it with one load (no guard). Before that (a
/// call from another static initialiser) it reads kNone: the SSE2 path, which gives the same bits.
extern const SatSimd kSatSimd;

// The compiled paths for double, all with the same bits. The SSE2 path is the portable one where SSE2 is
// not compiled in. A SIMD build that is not compiled in (not x86, or AVX-512 under Clang) still has its
// functions, which run the SSE2 path; kSatSimd never selects them.
[[nodiscard]] Contact sat_contact_sse2(const Obb& a, const Obb& b, SatOutput output) noexcept;
[[nodiscard]] bool sat_overlap_sse2(const Obb& a, const Obb& b) noexcept;
void sat_axis_overlaps_sse2(const Obb& a, const Obb& b, double (&overlaps)[kSatAxisCount]) noexcept;
namespace avx2 {
[[nodiscard]] Contact sat_contact_depth_normal(const Obb& a, const Obb& b) noexcept;
[[nodiscard]] Contact sat_contact_with_point(const Obb& a, const Obb& b) noexcept;
[[nodiscard]] bool sat_overlap(const Obb& a, const Obb& b) noexcept;
}  // namespace avx2
namespace avx512 {
[[nodiscard]] Contact sat_contact_depth_normal(const Obb& a, const Obb& b) noexcept;
[[nodiscard]] Contact sat_contact_with_point(const Obb& a, const Obb& b) noexcept;
[[nodiscard]] bool sat_overlap(const Obb& a, const Obb& b) noexcept;
}  // namespace avx512

/// sat_contact for double on the path kSatSimd names.
[[nodiscard]] inline Contact sat_contact_dispatch(const Obb& a, const Obb& b, SatOutput output) noexcept {
  const SatSimd simd = kSatSimd;
  const bool depth_normal = output == SatOutput::kDepthNormal;
  if (simd == SatSimd::kAvx512) {
    return depth_normal ? avx512::sat_contact_depth_normal(a, b) : avx512::sat_contact_with_point(a, b);
  }
  if (simd == SatSimd::kAvx2) {
    return depth_normal ? avx2::sat_contact_depth_normal(a, b) : avx2::sat_contact_with_point(a, b);
  }
  return sat_contact_sse2(a, b, output);
}

/// sat_overlap for double on the path kSatSimd names.
[[nodiscard]] inline bool sat_overlap_dispatch(const Obb& a, const Obb& b) noexcept {
  const SatSimd simd = kSatSimd;
  if (simd == SatSimd::kAvx512) return avx512::sat_overlap(a, b);
  if (simd == SatSimd::kAvx2) return avx2::sat_overlap(a, b);
  return sat_overlap_sse2(a, b);
}

}  // namespace robossis::detail
