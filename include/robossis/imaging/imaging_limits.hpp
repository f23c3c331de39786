/// @file
/// The lengths and attenuation coefficients the imaging code accepts. The renderer accumulates path
/// lengths and optical depths in float; lengths far outside an operating room's scale, sizes near the
/// smallest double or mu beyond float range would overflow or underflow those sums to NaN pixels. The
/// ranges below hold any C-arm and any anatomy with a wide margin, and the constructors and setters of
/// CArm and XrayScene refuse values outside them with InvalidArgument naming the value.
#pragma once

namespace robossis {

/// Largest length [m] accepted for a C-arm distance, a detector size, a primitive size, or any
/// coordinate of a position (isocenter, translation, primitive center).
inline constexpr double kMaxImagingLength = 1e3;
/// Smallest size [m] accepted for a C-arm distance, a detector or a primitive (a micrometre, below any
/// detector pixel).
inline constexpr double kMinImagingSize = 1e-6;  // structure: not-a-tolerance (input range limit)
/// Largest linear attenuation coefficient [1/m] (cortical bone is about 50 /m at 60 keV, lead about
/// 6e3 /m; 1e6 leaves room for any material).
inline constexpr double kMaxAttenuation = 1e6;

/// True if x is a size imaging accepts: finite, within [kMinImagingSize, kMaxImagingLength].
[[nodiscard]] constexpr bool imaging_size_in_range(double x) noexcept {
  return x >= kMinImagingSize && x <= kMaxImagingLength;  // false for NaN
}
/// True if every coordinate of p lies within [-kMaxImagingLength, kMaxImagingLength].
template <class Vec>
[[nodiscard]] bool imaging_position_in_range(const Vec& p) noexcept {
  for (int i = 0; i < p.size(); ++i)
    if (!(p[i] >= -kMaxImagingLength && p[i] <= kMaxImagingLength)) return false;
  return true;
}

}  // namespace robossis
