/// @file
/// Last pass of a TeleopMapper step: the workspace guard. A target whose IK status is not ok is never
/// returned; the guard holds the last reachable target (kHold) or moves to the boundary point along the
/// increment (kBoundary: bisection on the fraction of the increment, from the previous target, which is
/// reachable by invariant). The guard keeps the IK of the target it accepted, so that a caller on the same
/// robot need not solve it again. It holds its own copy of the robot model. Noexcept, no heap on the step.
#pragma once

#include <cstdint>
#include <string>

#include "robossis/core/check.hpp"
#include "robossis/robot/ik.hpp"
#include "robossis/robot/model.hpp"
#include "robossis/teleop/mapper_increment.hpp"
#include "robossis/teleop/mapper_mode.hpp"
#include "robossis/teleop/mapper_output.hpp"
#include "robossis/teleop/mapper_status.hpp"
#include "robossis/teleop/mapper_target.hpp"

namespace robossis {

enum class WorkspaceGuardMode : std::uint8_t {
  kOff,       ///< targets are not checked
  kHold,      ///< an unreachable target is replaced by the last reachable one
  kBoundary,  ///< an unreachable target is replaced by the farthest reachable point along the increment
};

[[nodiscard]] inline const char* to_string(WorkspaceGuardMode g) noexcept {
  switch (g) {
    case WorkspaceGuardMode::kOff: return "off";
    case WorkspaceGuardMode::kHold: return "hold";
    case WorkspaceGuardMode::kBoundary: return "boundary";
  }
  return "?";
}

/// "off", "hold" or "boundary"; throws InvalidArgument otherwise.
[[nodiscard]] inline WorkspaceGuardMode workspace_guard_mode_from_string(const std::string& s) {
  if (s == "off") return WorkspaceGuardMode::kOff;
  if (s == "hold") return WorkspaceGuardMode::kHold;
  ROBOSSIS_THROW_UNLESS(s == "boundary", "guard mode = '" << s << "'; expected 'off', 'hold' or 'boundary'");
  return WorkspaceGuardMode::kBoundary;
}

/// Bisection steps of the boundary guard: the fraction it lets through is within 2^-30 of the boundary,
/// far below the resolution of a device increment.
inline constexpr int kWorkspaceGuardBisectionSteps = 30;

class WorkspaceGuard {
 public:
  /// Check targets with the IK of `model` (copied). Throws InvalidArgument for an invalid model.
  void set(const RobossisModel& model, WorkspaceGuardMode mode) {
    model.validate();
    model_ = model;
    mode_ = mode;
    ++version_;
  }
  void disable() noexcept { mode_ = WorkspaceGuardMode::kOff; }

  [[nodiscard]] WorkspaceGuardMode mode() const noexcept { return mode_; }
  [[nodiscard]] bool on() const noexcept { return mode_ != WorkspaceGuardMode::kOff; }
  [[nodiscard]] const RobossisModel& model() const noexcept { return model_; }
  /// Incremented by every set() (lets a caller cache facts about model()).
  [[nodiscard]] std::uint64_t version() const noexcept { return version_; }
  /// The IK of the target the last limit() accepted, or nullptr (guard off, target refused, or forgotten).
  [[nodiscard]] const IkResult* accepted_target_ik() const noexcept { return target_ik_valid_ ? &ik_ : nullptr; }
  void forget_target() noexcept { target_ik_valid_ = false; }

  /// Check `target`, the whole increment `inc` away from `from`. If it is unreachable, replace it by `from`
  /// (kHold, or no reachable fraction) or by the boundary point, scale `inc` to the fraction let through,
  /// and say so in `out` (status, guard_fraction, guard_ik).
  void limit(const MapperTarget& from, MapperMode mode, MapperIncrement& inc, MapperTarget& target,
             MapperOutput& out) noexcept {
    target_ik_valid_ = false;
    if (mode_ == WorkspaceGuardMode::kOff) return;
    ik(model_, target.position, target.rotation, ik_);
    target_ik_valid_ = ik_.ok();
    if (ik_.ok()) return;
    out.guard_ik = ik_.status;
    const double fraction = mode_ == WorkspaceGuardMode::kBoundary ? reachable_fraction(from, mode, inc) : 0.0;
    out.guard_fraction = fraction;
    if (fraction > 0.0) {
      out.status = MapperStatus::kGuardBoundary;
      target = target_along(from, mode, fraction, inc);
    } else {  // hold exactly (no re-orthonormalisation drift)
      out.status = MapperStatus::kGuardHeld;
      target = from;
    }
    inc.linear *= fraction;
    inc.angular *= fraction;
  }

 private:
  // Largest reachable fraction of `inc` found by bisection (0 when none is).
  double reachable_fraction(const MapperTarget& from, MapperMode mode, const MapperIncrement& inc) noexcept {
    double lo = 0.0, hi = 1.0;
    for (int step = 0; step < kWorkspaceGuardBisectionSteps; ++step) {
      const double mid = 0.5 * (lo + hi);
      const MapperTarget candidate = target_along(from, mode, mid, inc);
      ik(model_, candidate.position, candidate.rotation, ik_);
      (ik_.ok() ? lo : hi) = mid;
    }
    return lo;
  }

  WorkspaceGuardMode mode_ = WorkspaceGuardMode::kOff;
  RobossisModel model_{};
  IkResult ik_{};
  bool target_ik_valid_ = false;
  std::uint64_t version_ = 0;
};

}  // namespace robossis
