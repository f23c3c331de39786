/// @file
/// The stability guard (loop/stability_guard.hpp) as the loop runs it: at construction, at start() and
/// whenever the mapper's motion scale or velocity cap changes (set_motion_scale(), or a change through
/// mapper() noticed by the next tick). The result is always reported; StabilityAction decides what else
/// happens: kClamp applies the guard's clamped k, c, kRefuse refuses the configuration (a throw where the
/// caller can take it, zero force in a tick). The guard's inputs are prepared once, so a run is noexcept
/// and allocates nothing. Counts its runs and the runs whose bounds did not hold.
#pragma once

#include <cstdint>

#include "robossis/contact/bone_model.hpp"
#include "robossis/contact/penalty_force.hpp"
#include "robossis/core/check.hpp"
#include "robossis/device/haptic_device.hpp"
#include "robossis/loop/haptic_loop_config.hpp"
#include "robossis/loop/haptic_snapshot.hpp"
#include "robossis/loop/loop_status.hpp"
#include "robossis/loop/stability_guard.hpp"
#include "robossis/teleop/mapper.hpp"

namespace robossis {

class StabilityMonitor {
 public:
  /// `bones` must outlive the monitor (the tunnelling check reads their half extents).
  StabilityMonitor(const HapticLoopConfig& config, const BoneModel& bones) noexcept
      : settings_(config.stability),
        configured_penalty_(config.penalty),
        force_gain_(config.force_gain),
        bones_(bones) {
    penalty_ = config.penalty;
  }
  /// The device side of the guard's input (copied once here: a run must not copy the name string).
  void set_capabilities(const DeviceCapabilities& caps) {
    guard_input_.rate_hz = settings_.rate_hz;
    guard_input_.stiffness = configured_penalty_.stiffness;
    guard_input_.damping = configured_penalty_.damping;
    guard_input_.force_gain = force_gain_;
    guard_input_.delay = settings_.delay;
    guard_input_.physical_damping = settings_.physical_damping;
    guard_input_.capabilities = caps;
    guard_input_.safety = settings_.safety;
    guard_input_.policy = StabilityPolicy::kClamp;  // always ask for the clamped values; the action decides
  }
  /// Forget the run counts (a new session).
  void reset() noexcept { runs_ = warnings_ = 0; }

  /// Runs the guard and the tunnelling check for the mapper's scale and cap and applies the action.
  /// Returns false when a bound does not hold.
  bool run(const TeleopMapper& mapper) noexcept {
    guard_input_.motion_scale = mapper.scale();
    checked_max_velocity_ = mapper.max_linear_velocity();
    ++runs_;
    if (force_gain_ > 0.0) {
      guard_result_ = evaluate_stability(guard_input_);
    } else {  // nothing is rendered: nothing to bound
      guard_result_ = StabilityGuardResult{};
      guard_result_.stiffness = guard_input_.stiffness;
      guard_result_.damping = guard_input_.damping;
    }
    tunnelling_ = evaluate_tunnelling(bones_, checked_max_velocity_, settings_.rate_hz, settings_.tunnelling_fraction);
    const bool ok = guard_result_.status == StabilityStatus::kOk && tunnelling_.ok;
    if (!ok) ++warnings_;
    penalty_ = configured_penalty_;
    clamped_ = false;
    if (settings_.action == StabilityAction::kClamp && guard_result_.status == StabilityStatus::kClamped) {
      penalty_.stiffness = guard_result_.stiffness;
      penalty_.damping = guard_result_.damping;
      clamped_ = true;
    }
    refused_ = settings_.action == StabilityAction::kRefuse && !ok;
    return ok;
  }
  /// run(); under kRefuse a failed run throws InvalidArgument naming the values (`where` first).
  void run_or_throw(const TeleopMapper& mapper, const char* where) {
    if (run(mapper) || settings_.action != StabilityAction::kRefuse) return;
    const StabilityGuardResult& r = guard_result_;
    ROBOSSIS_THROW_UNLESS(false,
                          where << ": the stability guard refuses the configuration (stability.action = refuse): "
                                << "motion scale " << guard_input_.motion_scale << ", hand stiffness "
                                << r.hand_stiffness << " N/m (limit " << r.stiffness_limit << "), hand damping "
                                << r.hand_damping << " N s/m (limit " << r.damping_limit << "), passivity margin "
                                << r.passivity_margin << " N s/m (expected > 0); tunnelling step " << tunnelling_.step
                                << " m vs " << settings_.tunnelling_fraction << " x smallest half extent "
                                << tunnelling_.smallest_half_extent << " m");
  }
  /// Re-run when the scale or the cap changed since the last run (a few flops, no heap).
  void follow(const TeleopMapper& mapper) noexcept {
    if (mapper.scale() != guard_input_.motion_scale || mapper.max_linear_velocity() != checked_max_velocity_)
      (void)run(mapper);
  }
  void report(StabilityReport& out) const noexcept {
    out.stability = guard_result_;
    out.tunnelling = tunnelling_;
    out.stability_scale = guard_input_.motion_scale;
    out.stability_clamped = clamped_;
    out.penalty = penalty_;
  }

  [[nodiscard]] const StabilityGuardResult& result() const noexcept { return guard_result_; }
  [[nodiscard]] const TunnellingCheck& tunnelling() const noexcept { return tunnelling_; }
  /// Penalty parameters in use (the config's, or the guard's clamp under StabilityAction::kClamp).
  [[nodiscard]] const PenaltyParameters& penalty() const noexcept { return penalty_; }
  /// kRefuse and the last run failed: the loop renders zero force.
  [[nodiscard]] bool refused() const noexcept { return refused_; }
  [[nodiscard]] bool refuses_failures() const noexcept { return settings_.action == StabilityAction::kRefuse; }
  [[nodiscard]] std::uint64_t runs() const noexcept { return runs_; }
  [[nodiscard]] std::uint64_t warnings() const noexcept { return warnings_; }

 private:
  LoopStabilitySettings settings_;
  PenaltyParameters configured_penalty_;
  double force_gain_;
  const BoneModel& bones_;
  StabilityGuardInput guard_input_{};
  StabilityGuardResult guard_result_{};
  TunnellingCheck tunnelling_{};
  PenaltyParameters penalty_{};
  double checked_max_velocity_ = 0.0;
  bool clamped_ = false, refused_ = false;
  std::uint64_t runs_ = 0, warnings_ = 0;
};

}  // namespace robossis
