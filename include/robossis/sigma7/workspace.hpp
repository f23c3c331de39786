/// @file
/// Reachable translational workspace of the sigma.7 delta model: the radius of the largest sphere around
/// the workspace centre c_0 (the device-frame origin) whose points are all reachable within the motor
/// limits with cond(J) below a bound. Reproduces the check of docs/sigma7_kinematics.md §4 ("a sphere of about
/// 75 mm radius around c_0 is reachable with cond(J) <= 4") for any parameter set, e.g. after fitting.
/// Offline tool: noexcept and heap-free, but O(directions x steps) evaluations, not for the haptic loop.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/SVD>

#include "robossis/core/tolerances.hpp"
#include "robossis/core/units.hpp"
#include "robossis/sigma7/model.hpp"

namespace robossis {

template <class S>
struct WorkspaceRadiusResultT {
  S radius = S(0);                                      ///< [m]
  Vector3<S> limiting_direction = Vector3<S>::UnitX();  ///< unit direction in {D} where the radius is reached
};

using WorkspaceRadiusResult = WorkspaceRadiusResultT<double>;

/// 2-norm condition number of the delta Jacobian at device position p, or +inf if p is not a valid,
/// in-limit configuration.
template <class S>
[[nodiscard]] S delta_condition_at(const Sigma7ModelT<S>& model, const Vector3<NonDeduced<S>>& p) noexcept {
  const DeltaIkResultT<S> ik = model.delta_ik(p);
  if (!ik.ok()) return std::numeric_limits<S>::infinity();
  const DeltaJacobianResultT<S> jr = model.delta_jacobian_detailed(ik.angles);
  if (!jr.ok() || jr.inverse_singular) return std::numeric_limits<S>::infinity();
  const Eigen::JacobiSVD<Matrix3<S>> svd(jr.J);
  const Vector3<S> sv = svd.singularValues();
  return sv[0] / sv[2];
}

/// Largest r such that along each of `directions` (a Fibonacci sphere) every point c_0 + t d, t <= r, has
/// delta_condition_at <= max_condition. Rays are marched in steps of `step` and refined by bisection to
/// `tolerance`; the result is the minimum over the rays.
template <class S>
[[nodiscard]] WorkspaceRadiusResultT<S> reachable_workspace_radius(
    const Sigma7ModelT<S>& model, NonDeduced<S> max_condition = S(4), int directions = 2000,
    NonDeduced<S> max_radius = S(0.2), NonDeduced<S> step = S(0.001),
    NonDeduced<S> tolerance = S(kSigma7WorkspaceRadiusTolerance)) noexcept {
  WorkspaceRadiusResultT<S> out;
  out.radius = max_radius;
  const S pi = S(kPi);
  const S golden = pi * (S(3) - std::sqrt(S(5)));
  const auto good = [&](const Vector3<S>& p) { return delta_condition_at(model, p) <= max_condition; };
  if (!good(Vector3<S>::Zero())) {
    out.radius = S(0);
    return out;
  }
  for (int k = 0; k < directions; ++k) {
    const S z = S(1) - (S(2) * S(k) + S(1)) / S(directions);
    const S rxy = std::sqrt(std::max(S(0), S(1) - z * z));
    const Vector3<S> d(rxy * std::cos(golden * S(k)), rxy * std::sin(golden * S(k)), z);
    S lo = S(0), hi = -S(1);
    for (S t = step; t <= out.radius + step; t += step) {  // no ray can do better than the current minimum
      if (!good(t * d)) {
        hi = t;
        break;
      }
      lo = t;
    }
    if (hi < S(0)) continue;  // good up to the current minimum
    while (hi - lo > tolerance) {
      const S mid = (lo + hi) / S(2);
      (good(mid * d) ? lo : hi) = mid;
    }
    if (lo < out.radius) {
      out.radius = lo;
      out.limiting_direction = d;
    }
  }
  return out;
}

}  // namespace robossis
