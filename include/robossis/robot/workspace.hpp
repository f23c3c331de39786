/// @file
/// Joint-limit workspace of Robossis around home, swept one axis at a time (docs/robossis_kinematics.md §8, §10).
///
/// Axes, in order: x, y, z (translation of the ring centre from P0 along the base axes [m]) and rx, ry, rz
/// (rotation about the base axes through the ring centre, R = Rot(e_k, angle) R0 [rad]). A pose is
/// reachable when ik() reports every joint within limits (theta, psi, d and the spherical cone); link and
/// ring collisions are not included (check them with the contact code). For each axis the range is found
/// by marching out from home in steps and bisecting the first failure. The reachable fraction is estimated
/// by uniform sampling (seeded) of the 6-D box spanned by the six per-axis ranges, the table's shape of
/// docs/robossis_kinematics.md §8. No heap (the RNG lives on the stack); options are validated first.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>

#include "robossis/core/check.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"
#include "robossis/robot/ik.hpp"
#include "robossis/robot/model.hpp"

namespace robossis {

enum class WorkspaceAxis : int { kX = 0, kY, kZ, kRx, kRy, kRz };

[[nodiscard]] inline const char* to_string(WorkspaceAxis a) noexcept {
  constexpr const char* names[6] = {"x", "y", "z", "rx", "ry", "rz"};
  const int k = static_cast<int>(a);
  return (k >= 0 && k < 6) ? names[k] : "unknown";
}

/// Largest translation search bound [m]: ten metres is beyond any bone-holding robot.
inline constexpr double kWorkspaceMaxTranslation = 10.0;
/// Most marching steps per axis (bound / step); with about 0.2 us per IK a sweep stays below a second.
inline constexpr double kWorkspaceMaxStepsPerAxis = 1e6;
/// Most random samples for the reachable fraction (about 1 us each).
inline constexpr std::size_t kWorkspaceMaxSamples = 1000000000;

template <class S>
struct WorkspaceOptionsT {
  S max_translation = S(0.5);     ///< search bound per translation axis [m], (0, kWorkspaceMaxTranslation]
  S max_rotation = S(EIGEN_PI);   ///< search bound per rotation axis [rad], (0, pi]
  S translation_step = S(0.002);  ///< marching step [m], [max_translation / 1e6, max_translation]
  S rotation_step = S(0.01);      ///< marching step [rad], [max_rotation / 1e6, max_rotation]
  /// bisection tolerance [m or rad], > 0 (stops at double resolution too)
  S tolerance = S(kWorkspaceBisectionTolerance);
  std::size_t samples = 20000;  ///< random samples for the reachable fraction (0: skip), <= 1e9
  std::uint64_t seed = 42;

  /// Throws InvalidArgument naming the first field outside its range: a zero or tiny step, a NaN bound or
  /// a huge sample count would make the sweep run for ever.
  void validate() const {
    check_bound(max_translation, S(kWorkspaceMaxTranslation), "max_translation", "m");
    check_bound(max_rotation, S(EIGEN_PI), "max_rotation", "rad");
    check_step(translation_step, max_translation, "translation_step", "max_translation", "m");
    check_step(rotation_step, max_rotation, "rotation_step", "max_rotation", "rad");
    ROBOSSIS_THROW_UNLESS(std::isfinite(tolerance) && tolerance > S(0),
                          "workspace tolerance = " << tolerance << "; expected finite > 0 (m or rad)");
    ROBOSSIS_THROW_UNLESS(samples <= kWorkspaceMaxSamples,
                          "workspace samples = " << samples << "; expected 0 to " << kWorkspaceMaxSamples);
  }

