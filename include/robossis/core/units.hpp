/// @file
/// Angle constants. The API works in radians (core/types.hpp); a limit that is chosen in degrees is written
/// `35.0 * kDegree`, which is the same double as the rounded radian literal it replaces.
#pragma once

namespace robossis {

/// pi, correctly rounded to double (the value of EIGEN_PI and M_PI after rounding).
inline constexpr double kPi = 3.14159265358979323846;
/// One degree in radians.
inline constexpr double kDegree = kPi / 180.0;

}  // namespace robossis
