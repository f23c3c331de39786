/// @file
/// Test and benchmark access to each path of the SAT entry points (tests/contact/test_sat_paths.cpp
/// compares them bit for bit). Not included by sat.hpp; not a public header.
#pragma once

#include <cstdint>
#include <type_traits>

#include "robossis/contact/contact_types.hpp"
#include "robossis/contact/detail/sat_portable.hpp"
#include "robossis/contact/obb.hpp"

namespace robossis::detail {

/// The paths; all give the same bits (same operations in the same order).
enum class SatPath : std::uint8_t {
  kScalar,  ///< portable C++
  kSse2,    ///< SSE2 (x86-64 baseline); the scalar code where SSE2 is not compiled in
  kAvx2,    ///< AVX2, chosen at run time when the CPU has it (GCC/Clang on x86)
  kAvx512,  ///< the same SIMD core built for AVX-512 F/VL/DQ (GCC on x86), chosen before AVX2 when present
};

/// Whether `path` can run here (kScalar and kSse2 always can: kSse2 falls back to the scalar code).
[[nodiscard]] bool sat_path_available(SatPath path) noexcept;

/// sat_contact / sat_overlap for double on a given path (compiled); `path` must be available.
[[nodiscard]] Contact sat_contact_on_path(SatPath path, const Obb& a, const Obb& b, SatOutput output) noexcept;
[[nodiscard]] bool sat_overlap_on_path(SatPath path, const Obb& a, const Obb& b) noexcept;

/// sat_contact on a given path; every path of a scalar type other than double is the portable one.
template <class S>
[[nodiscard]] ContactT<S> sat_contact_on(SatPath path, const ObbT<S>& a, const ObbT<S>& b,
                                         SatOutput output = SatOutput::kWithPoint) noexcept {
  if constexpr (std::is_same_v<S, double>) {
    return sat_contact_on_path(path, a, b, output);
  } else {
    (void)path;
    return sat_contact_portable(a, b, output);
  }
}
template <class S>
[[nodiscard]] bool sat_overlap_on(SatPath path, const ObbT<S>& a, const ObbT<S>& b) noexcept {
  if constexpr (std::is_same_v<S, double>) {
    return sat_overlap_on_path(path, a, b);
  } else {
    (void)path;
    return sat_overlap_portable(a, b);
  }
}

}  // namespace robossis::detail
