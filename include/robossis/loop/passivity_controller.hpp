/// @file
/// Time-domain passivity observer / controller on the device port ([Hannaford2002] in docs/references.md).
///
/// Port variables per tick n: f(n), the force the loop commands on the hand, and v(n), the hand velocity.
/// The power flowing from the hand into the virtual environment is -f . v (a pure damper f = -B v gives
/// B |v|^2 >= 0), so the observer is
///   E(n) = E(n-1) - dt f(n) . v(n)
/// and while E(n) < 0 the environment has produced energy; the controller then adds a damper
///   alpha(n) = -E(n) / (dt |v(n)|^2),   f_out(n) = f(n) - alpha(n) v(n),   E(n) += dt alpha(n) |v(n)|^2
/// that dissipates exactly that energy. Practice ([SAI2]): |v|^2 floored at `velocity_floor^2`, alpha
/// clamped at `max_damping` (then the status says so and E stays negative by the remainder).
/// Departure: Hannaford-Ryu apply alpha to the same sample's velocity; so does this (one-port, impedance
/// causality). Noexcept, no heap.
///
/// step_delayed() is the variant HapticLoop uses: there the force decided at tick n acts on the hand until
/// tick n+1 (one tick of delay, zero-order hold). Observing f(n) . v(n) would miss exactly the energy that
/// delay injects (f(n) . v(n) of a delayed spring sums to ~0), so the observer integrates the force that was
/// applied over the displacement it produced, E(n) = E(n-1) - f_applied(n-1) . (x(n) - x(n-1)), which also
/// counts whatever shaped the force after the controller (saturation, slew limit, force rise). The damping
/// alpha(n) v(n) it adds acts during the next interval and is measured at the next tick, not estimated now
/// (nothing is counted twice; E may stay negative for that one tick).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "robossis/core/check.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"

namespace robossis {

struct PassivityControllerParameters {
  double max_damping = 30.0;  ///< alpha cap [N*s/m] (SAI2 POPC; sigma.7 damping limit 30 N*s/m)
  double velocity_floor =
      kPassivityVelocityFloor;  ///< [m/s] below this speed no damping is added (alpha would blow up)
  void validate() const {
    ROBOSSIS_THROW_UNLESS(std::isfinite(max_damping) && max_damping > 0,
                          "max_damping = " << max_damping << "; expected > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(velocity_floor) && velocity_floor > 0,
                          "velocity_floor = " << velocity_floor << " m/s; expected > 0");
  }
};

enum class PassivityStatus : std::uint8_t {
  kPassive,       ///< E >= 0: force unchanged
  kDamped,        ///< E < 0 was dissipated this tick
  kSaturated,     ///< alpha hit max_damping: E still negative (the remainder is carried)
  kTooSlow,       ///< E < 0 but |v| < velocity_floor: force unchanged, E carried
  kInvalidInput,  ///< NaN/Inf or dt <= 0: zero force, observer unchanged
};

struct PassivityOutput {
  Vector3d force = Vector3d::Zero();  ///< f_out
  double alpha = 0.0;                 ///< [N*s/m] added damping
  double energy = 0.0;                ///< E after this tick [J]
  PassivityStatus status = PassivityStatus::kPassive;
};

class PassivityController {
 public:
  explicit PassivityController(const PassivityControllerParameters& p = {}) : p_(p) { p_.validate(); }

  /// One tick; see @file.
  PassivityOutput step(const Vector3d& force, const Vector3d& velocity, double dt) noexcept {
    PassivityOutput o;
    if (!(dt > 0.0) || !std::isfinite(dt) || !force.allFinite() || !velocity.allFinite()) {
      o.energy = energy_;
      o.status = PassivityStatus::kInvalidInput;
      return o;
    }
    energy_ -= dt * force.dot(velocity);
    o.force = force;
    if (energy_ < 0.0) {
      const double v2 = velocity.squaredNorm();
      if (v2 < p_.velocity_floor * p_.velocity_floor) {
        o.status = PassivityStatus::kTooSlow;
      } else {
        double alpha = -energy_ / (dt * v2);
        o.status = PassivityStatus::kDamped;
        if (alpha > p_.max_damping) {
          alpha = p_.max_damping;
          o.status = PassivityStatus::kSaturated;
        }
        o.alpha = alpha;
        o.force = force - alpha * velocity;
        energy_ += dt * alpha * v2;
        if (o.status == PassivityStatus::kDamped) energy_ = std::max(energy_, 0.0);  // rounding
      }
    }
    dissipated_ += dt * o.alpha * velocity.squaredNorm();
    o.energy = energy_;
    return o;
  }
  /// One tick of the delayed port (see @file): `applied_force` [N] acted on the hand while it moved by
  /// `displacement` [m] since the previous call; `force` is the new force, `velocity` the hand velocity now.
  /// Non-finite input or dt <= 0: zero force, observer unchanged (kInvalidInput).
  PassivityOutput step_delayed(const Vector3d& applied_force, const Vector3d& displacement, const Vector3d& force,
                               const Vector3d& velocity, double dt) noexcept {
    PassivityOutput o;
    if (!(dt > 0.0) || !std::isfinite(dt) || !applied_force.allFinite() || !displacement.allFinite() ||
        !force.allFinite() || !velocity.allFinite()) {
      o.energy = energy_;
      o.status = PassivityStatus::kInvalidInput;
      pending_damping_.setZero();
      return o;
    }
    energy_ -= applied_force.dot(displacement);
    dissipated_ += pending_damping_.dot(displacement);  // the damper of the last tick, over the motion it saw
    pending_damping_.setZero();
    o.force = force;
    if (energy_ < 0.0) {
      const double v2 = velocity.squaredNorm();
      if (v2 < p_.velocity_floor * p_.velocity_floor) {
        o.status = PassivityStatus::kTooSlow;
      } else {
        o.alpha = -energy_ / (dt * v2);
        o.status = PassivityStatus::kDamped;
        if (o.alpha > p_.max_damping) {
          o.alpha = p_.max_damping;
          o.status = PassivityStatus::kSaturated;
        }
        pending_damping_ = o.alpha * velocity;
        o.force = force - pending_damping_;
      }
    }
    o.energy = energy_;
    return o;
  }
  [[nodiscard]] double energy() const noexcept { return energy_; }  ///< E [J] (>= 0: passive so far)
  /// Energy taken out by alpha [J] (step_delayed: measured as alpha v(n) . (x(n+1) - x(n)) of the commanded damper)
  [[nodiscard]] double dissipated() const noexcept { return dissipated_; }
  void reset() noexcept {
    energy_ = dissipated_ = 0.0;
    pending_damping_.setZero();
  }
  [[nodiscard]] const PassivityControllerParameters& parameters() const noexcept { return p_; }

 private:
  PassivityControllerParameters p_;
  double energy_ = 0.0, dissipated_ = 0.0;
  Vector3d pending_damping_ = Vector3d::Zero();  // alpha v added by the last step_delayed
};

}  // namespace robossis
