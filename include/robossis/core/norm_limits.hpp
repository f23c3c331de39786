/// @file
/// Norm limits of 3-vectors that keep the direction: a saturation (|v| <= max) and a slew limit
/// (|v - previous| <= max_step). Noexcept, no heap; used on the haptic-rate path.
#pragma once

#include "robossis/core/types.hpp"

namespace robossis {

/// Direction-preserving saturation: v * min(1, max / |v|). Returns true when it clamped.
inline bool saturate_norm(Vector3d& v, double max) noexcept {
  const double n = v.norm();
  if (n > max) {
    v *= n > 0.0 ? max / n : 0.0;
    return true;
  }
  return false;
}

/// Slew limit: |v - previous| <= max_step, moving from previous straight toward v (so a step toward a
/// saturated target stays within the saturation ball). Returns true when it limited.
inline bool slew_limit(Vector3d& v, const Vector3d& previous, double max_step) noexcept {
  const Vector3d d = v - previous;
  const double n = d.norm();
  if (n > max_step) {
    v = previous + (max_step / n) * d;
    return true;
  }
  return false;
}

}  // namespace robossis
