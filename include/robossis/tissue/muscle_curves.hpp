/// @file
/// The normalised curves of the Hill-type muscle-tendon model of Thelen (2003), "Adjustment of muscle
/// mechanics model parameters to simulate dynamic contractions in older adults", J Biomech Eng 125:70-77
/// (docs/muscles.md gives the equations with their numbers in the paper). Forces are normalised by the
/// maximum isometric force F0, fibre lengths by the optimal fibre length l0, fibre velocities by the
/// maximum contraction velocity, tendon strain by the tendon slack length.
///
/// Departures from the paper, each because the paper leaves the case open:
/// - passive fibre force is zero below the optimal length (the exponential of eq. 3 goes negative there);
/// - the force-velocity relation is used in the forward direction (force from velocity), the closed-form
///   inverse of the paper's eq. 6, and it is clamped to zero for shortening faster than the maximum
///   velocity;
/// - tendon force is zero for a tendon shorter than its slack length (eq. 4 is written for strain >= 0).
#pragma once

#include <cmath>

#include "robossis/core/check.hpp"

namespace robossis {

/// The shape constants of the curves. The defaults are Thelen (2003) for young adults; a muscle-set file
/// may replace them (OpenSim's gait2392 model, for instance, uses active_shape 0.5, force_velocity_shape 0.3
/// and max_lengthening_force 1.8).
struct MuscleCurveParameters {
  double active_shape = 0.45;                 ///< gamma of eq. 2: width of the active force-length Gaussian
  double passive_shape = 4.0;                 ///< k_PE of eq. 3: exponential shape of the passive curve
  double passive_strain_at_one = 0.6;         ///< eps_0^M of eq. 3: fibre strain at which passive force = F0
  double force_velocity_shape = 0.25;         ///< A_f of eq. 6
  double max_lengthening_force = 1.4;         ///< F_len of eq. 6: force at fast lengthening / isometric force
  double tendon_strain_at_one = 0.033;        ///< eps_0^T of eq. 4: tendon strain at F0
  double max_contraction_velocity = 10;       ///< v_max [optimal fibre lengths per second]
  double activation_time_constant = 0.015;    ///< tau_act [s] of eq. 1
  double deactivation_time_constant = 0.050;  ///< tau_deact [s] of eq. 1

  /// Throws InvalidArgument naming the field unless every constant is finite and in its open range.
  void validate(const char* where = "MuscleCurveParameters") const {
    const struct {
      const char* name;
      double value;
      double lower;  // exclusive
      double upper;  // exclusive
    } fields[] = {{"active_shape", active_shape, 0.0, 10.0},
                  {"passive_shape", passive_shape, 0.0, 50.0},
                  {"passive_strain_at_one", passive_strain_at_one, 0.0, 10.0},
                  {"force_velocity_shape", force_velocity_shape, 0.0, 10.0},
                  {"max_lengthening_force", max_lengthening_force, 1.0, 10.0},
                  {"tendon_strain_at_one", tendon_strain_at_one, 0.0, 1.0},
                  {"max_contraction_velocity", max_contraction_velocity, 0.0, 1000.0},
                  {"activation_time_constant", activation_time_constant, 0.0, 10.0},
                  {"deactivation_time_constant", deactivation_time_constant, 0.0, 10.0}};
    for (const auto& f : fields) {
      ROBOSSIS_THROW_UNLESS(std::isfinite(f.value) && f.value > f.lower && f.value < f.upper,
                            where << ": " << f.name << " = " << f.value << "; expected a finite value in (" << f.lower
                                  << ", " << f.upper << ")");
    }
  }
};

/// Thelen eq. 2: active force-length, exp(-(l - 1)^2 / gamma); 1 at the optimal length.
template <class S>
[[nodiscard]] inline S active_force_length(const MuscleCurveParameters& c, S normalized_fiber_length) noexcept {
  using std::exp;
  const S d = normalized_fiber_length - S(1);
  return exp(-d * d / S(c.active_shape));
}

/// Thelen eq. 3: passive force-length, (exp(k_PE (l - 1) / eps_0) - 1) / (exp(k_PE) - 1) above the optimal
/// length, 0 below; 1 at l = 1 + eps_0.
template <class S>
[[nodiscard]] inline S passive_force_length(const MuscleCurveParameters& c, S normalized_fiber_length) noexcept {
  using std::exp;
  if (!(normalized_fiber_length > S(1))) return S(0);
  return (exp(S(c.passive_shape) * (normalized_fiber_length - S(1)) / S(c.passive_strain_at_one)) - S(1)) /
         (exp(S(c.passive_shape)) - S(1));
}

/// Thelen eq. 6 solved for the force: the fibre force of an active element with isometric force
/// `isometric` (= a f_L) at normalised velocity v = v_fibre / ((0.25 + 0.75 a) v_max), lengthening positive.
/// Shortening: F = c (1 + v) / (1 - v / A_f), zero at v <= -1. Lengthening: F = c (1 + v k F_len) / (1 + v k)
/// with k = (2 + 2 / A_f) / (F_len - 1), rising from c to c F_len. Both branches give c at v = 0; the slope
/// there is c (1 + 1 / A_f) when shortening and twice that when lengthening (Thelen's choice of b), so the
/// curve is continuous with a kink at v = 0.
template <class S>
[[nodiscard]] inline S active_force_velocity(const MuscleCurveParameters& c, S isometric,
                                             S normalized_velocity) noexcept {
  const S v = normalized_velocity;
  const S af = S(c.force_velocity_shape);
  if (!(v > S(0))) {
    if (!(v > S(-1))) return S(0);
    return isometric * (S(1) + v) / (S(1) - v / af);
  }
  const S flen = S(c.max_lengthening_force);
  const S k = (S(2) + S(2) / af) / (flen - S(1));
  return isometric * (S(1) + v * k * flen) / (S(1) + v * k);
}

/// Thelen eq. 4: normalised tendon force from tendon strain. Exponential toe up to eps_toe = 0.609 eps_0,
/// linear above with slope 1.712 / eps_0 (F_toe = 0.33, k_toe = 3); zero for a slack tendon.
template <class S>
[[nodiscard]] inline S tendon_force_strain(const MuscleCurveParameters& c, S strain) noexcept {
  using std::exp;
  constexpr double kToeForce = 0.33;           // F_toe
  constexpr double kToeShape = 3.0;            // k_toe
  constexpr double kToeStrainRatio = 0.609;    // eps_toe / eps_0
  constexpr double kLinearSlopeRatio = 1.712;  // k_lin * eps_0
  if (!(strain > S(0))) return S(0);
  const S toe_strain = S(kToeStrainRatio * c.tendon_strain_at_one);
  if (strain <= toe_strain) {
    return S(kToeForce) / (exp(S(kToeShape)) - S(1)) * (exp(S(kToeShape) * strain / toe_strain) - S(1));
  }
  return S(kLinearSlopeRatio / c.tendon_strain_at_one) * (strain - toe_strain) + S(kToeForce);
}

}  // namespace robossis
