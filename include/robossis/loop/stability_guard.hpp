/// @file
/// Configuration-time stability guard (docs/teleoperation.md, "Rendering bounds"): checks the penalty
/// stiffness and damping, as felt at the hand through the motion scale s and force gain g (k_dev = g s k,
/// B_dev = g s c), against
///   - the sampled-data passivity bound of [Colgate1997] (ZOH, backward-difference velocity), extended
///     by a pure delay t_d ([Diolaiti2006], linearised):  b > k_dev (T + 2 t_d) / 2 + |B_dev|,
///     b = the device's physical damping, T = 1 / rate;
///   - half the device's stiffness and damping limits at the loop rate (CHAI3D's margin, as
///     rendered_impedance in haptic_loop.hpp);
/// and returns ok, clamped (with the values that satisfy both, never applied silently: the caller applies
/// them) or refused. Re-run it whenever the motion scale changes: HapticLoop runs it at construction, at
/// start() and whenever the mapper's scale changes (HapticLoopConfig::stability).
/// Tunnelling check: the largest step per tick, v_max T, must stay below `fraction` x the smallest box half
/// extent of the bone model (docs/teleoperation.md, "Rendering bounds"), else penetration can jump past half
/// a box in one tick and the SAT normal pops through.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "robossis/contact/bone_model.hpp"
#include "robossis/core/check.hpp"
#include "robossis/device/haptic_device.hpp"
#include "robossis/device/sigma7_capabilities.hpp"
#include "robossis/loop/loop_rate.hpp"

namespace robossis {

enum class StabilityStatus : std::uint8_t {
  kOk,       ///< both bounds hold with the configured values
  kClamped,  ///< they do not; `stiffness`/`damping` of the result are values that do (policy kClamp)
  kRefused,  ///< they do not (policy kRefuse), or no positive stiffness can satisfy them
};
[[nodiscard]] inline const char* to_string(StabilityStatus s) noexcept {
  switch (s) {
    case StabilityStatus::kOk: return "ok";
    case StabilityStatus::kClamped: return "clamped";
    case StabilityStatus::kRefused: return "refused";
  }
  return "?";
}
enum class StabilityPolicy : std::uint8_t { kClamp, kRefuse };

struct StabilityGuardInput {
  double rate_hz = kDefaultLoopRateHz;  ///< loop rate, T = 1 / rate
  double stiffness = 1000.0;            ///< k [N/m] of the penalty law (environment side)
  double damping = 10.0;                ///< c [N*s/m] of the penalty law
  double motion_scale = 1.0;            ///< s: robot increment = s * device increment
  double force_gain = 1.0;              ///< g: device force = g * contact force
  double delay = 0.0;                   ///< t_d [s] pure delay between the sample and the force
  /// b [N*s/m] physical damping of the device. <0: estimated from the capabilities as the damping for
  /// which max_linear_stiffness at rated_rate_hz is the passivity limit with B = 0, b = k_max / (2 rate).
  double physical_damping = -1.0;
  DeviceCapabilities capabilities = sigma7_capabilities();  ///< the device whose limits bound the impedance
  double safety = 0.9;  ///< clamped values are `safety` x the limit (strictly inside)
  StabilityPolicy policy = StabilityPolicy::kClamp;