 private:
  static void check_bound(S value, S max, const char* name, const char* unit) {
    ROBOSSIS_THROW_UNLESS(value > S(0) && value <= max,  // false for NaN
                          "workspace " << name << " = " << value << " " << unit << "; expected (0, " << max << "]");
  }
  static void check_step(S step, S bound, const char* name, const char* bound_name, const char* unit) {
    const S min_step = bound / S(kWorkspaceMaxStepsPerAxis);
    ROBOSSIS_THROW_UNLESS(step >= min_step && step <= bound,
                          "workspace " << name << " = " << step << " " << unit << "; expected [" << min_step << ", "
                                       << bound << "] (" << bound_name << " / " << kWorkspaceMaxStepsPerAxis << " to "
                                       << bound_name << ")");
  }
};

template <class S>
struct WorkspaceReportT {
  std::array<S, 6> lower{};  ///< per-axis minimum offset from home (x, y, z [m]; rx, ry, rz [rad]), <= 0
  std::array<S, 6> upper{};  ///< per-axis maximum, >= 0
  bool home_reachable = false;
  std::size_t samples = 0;
  std::size_t reachable = 0;
  S reachable_fraction = S(0);  ///< reachable / samples over the box [lower, upper]^6
};

/// Pose displaced from home by `offset` (x, y, z, rx, ry, rz): P = P0 + offset.head(3),
/// R = exp([rx, ry, rz]) R0 for the sampled box; a single-axis offset is a rotation about that base axis.
template <class S>
[[nodiscard]] inline PoseT<S> workspace_pose(const RobossisModelT<S>& model,
                                             const Vector6<NonDeduced<S>>& offset) noexcept {
  const Vector3<S> w = offset.template tail<3>();
  return {model.home_position + offset.template head<3>(), so3_exp(w) * model.home_rotation};
}

/// True when the pose is within every joint limit.
template <class S>
[[nodiscard]] inline bool reachable(const RobossisModelT<S>& model, const PoseT<S>& X_FM) noexcept {
  IkResultT<S> r;
  ik(model, X_FM.position, X_FM.rotation, r);
  return r.ok();
}

/// Extent of the reachable interval along one axis in direction sign (+1 / -1), from home. Throws
/// InvalidArgument for options outside their ranges (WorkspaceOptions::validate), an unknown axis or a
/// sign other than +-1; the sweep itself allocates nothing.
template <class S>
[[nodiscard]] inline S workspace_axis_extent(const RobossisModelT<S>& model, WorkspaceAxis axis, int sign,
                                             const WorkspaceOptionsT<S>& opt = {}) {
  opt.validate();
  const int k = static_cast<int>(axis);
  ROBOSSIS_THROW_UNLESS(k >= 0 && k < 6, "workspace axis = " << k << "; expected 0..5 (x, y, z, rx, ry, rz)");
  ROBOSSIS_THROW_UNLESS(sign == 1 || sign == -1, "workspace sign = " << sign << "; expected +1 or -1");
  const bool rot = k >= 3;
  const S step = rot ? opt.rotation_step : opt.translation_step;
  const S bound = rot ? opt.max_rotation : opt.max_translation;
  auto ok_at = [&](S value) noexcept {
    Vector6<S> off = Vector6<S>::Zero();
    off[k] = S(sign) * value;
    return reachable(model, workspace_pose(model, off));
  };
  if (!ok_at(S(0))) return S(0);
  S good = S(0), bad = bound;
  bool failed = false;
  // Multiples of the step, not a running sum: the sum's rounding would drift and could stall.
  for (long i = 1; S(i) * step <= bound; ++i) {
    const S v = S(i) * step;
    if (!ok_at(v)) {
      bad = v;
      failed = true;
      break;
    }
    good = v;
  }
  if (!failed) {
    if (ok_at(bound)) return S(sign) * bound;
    bad = bound;
  }
  while (bad - good > opt.tolerance) {
    const S mid = S(0.5) * (good + bad);
    if (mid == good || mid == bad) break;  // adjacent doubles: the tolerance is below the resolution
    if (ok_at(mid)) good = mid;
    else bad = mid;
  }
  return S(sign) * good;
}

/// Per-axis reachable ranges and the reachable fraction (see the file comment). Throws InvalidArgument
/// for options outside their ranges (WorkspaceOptions::validate).
template <class S>
[[nodiscard]] inline WorkspaceReportT<S> workspace_report(const RobossisModelT<S>& model,
                                                          const WorkspaceOptionsT<S>& opt = {}) {
  opt.validate();
  WorkspaceReportT<S> rep;
  rep.home_reachable = reachable(model, model.home());
  if (!rep.home_reachable) return rep;
  for (int k = 0; k < 6; ++k) {
    rep.lower[static_cast<std::size_t>(k)] = workspace_axis_extent(model, static_cast<WorkspaceAxis>(k), -1, opt);
    rep.upper[static_cast<std::size_t>(k)] = workspace_axis_extent(model, static_cast<WorkspaceAxis>(k), +1, opt);
  }
  std::mt19937_64 rng(opt.seed);
  std::uniform_real_distribution<S> unit(S(0), S(1));
  for (std::size_t n = 0; n < opt.samples; ++n) {
    Vector6<S> off;
    for (int k = 0; k < 6; ++k) {
      const std::size_t j = static_cast<std::size_t>(k);
      off[k] = rep.lower[j] + (rep.upper[j] - rep.lower[j]) * unit(rng);
    }
    if (reachable(model, workspace_pose(model, off))) ++rep.reachable;
  }
  rep.samples = opt.samples;
  rep.reachable_fraction = opt.samples ? S(rep.reachable) / S(opt.samples) : S(0);
  return rep;
}

using WorkspaceOptions = WorkspaceOptionsT<double>;
using WorkspaceReport = WorkspaceReportT<double>;

}  // namespace robossis
