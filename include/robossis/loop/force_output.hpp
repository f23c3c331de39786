/// @file
/// Stage 5 of the haptic loop: force output. The contact wrench goes back to the device frame through the
/// registration (R_FD^T) and the gains, then in this order: [passivity controller] -> saturation to the
/// device capabilities (direction kept, flagged) -> force enable wait and force rise -> force-rate (slew)
/// limit -> a command with an expiry (sample time + lifetime). The loop writes it.
/// - Passivity (opt-in; loop/passivity_controller.hpp, step_delayed): the observer integrates the force
///   written last tick over the handle displacement it produced; not observable right after a rejected
///   sample (the interval that ended in it is lost).
/// - Enable wait (CHAI3D): after reset() and rearm() the rise does not begin while the requested force is
///   above force_enable_threshold (zero meanwhile, force_waiting), so enabling with the hand pressed into
///   the bone gives no force step. A recovery from rejected samples only rises again (no wait: the hand
///   would sink into the bone).
/// - Slew limit last, from what was written last tick, so |dF| <= rate dt holds on the output.
/// - A rejected sample, an invalid dt: zero at once, not slewed down (safety beats smoothness; a stale or
///   NaN sample means the force is no longer grounded in where the hand is).
/// Noexcept, no heap on the tick.
#pragma once

#include <algorithm>

#include "robossis/core/norm_limits.hpp"
#include "robossis/core/spatial.hpp"
#include "robossis/core/types.hpp"
#include "robossis/device/haptic_device.hpp"
#include "robossis/loop/haptic_loop_config.hpp"
#include "robossis/loop/haptic_snapshot.hpp"
#include "robossis/loop/passivity_controller.hpp"
#include "robossis/teleop/finite_entries.hpp"
#include "robossis/teleop/mapper.hpp"

namespace robossis {

class ForceOutput {
 public:
  /// Throws InvalidArgument for bad passivity parameters.
  explicit ForceOutput(const HapticLoopConfig& config)
      : passivity_(config.passivity),
        force_gain_(config.force_gain),
        torque_gain_(config.torque_gain),
        command_lifetime_(config.command_lifetime),
        rise_time_(config.force_rise_time),
        enable_threshold_(config.force_enable_threshold),
        force_rate_limit_(config.force_rate_limit),
        torque_rate_limit_(config.torque_rate_limit),
        passivity_control_(config.passivity_control) {}

  /// Saturation limits from the device capabilities.
  void set_capabilities(const DeviceCapabilities& caps) noexcept {
    max_force_ = caps.max_force;
    max_torque_ = caps.max_torque;
  }
  /// A new session at loop time `time` with the handle at `handle_position`: the passivity observer
  /// starts from zero, nothing was written, and the enable wait and the rise start again.
  void reset(const Vector3d& handle_position, double time) noexcept {
    passivity_.reset();
    last_written_ = DeviceCommand{};
    restart_rise(handle_position, time);
  }
  /// The enable wait and the rise start again from zero (a re-enable); the passivity observer and the
  /// slew limit keep their history.
  void rearm(const Vector3d& handle_position, double time, ForceOutputResult& out) noexcept {
    restart_rise(handle_position, time);
    out.force_ramp = 0.0;
  }
  /// The per-tick fields that a tick reports as zero unless this stage sets them.
  void clear(ForceOutputResult& out) noexcept {
    out.force_saturated = out.torque_saturated = false;
    out.force_slew_limited = out.torque_slew_limited = false;
    out.force_waiting = false;
    out.force_D_request.setZero();
    out.torque_D_request.setZero();
    out.force_status = LoopStatus::kOk;
    out.passivity_alpha = 0.0;
    out.passivity_status = PassivityStatus::kPassive;
  }

