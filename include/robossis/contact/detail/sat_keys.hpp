/// @file
/// The keys of the SAT's minimum-overlap search, shared by every core (portable, SSE2, SIMD) so that all
/// pick the same winning axis. Not a public header.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "robossis/contact/contact_types.hpp"

#include "robossis/contact/detail/sat_attributes_begin.hpp"

namespace robossis::detail {

/// The near-parallel threshold on |a_i x b_j|^2, which is what the cores compute.
inline constexpr double kParallelEdgeEpsilon2 = kParallelEdgeEpsilon * kParallelEdgeEpsilon;

/// Keys of the minimum search (colliding pairs: every tested overlap >= 0). A face's key is its overlap
/// squared, an edge's the squared overlap per unit length (o * o) * (1 / |L|^2); +inf for an untested edge
/// (and for a NaN, which only overflow can make). The winner is the lowest axis with the smallest key
/// (compared as coded keys, sat_coded_key): faces before edges on a tie, as FCL. The reciprocal (not
/// o^2 / |L|^2) because the SIMD cores compute it from |L|^2 alone, before the overlaps are known: the
/// division leaves the critical path.
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE S sat_face_key(S overlap) noexcept {
  return overlap * overlap;
}
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE S sat_edge_key(S overlap, S length2) noexcept {
  const S q = overlap * overlap * (S(1) / length2);
  return (length2 >= S(kParallelEdgeEpsilon2)) && (q == q) ? q : std::numeric_limits<S>::infinity();
}

/// Low mantissa bits of a key that carry the axis in the minimum search.
inline constexpr unsigned kKeyCodeBits = 5;

/// The minimum search compares coded keys: the key clamped to the largest finite value (+inf and NaN
/// become it), with its lowest kKeyCodeBits mantissa bits replaced by a code that increases with the axis
/// number. Keys are >= 0, so coded keys order as their bit patterns do: the smallest coded key is the
/// smallest key, compared to 2^-47 relative (2^-18 for float; the bits dropped), held by the lowest axis.
/// A SIMD core then reads the winner from the low bits of one minimum instead of searching for the lanes
/// that equal it. Every path uses its own increasing code (the axis number, or the SIMD register layout),
/// so all pick the same axis.
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE S sat_coded_key(S key, unsigned code) noexcept {
  using U = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
  static_assert(sizeof(U) == sizeof(S), "float or double");
  const S clamped = key < std::numeric_limits<S>::max() ? key : std::numeric_limits<S>::max();
  U u;
  std::memcpy(&u, &clamped, sizeof u);
  u = (u & ~U((1u << kKeyCodeBits) - 1u)) | U(code);
  S out;
  std::memcpy(&out, &u, sizeof out);
  return out;
}
/// The code of a coded key.
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE int sat_key_code(S coded) noexcept {
  using U = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
  U u;
  std::memcpy(&u, &coded, sizeof u);
  return static_cast<int>(u & U((1u << kKeyCodeBits) - 1u));
}

}  // namespace robossis::detail

#include "robossis/contact/detail/sat_attributes_end.hpp"
