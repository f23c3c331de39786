/// @file
/// Every real assembly mode of Robossis for given actuated joints, from a cold start (docs/robossis_kinematics.md
/// §6, "Number of solutions": up to 16, the 3-RPS-type "three points on three circles" problem).
///
/// Method (a 1-D sweep, a departure from the degree-16 polynomial of 1.7, which is ill-conditioned to
/// form numerically): for each passive angle psi_1 on a fine grid over [-pi, pi), B_1 is fixed, and
/// g_12 = 0 and g_13 = 0 are each of the form a sin psi + b cos psi = c, solved in closed form for psi_2 and
/// psi_3 (two branches each). The remaining residual f(psi_1) = g_23 on each of the 4 branch pairs is
/// scanned for sign changes and near-zero local minima (tangential roots); every bracket is refined by
/// bisection and polished by the Newton solver of fk.hpp on the full 3x3 system; duplicates are merged.
/// Roots closer than one grid step to a branch end (where the two branches of psi_2 or psi_3 meet) are
/// also seeded from the last valid sample of both branches. This finds all real roots that are separated
/// by more than the grid resolution (2048 samples by default); a root pair closer than that can be missed.
///
/// Fixed-size result (no heap), noexcept. The "current" mode is the one nearest (in wrapped psi) to a
/// reference, e.g. the warm-start or previous solution: that is the branch the run-time FK is on.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"
#include "robossis/robot/fk.hpp"
#include "robossis/robot/model.hpp"

namespace robossis {

template <class S>
struct AssemblyModeT {
  Vector3<S> position = Vector3<S>::Zero();
  Matrix3<S> rotation = Matrix3<S>::Identity();
  Vector3<S> passive_angles = Vector3<S>::Zero();  ///< psi_i, wrapped to (-pi, pi]
  S residual = S(0);                               ///< [m], as FkResult::residual
  bool within_limits = false;                      ///< psi and cone within limits (d, theta are inputs)
};

template <class S>
struct AssemblyModesT {
  static constexpr int kMaxModes = 16;
  std::array<AssemblyModeT<S>, kMaxModes> modes{};
  int count = 0;
  int current = -1;        ///< index of the mode nearest the reference psi (-1 without a reference or modes)
  bool truncated = false;  ///< more than kMaxModes distinct candidates were found (should not happen)
};

/// Default grid samples over psi_1 (a step of 3e-3 rad): roots farther apart than that are all found.
inline constexpr int kAssemblyModeSamples = 2048;
/// Fewest grid samples assembly_modes accepts; fewer returns no modes.
inline constexpr int kAssemblyModeMinSamples = 8;
/// Bisection steps on a sign change of f(psi_1): 40 halvings shrink a grid step by 1e12, leaving the Newton
/// polish a start well inside its basin.
inline constexpr int kAssemblyModeBisectionSteps = 40;
/// Iteration budget of the Newton polish of each candidate, above the run-time FK's kFkMaxIterations: a
/// candidate seeded at a branch end can start farther from its root than a warm start.
inline constexpr int kAssemblyModePolishIterations = 60;

template <class S>
struct AssemblyModeOptionsT {
  int samples = kAssemblyModeSamples;  ///< grid over psi_1
  S dedupe = S(kAssemblyModeDedupe);   ///< two solutions closer than this in every wrapped psi are one mode [rad]
};

namespace detail {

/// Solutions of alpha sin x + beta cos x = gamma: x = atan2(alpha, beta) +- acos(gamma / rho).
template <class S>
inline bool solve_sin_cos(S alpha, S beta, S gamma, S& x_plus, S& x_minus) noexcept {
  const S rho = std::sqrt(alpha * alpha + beta * beta);
  if (!(rho > S(0))) return false;
  const S ratio = gamma / rho;
  if (ratio > S(1) || ratio < S(-1)) return false;
  const S phase = std::atan2(alpha, beta), half = std::acos(ratio);
  x_plus = phase + half;
  x_minus = phase - half;
  return true;
}

/// psi_j such that |B_1 - B_j(psi_j)|^2 = l2 on circle c (branch +1 / -1).
template <class S>
inline bool partner_angles(const LegCircleT<S>& c, const Vector3<NonDeduced<S>>& B1, S l2, S& plus, S& minus) noexcept {
  const Vector3<S> D = B1 - c.center;
  // |D - p s - q c|^2 = l2 -> 2 D.p s + 2 D.q c = |D|^2 + d^2 - l2 (|p| = |q| = d, p . q = 0)
  return solve_sin_cos(S(2) * D.dot(c.p), S(2) * D.dot(c.q), D.squaredNorm() + c.p.squaredNorm() - l2, plus, minus);
}

/// f(psi_1) on branch pair (b2, b3); false where a branch does not exist.
template <class S>
inline bool branch_residual(const std::array<LegCircleT<S>, 3>& c, const Vector3<NonDeduced<S>>& l2, S psi1, int b2,
                            int b3, Vector3<S>& psi, S& f) noexcept {
  const Vector3<S> B1 = c[0].point(psi1);
  S p2[2], p3[2];
  if (!partner_angles(c[1], B1, l2[0], p2[0], p2[1])) return false;
  if (!partner_angles(c[2], B1, l2[2], p3[0], p3[1])) return false;
  psi = Vector3<S>(psi1, p2[b2], p3[b3]);
  f = (c[1].point(psi[1]) - c[2].point(psi[2])).squaredNorm() - l2[1];
  return true;
}

/// One assembly_modes run: the leg circles for the given joints, the ring triangle, the options of the
/// Newton polish, and the table the modes go into.
template <class S>
struct AssemblyModeSearchT {
  const RobossisModelT<S>& model;
  Vector3<S> lengths;
  std::array<LegCircleT<S>, 3> c;
  RingTriangleT<S> tri;
  FkOptionsT<S> polish;
  S dedupe;
  AssemblyModesT<S>& out;

