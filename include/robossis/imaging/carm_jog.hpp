/// @file
/// C-arm motion from a controller (paper section IV.A/IV.C: the Meta Quest controller directs the C-arm's
/// position and rotation). A controller gives stick axes in [-1, 1]; jog() turns them into increments
/// rate * axis * dt of the orbital and angular angles and of the translation, within mechanical limits.
/// Nothing is clipped silently: the returned status says which input was saturated and which axis
/// stopped at a limit. Noexcept, no allocation (it runs once per frame).
#pragma once

#include <algorithm>
#include <cmath>

#include "robossis/core/units.hpp"
#include "robossis/imaging/carm.hpp"

namespace robossis {

/// One controller sample: axes in [-1, 1] (thumbstick values).
template <class S>
struct CArmJogInputT {
  S orbital = S(0);                             ///< orbital rate command
  S angular = S(0);                             ///< angular rate command
  Vector3<S> translation = Vector3<S>::Zero();  ///< translation rate command along x_W, y_W, z_W
};

/// Rates and ranges of a typical mobile C-arm (assumptions, documented in docs/fluoroscopy.md).
template <class S>
struct CArmJogLimitsT {
  S max_rotation_rate = S(30.0 * kDegree);  ///< 30 deg/s at full stick [rad/s]
  S max_translation_speed = S(0.05);        ///< [m/s] at full stick
  S orbital_min = S(-110.0 * kDegree);      ///< -110 deg
  S orbital_max = S(110.0 * kDegree);       ///< +110 deg
  S angular_min = S(-EIGEN_PI);             ///< -180 deg
  S angular_max = S(EIGEN_PI);              ///< +180 deg
  S max_translation = S(0.3);               ///< |translation_k| <= this [m] per axis
};

/// What jog() did. ok(): the commanded increments were applied in full.
struct CArmJogStatus {
  bool invalid_input = false;         ///< non-finite input or dt < 0: nothing changed
  bool input_saturated = false;       ///< some |axis| > 1 was taken as +-1
  bool orbital_at_limit = false;      ///< orbital stopped at orbital_min/max
  bool angular_at_limit = false;      ///< angular stopped at angular_min/max
  bool translation_at_limit = false;  ///< a translation component stopped at +-max_translation
  [[nodiscard]] bool ok() const noexcept {
    return !invalid_input && !input_saturated && !orbital_at_limit && !angular_at_limit && !translation_at_limit;
  }
};

namespace imaging_detail {
template <class S>
inline S saturate_axis(S a, bool& saturated) noexcept {
  if (a > S(1) || a < S(-1)) saturated = true;
  return std::clamp(a, S(-1), S(1));
}
template <class S>
inline S limit(S x, S lo, S hi, bool& hit) noexcept {
  if (x < lo || x > hi) hit = true;
  return std::clamp(x, lo, hi);
}
}  // namespace imaging_detail

/// Advance the C-arm by one controller sample over dt [s].
template <class S>
CArmJogStatus jog(CArmT<S>& carm, const CArmJogInputT<S>& in, S dt,
                  const CArmJogLimitsT<S>& lim = CArmJogLimitsT<S>{}) noexcept {
  CArmJogStatus st;
  if (!std::isfinite(in.orbital) || !std::isfinite(in.angular) || !in.translation.allFinite() || !std::isfinite(dt) ||
      dt < S(0)) {
    st.invalid_input = true;
    return st;
  }
  using imaging_detail::limit;
  using imaging_detail::saturate_axis;
  const S o = saturate_axis(in.orbital, st.input_saturated);
  const S a = saturate_axis(in.angular, st.input_saturated);
  Vector3<S> t = carm.translation();
  for (int k = 0; k < 3; ++k) {
    const S ax = saturate_axis(in.translation[k], st.input_saturated);
    t[k] = limit(t[k] + ax * lim.max_translation_speed * dt, -lim.max_translation, lim.max_translation,
                 st.translation_at_limit);
  }
  const S orbital =
      limit(carm.orbital() + o * lim.max_rotation_rate * dt, lim.orbital_min, lim.orbital_max, st.orbital_at_limit);
  const S angular =
      limit(carm.angular() + a * lim.max_rotation_rate * dt, lim.angular_min, lim.angular_max, st.angular_at_limit);
  // All values are finite here, so the setters cannot throw.
  try {
    carm.set_translation(t);
    carm.set_angles(orbital, angular);
  } catch (...) {
    st.invalid_input = true;
  }
  return st;
}

using CArmJogInput = CArmJogInputT<double>;
using CArmJogLimits = CArmJogLimitsT<double>;

}  // namespace robossis