  void validate() const {
    ROBOSSIS_THROW_UNLESS(std::isfinite(rate_hz) && rate_hz > 0, "rate_hz = " << rate_hz << "; expected > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(stiffness) && stiffness > 0,
                          "stiffness = " << stiffness << " N/m; expected > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(damping) && damping >= 0, "damping = " << damping << " N*s/m; expected >= 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(motion_scale) && motion_scale > 0,
                          "motion_scale = " << motion_scale << "; expected > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(force_gain) && force_gain > 0,
                          "force_gain = " << force_gain << "; expected > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(delay) && delay >= 0, "delay = " << delay << " s; expected >= 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(physical_damping),
                          "physical_damping = " << physical_damping << "; expected finite");
    ROBOSSIS_THROW_UNLESS(std::isfinite(safety) && safety > 0 && safety <= 1,
                          "safety = " << safety << "; expected 0 < safety <= 1");
  }
};

struct StabilityGuardResult {
  StabilityStatus status = StabilityStatus::kOk;
  bool passivity_ok = true, device_limits_ok = true;
  double physical_damping = 0.0;                      ///< b used [N*s/m]
  double hand_stiffness = 0.0, hand_damping = 0.0;    ///< g s k, g s c as configured
  double passivity_margin = 0.0;                      ///< b - k_dev (T + 2 t_d)/2 - |B_dev| [N*s/m] (> 0: passive)
  double stiffness_limit = 0.0, damping_limit = 0.0;  ///< at the hand: 0.5 x device limits at the rate
  double stiffness = 0.0, damping = 0.0;              ///< environment-side k, c to use (= input when ok)
};

/// The check of the @file for input that already passed validate(): noexcept, no heap, so that HapticLoop
/// can re-run it inside tick() when the motion scale changes.
[[nodiscard]] inline StabilityGuardResult evaluate_stability(const StabilityGuardInput& in) noexcept {
  const DeviceCapabilities& caps = in.capabilities;
  StabilityGuardResult r;
  const double T = 1.0 / in.rate_hz, Te = T + 2.0 * in.delay, gs = in.force_gain * in.motion_scale;
  r.physical_damping = in.physical_damping >= 0
                           ? in.physical_damping
                           : (caps.rated_rate_hz > 0 ? caps.max_linear_stiffness / (2.0 * caps.rated_rate_hz) : 0.0);
  const double b = r.physical_damping;
  r.hand_stiffness = gs * in.stiffness;
  r.hand_damping = gs * in.damping;
  r.passivity_margin = b - r.hand_stiffness * Te / 2.0 - r.hand_damping;
  r.passivity_ok = r.passivity_margin > 0.0;
  const double f = caps.rated_rate_hz > 0 ? std::min(1.0, in.rate_hz / caps.rated_rate_hz) : 1.0;
  r.stiffness_limit = 0.5 * caps.max_linear_stiffness * f;
  r.damping_limit = 0.5 * caps.max_linear_damping;
  r.device_limits_ok = r.hand_stiffness <= r.stiffness_limit && r.hand_damping <= r.damping_limit;
  r.stiffness = in.stiffness;
  r.damping = in.damping;
  if (r.passivity_ok && r.device_limits_ok) return r;
  if (in.policy == StabilityPolicy::kRefuse) {
    r.status = StabilityStatus::kRefused;
    return r;
  }
  // Clamp: damping first (it costs passivity margin one for one), keeping at most half of b for it, then
  // the stiffness that the remaining margin allows; both also within the device limits.
  double B = std::min({r.hand_damping, r.damping_limit, 0.5 * b});
  double K = std::min(r.hand_stiffness, r.stiffness_limit);
  K = std::min(K, in.safety * 2.0 * (b - B) / Te);
  if (!(K > 0.0)) {
    r.status = StabilityStatus::kRefused;
    return r;
  }
  r.status = StabilityStatus::kClamped;
  r.stiffness = K / gs;
  r.damping = B / gs;
  return r;
}

/// The check of the @file. Throws InvalidArgument for bad input (configuration time, not real-time).
[[nodiscard]] inline StabilityGuardResult check_stability(const StabilityGuardInput& in) {
  in.validate();
  return evaluate_stability(in);
}

struct TunnellingCheck {
  bool ok = true;
  double step = 0.0;                  ///< v_max T [m]
  double smallest_half_extent = 0.0;  ///< over every box of the model [m]
  double ratio = 0.0;                 ///< step / smallest_half_extent
};

/// check_tunnelling without the argument checks (noexcept, no heap): an infinite velocity cap (the mapper
/// allows +inf: no cap) gives an infinite step and ok = false.
[[nodiscard]] inline TunnellingCheck evaluate_tunnelling(const BoneModel& model, double max_linear_velocity,
                                                         double rate_hz, double fraction = 0.1) noexcept {
  double e = std::numeric_limits<double>::infinity();
  for (const auto& o : model.proximal_F) e = std::min(e, o.half_extents.minCoeff());
  for (const auto& o : model.distal_M) e = std::min(e, o.half_extents.minCoeff());
  TunnellingCheck t;
  t.step = max_linear_velocity / rate_hz;
  t.smallest_half_extent = e;
  t.ratio = t.step / e;
  t.ok = t.step < fraction * e;
  return t;
}

/// v_max T < fraction x the smallest half extent of any box of `model` (default fraction 0.1).
[[nodiscard]] inline TunnellingCheck check_tunnelling(const BoneModel& model, double max_linear_velocity,
                                                      double rate_hz, double fraction = 0.1) {
  ROBOSSIS_THROW_UNLESS(max_linear_velocity > 0 && std::isfinite(max_linear_velocity),
                        "max_linear_velocity = " << max_linear_velocity << " m/s; expected a finite value > 0");
  ROBOSSIS_THROW_UNLESS(std::isfinite(rate_hz) && rate_hz > 0, "rate_hz = " << rate_hz << "; expected > 0");
  ROBOSSIS_THROW_UNLESS(std::isfinite(fraction) && fraction > 0 && fraction <= 1,
                        "fraction = " << fraction << "; expected (0, 1]");
  return evaluate_tunnelling(model, max_linear_velocity, rate_hz, fraction);
}

}  // namespace robossis
