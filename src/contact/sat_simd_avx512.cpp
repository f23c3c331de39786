// The AVX-512 build of the SIMD SAT core (sat_core_simd.hpp), or, where it is not compiled in (Clang, or
// not x86), its entry points running the SSE2 path (kSatSimd never selects them there).
#include "robossis/contact/detail/sat_dispatch.hpp"
#include "sat_build_config.hpp"

#if ROBOSSIS_SAT_AVX512
#include "sat_core_simd.hpp"

// optimize("fp-contract=off"): AVX-512F brings FMA, which GCC would otherwise contract a * b + c into (in
// GNU modes), changing the last bits against the other paths.
#define ROBOSSIS_SAT_SIMD_NS avx512
#define ROBOSSIS_SAT_SIMD_TARGET target("avx2,avx512f,avx512vl,avx512dq"), optimize("fp-contract=off")
#define ROBOSSIS_SAT_SIMD_AVX512 1
#include "sat_core_simd.inl"
#undef ROBOSSIS_SAT_SIMD_NS
#undef ROBOSSIS_SAT_SIMD_TARGET
#undef ROBOSSIS_SAT_SIMD_AVX512
#else
namespace robossis::detail::avx512 {
Contact sat_contact_depth_normal(const Obb& a, const Obb& b) noexcept {
  return sat_contact_sse2(a, b, SatOutput::kDepthNormal);
}
Contact sat_contact_with_point(const Obb& a, const Obb& b) noexcept {
  return sat_contact_sse2(a, b, SatOutput::kWithPoint);
}
bool sat_overlap(const Obb& a, const Obb& b) noexcept { return sat_overlap_sse2(a, b); }
}  // namespace robossis::detail::avx512
#endif