  /// True when psi and cone of a solution with spherical centres B are within the leg limits.
  [[nodiscard]] bool within_limits(const std::array<Vector3<S>, 3>& B, const Vector3<S>& psi,
                                   const Matrix3<S>& rotation) const noexcept {
    bool within = true;
    for (std::size_t i = 0; i < 3; ++i) {
      const LegT<S>& leg = model.legs[i];
      const S ps = psi[static_cast<Eigen::Index>(i)];
      const Vector3<S> u = (B[i] - leg.base_anchor) / lengths[static_cast<Eigen::Index>(i)];
      const S kappa = std::acos(std::clamp(u.dot(rotation * leg.socket_rotation.col(2)), S(-1), S(1)));
      within = within && leg.passive.contains(ps) && kappa <= leg.cone_limit;
    }
    return within;
  }

  /// True when a mode already in the table is within `dedupe` of psi in every wrapped angle.
  [[nodiscard]] bool known(const Vector3<S>& psi) const noexcept {
    for (int m = 0; m < out.count; ++m) {
      const Vector3<S>& q = out.modes[static_cast<std::size_t>(m)].passive_angles;
      bool same = true;
      for (int k = 0; k < 3; ++k) same = same && std::abs(wrap_angle(psi[k] - q[k])) <= dedupe;
      if (same) return true;
    }
    return false;
  }

  /// Polish psi with the FK Newton solver and add the solution unless the polish fails or it is known.
  void add_candidate(Vector3<S> psi) const noexcept {
    std::array<Vector3<S>, 3> B;
    const int it = fk_solve_passive(c, tri.l2, psi, polish, B);
    if (it < 0) return;
    for (int k = 0; k < 3; ++k) psi[k] = wrap_angle(psi[k]);
    if (known(psi)) return;
    if (out.count >= AssemblyModesT<S>::kMaxModes) {
      out.truncated = true;
      return;
    }
    AssemblyModeT<S>& mode = out.modes[static_cast<std::size_t>(out.count++)];
    mode.passive_angles = psi;
    tri.pose_from_points(B, mode.position, mode.rotation);
    mode.residual = std::max({std::abs((B[0] - B[1]).norm() - std::sqrt(tri.l2[0])),
                              std::abs((B[1] - B[2]).norm() - std::sqrt(tri.l2[1])),
                              std::abs((B[0] - B[2]).norm() - std::sqrt(tri.l2[2]))});
    mode.within_limits = within_limits(B, psi, mode.rotation);
  }

  /// Bisection of f on [lo, hi] (f changes sign, f(lo) = f_lo); returns the psi of the last valid midpoint
  /// (psi_hi if none is).
  [[nodiscard]] Vector3<S> bisect(S lo, S hi, S f_lo, int b2, int b3, const Vector3<S>& psi_hi) const noexcept {
    Vector3<S> psi_mid = psi_hi;
    for (int it = 0; it < kAssemblyModeBisectionSteps; ++it) {
      const S mid = S(0.5) * (lo + hi);
      S f_mid;
      if (!branch_residual(c, tri.l2, mid, b2, b3, psi_mid, f_mid)) break;
      if ((f_mid <= S(0)) == (f_lo <= S(0))) {
        lo = mid;
        f_lo = f_mid;
      } else {
        hi = mid;
      }
    }
    return psi_mid;
  }