  /// The force for an accepted sample: `wrench_F` is the contact wrench in {F}, `stability_refused` zeroes
  /// the request (StabilityAction::kRefuse), `time` is the loop time, dt the tick.
  const ForceOutputResult& render(const SampleGateResult& sample, const Wrench& wrench_F, const TeleopMapper& mapper,
                                  bool stability_refused, double time, double dt, ForceOutputResult& out) noexcept {
    const DeviceReading& r = sample.reading;
    if (sample.sample_recovered) rise_start_ = time;
    DeviceCommand c;
    out.force_D_request = force_gain_ * mapper.to_device(wrench_F.force);
    out.torque_D_request = torque_gain_ * mapper.to_device(wrench_F.torque);
    if (stability_refused) {
      out.force_status = LoopStatus::kStabilityRefused;  // zero force
    } else if (all_entries_finite(out.force_D_request) && all_entries_finite(out.torque_D_request)) {
      c.force_D = out.force_D_request;
      c.torque_D = out.torque_D_request;
      if (passivity_control_) damp(r, dt, c, out);
      out.force_saturated = saturate_norm(c.force_D, max_force_);
      out.torque_saturated = saturate_norm(c.torque_D, max_torque_);
    } else {  // cannot happen for finite poses; never a NaN to the device, and never silently
      out.force_status = LoopStatus::kNonFiniteData;
    }
    handle_position_ = r.X_DH.position;
    observable_ = true;
    out.force_ramp = rise(out, time);
    c.force_D *= out.force_ramp;
    c.torque_D *= out.force_ramp;
    if (force_rate_limit_ > 0)
      out.force_slew_limited = slew_limit(c.force_D, last_written_.force_D, force_rate_limit_ * dt);
    if (torque_rate_limit_ > 0)
      out.torque_slew_limited = slew_limit(c.torque_D, last_written_.torque_D, torque_rate_limit_ * dt);
    c.expiry = r.time + command_lifetime_;
    return finish(c, out);
  }
  /// Zero force for a rejected sample, expiring at once at `expiry` (the last finite device time).
  const ForceOutputResult& withhold(double expiry, ForceOutputResult& out) noexcept {
    DeviceCommand c;
    c.expiry = expiry;
    out.force_ramp = 0.0;
    observable_ = false;
    return finish(c, out);
  }
  /// Zero force outside a tick (start(), an invalid dt): only the command changes.
  const ForceOutputResult& zero(double expiry, ForceOutputResult& out) noexcept {
    DeviceCommand c;
    c.expiry = expiry;
    out.command = c;
    last_written_ = c;
    return out;
  }

  [[nodiscard]] const PassivityController& passivity_controller() const noexcept { return passivity_; }

 private:
  void restart_rise(const Vector3d& handle_position, double time) noexcept {
    rise_start_ = time;
    waiting_ = enable_threshold_ > 0.0;
    handle_position_ = handle_position;
    observable_ = true;
  }
  // Energy of the last interval: the force written then, over the handle motion since (one tick of delay).
  void damp(const DeviceReading& r, double dt, DeviceCommand& c, ForceOutputResult& out) noexcept {
    const Vector3d applied = observable_ ? last_written_.force_D : Vector3d::Zero();
    const Vector3d moved = observable_ ? Vector3d(r.X_DH.position - handle_position_) : Vector3d::Zero();
    const PassivityOutput po = passivity_.step_delayed(applied, moved, c.force_D, r.V_D.linear, dt);
    c.force_D = po.force;
    out.passivity_alpha = po.alpha;
    out.passivity_status = po.status;
  }
  // Enable wait, then the rise factor. While the request is above the threshold the rise start moves along
  // with the loop time, so the rise runs from the last zero tick (!(<=): a NaN request keeps waiting).
  double rise(ForceOutputResult& out, double time) noexcept {
    if (waiting_) {
      if (!(out.force_D_request.norm() <= enable_threshold_)) {
        rise_start_ = time;
        out.force_waiting = true;
      } else {
        waiting_ = false;
      }
    }
    if (out.force_waiting) return 0.0;
    return rise_time_ > 0 ? std::min(1.0, (time - rise_start_) / rise_time_) : 1.0;
  }
  const ForceOutputResult& finish(const DeviceCommand& c, ForceOutputResult& out) noexcept {
    out.command = c;
    last_written_ = c;
    out.passivity_energy = passivity_.energy();
    out.passivity_dissipated = passivity_.dissipated();
    return out;
  }

  PassivityController passivity_;
  double force_gain_, torque_gain_, command_lifetime_, rise_time_, enable_threshold_;
  double force_rate_limit_, torque_rate_limit_;
  bool passivity_control_;
  double max_force_ = 0.0, max_torque_ = 0.0;
  DeviceCommand last_written_{};
  Vector3d handle_position_ = Vector3d::Zero();  // at the last accepted sample (passivity observer)
  double rise_start_ = 0.0;                      // loop time the force rise starts from
  bool waiting_ = false;                         // the enable wait is on
  bool observable_ = false;                      // the last interval ended in an accepted sample
};

}  // namespace robossis
