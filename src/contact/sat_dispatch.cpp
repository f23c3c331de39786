// The CPU dispatch of the double SAT entry points (which SIMD build runs here, decided once), the name of
// the path for reports, and the per-path test hooks.
#include "robossis/contact/detail/sat_dispatch.hpp"

#include "robossis/contact/detail/sat_portable.hpp"
#include "robossis/contact/detail/sat_test_hooks.hpp"
#include "robossis/contact/sat.hpp"
#include "sat_build_config.hpp"

namespace robossis {
namespace detail {
namespace {

/// True when the CPU (and OS) support AVX2 and the AVX2 build is compiled in; asked once.
bool sat_avx2_available() noexcept {
#if !ROBOSSIS_SAT_AVX2
  return false;
#elif defined(__AVX2__)
  return true;
#else
  static const bool available = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return available;
#endif
}

/// True when the CPU (and OS: __builtin_cpu_supports checks that the registers are enabled) support
/// AVX-512 F, VL and DQ and the AVX-512 build is compiled in; asked once.
bool sat_avx512_available() noexcept {
#if !ROBOSSIS_SAT_AVX512
  return false;
#else
  static const bool available = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") != 0 && __builtin_cpu_supports("avx512vl") != 0 &&
           __builtin_cpu_supports("avx512dq") != 0;
  }();
  return available;
#endif
}

}  // namespace

const SatSimd kSatSimd = sat_avx512_available() ? SatSimd::kAvx512
                         : sat_avx2_available() ? SatSimd::kAvx2
                                                : SatSimd::kNone;

bool sat_path_available(SatPath path) noexcept {
  return path == SatPath::kAvx512 ? sat_avx512_available() : path != SatPath::kAvx2 || sat_avx2_available();
}

Contact sat_contact_on_path(SatPath path, const Obb& a, const Obb& b, SatOutput output) noexcept {
  const bool depth_normal = output == SatOutput::kDepthNormal;
  switch (path) {
    case SatPath::kScalar: return sat_contact_portable(a, b, output);
    case SatPath::kSse2: break;
    case SatPath::kAvx2:
      return depth_normal ? avx2::sat_contact_depth_normal(a, b) : avx2::sat_contact_with_point(a, b);
    case SatPath::kAvx512:
      return depth_normal ? avx512::sat_contact_depth_normal(a, b) : avx512::sat_contact_with_point(a, b);
  }
  return sat_contact_sse2(a, b, output);
}

bool sat_overlap_on_path(SatPath path, const Obb& a, const Obb& b) noexcept {
  switch (path) {
    case SatPath::kScalar: return sat_overlap_portable(a, b);
    case SatPath::kSse2: break;
    case SatPath::kAvx2: return avx2::sat_overlap(a, b);
    case SatPath::kAvx512: return avx512::sat_overlap(a, b);
  }
  return sat_overlap_sse2(a, b);
}

}  // namespace detail

const char* sat_simd_path() noexcept {
  switch (detail::kSatSimd) {
    case detail::SatSimd::kAvx512: return "avx512";
    case detail::SatSimd::kAvx2: return "avx2";
    case detail::SatSimd::kNone: break;
  }
  return ROBOSSIS_SAT_SSE2 ? "sse2" : "scalar";
}

}  // namespace robossis