  /// Scan f(psi_1) on branch pair (b2, b3) over n grid steps and add a candidate for every sign change,
  /// near-zero local minimum (tangential root) and branch end.
  void sweep(int n, int b2, int b3) const noexcept {
    const S h = S(2 * EIGEN_PI) / S(n);
    const S l_scale = tri.l2.maxCoeff();
    Vector3<S> psi_prev, psi_cur, psi_prev2;
    S f_prev = S(0), f_cur = S(0), f_prev2 = S(0);
    bool v_prev = false, v_prev2 = false;
    for (int k = 0; k <= n; ++k) {
      const S x = -S(EIGEN_PI) + h * S(k);
      const bool v_cur = branch_residual(c, tri.l2, x, b2, b3, psi_cur, f_cur);
      if (v_cur && v_prev) {
        if ((f_prev <= S(0)) != (f_cur <= S(0))) add_candidate(bisect(x - h, x, f_prev, b2, b3, psi_cur));
        if (v_prev2 && std::abs(f_prev) < std::abs(f_prev2) && std::abs(f_prev) < std::abs(f_cur) &&
            std::abs(f_prev) < S(kAssemblyModeTangentialRoot) * l_scale)
          add_candidate(psi_prev);  // possible tangential (double) root
      }
      if (!v_cur && v_prev) {
        // Branch end: seed from both sides of the last valid sample.
        add_candidate(psi_prev);
        Vector3<S> other;
        S f_other;
        if (branch_residual(c, tri.l2, x - h, 1 - b2, 1 - b3, other, f_other)) add_candidate(other);
      }
      if (v_cur && !v_prev && k > 0) add_candidate(psi_cur);
      psi_prev2 = psi_prev;
      f_prev2 = f_prev;
      v_prev2 = v_prev;
      psi_prev = psi_cur;
      f_prev = f_cur;
      v_prev = v_cur;
    }
    (void)psi_prev2;
  }
};

/// Set out.current to the mode nearest `reference` (max wrapped passive-angle difference).
template <class S>
inline void select_current_mode(AssemblyModesT<S>& out, const Vector3<NonDeduced<S>>& reference) noexcept {
  S best = std::numeric_limits<S>::infinity();
  for (int m = 0; m < out.count; ++m) {
    const Vector3<NonDeduced<S>>& q = out.modes[static_cast<std::size_t>(m)].passive_angles;
    S dist = S(0);
    for (int k = 0; k < 3; ++k) dist = std::max(dist, std::abs(wrap_angle(q[k] - reference[k])));
    if (dist < best) {
      best = dist;
      out.current = m;
    }
  }
}

}  // namespace detail

/// All real assembly modes for (lengths, angles). `reference` (optional) selects `current`.
template <class S>
inline void assembly_modes(const RobossisModelT<S>& model, const Vector3<NonDeduced<S>>& lengths,
                           const Vector3<NonDeduced<S>>& angles, AssemblyModesT<S>& out,
                           const Vector3<NonDeduced<S>>* reference = nullptr,
                           const AssemblyModeOptionsT<S>& opt = {}) noexcept {
  out = AssemblyModesT<S>{};
  if (!lengths.allFinite() || !angles.allFinite() || !(lengths.minCoeff() > S(0)) ||
      opt.samples < kAssemblyModeMinSamples)
    return;
  detail::AssemblyModeSearchT<S> search{model, lengths, {}, RingTriangleT<S>::from(model), {}, opt.dedupe, out};
  for (std::size_t i = 0; i < 3; ++i)
    search.c[i] =
        LegCircleT<S>::from(model.legs[i], lengths[static_cast<Eigen::Index>(i)], angles[static_cast<Eigen::Index>(i)]);
  search.polish.max_iterations = kAssemblyModePolishIterations;
  search.polish.check_limits = false;
  for (int b2 = 0; b2 < 2; ++b2) {
    for (int b3 = 0; b3 < 2; ++b3) search.sweep(opt.samples, b2, b3);
  }
  if (reference != nullptr) detail::select_current_mode(out, *reference);
}

/// Returning overload.
template <class S>
[[nodiscard]] inline AssemblyModesT<S> assembly_modes(const RobossisModelT<S>& model,
                                                      const Vector3<NonDeduced<S>>& lengths,
                                                      const Vector3<NonDeduced<S>>& angles,
                                                      const Vector3<NonDeduced<S>>* reference = nullptr,
                                                      const AssemblyModeOptionsT<S>& opt = {}) noexcept {
  AssemblyModesT<S> r;
  assembly_modes(model, lengths, angles, r, reference, opt);
  return r;
}

using AssemblyMode = AssemblyModeT<double>;
using AssemblyModes = AssemblyModesT<double>;
using AssemblyModeOptions = AssemblyModeOptionsT<double>;

}  // namespace robossis
