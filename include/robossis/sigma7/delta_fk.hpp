/// @file
/// Delta forward kinematics in {Δ}: model angles θ -> effector centre, closed form by intersecting three
/// spheres. Implements docs/sigma7_kinematics.md §6 (paper IV.B: the delta of the sigma.7 gives the 3 DoF of
/// translation). Noexcept, no heap; failures come back as a status.
#pragma once

#include <cmath>

#include "robossis/core/tolerances.hpp"
#include "robossis/core/units.hpp"
#include "robossis/sigma7/delta_geometry.hpp"

namespace robossis {

enum class DeltaFkStatus {
  kOk,            ///< position holds the branch below the base
  kNoSolution,    ///< the three spheres do not meet (h² < 0): no assembly for these angles
  kDegenerate,    ///< two sphere centres coincide or the three are collinear (no unique circle)
  kInvalidInput,  ///< an angle is NaN, infinite or beyond one turn (|θ| > kDeltaMaxAngle): not a joint reading
  kJointLimit,    ///< device state (state_from_joints): a joint outside the model's limits
};

/// Largest |model angle| delta_fk accepts [rad]: one turn. The motors' ranges are far inside it; a larger
/// value (1e308, a unit mix-up) is garbage, not an angle to reduce.
inline constexpr double kDeltaMaxAngle = 2.0 * kPi;

[[nodiscard]] inline const char* to_string(DeltaFkStatus s) noexcept {
  switch (s) {
    case DeltaFkStatus::kOk: return "ok";
    case DeltaFkStatus::kNoSolution: return "no_solution";
    case DeltaFkStatus::kDegenerate: return "degenerate";
    case DeltaFkStatus::kInvalidInput: return "invalid_input";
    case DeltaFkStatus::kJointLimit: return "joint_limit";
  }
  return "unknown";
}

template <class S>
struct DeltaFkResultT {
  Vector3<S> position = Vector3<S>::Zero();  ///< effector centre [m]; zero unless ok()
  DeltaFkStatus status = DeltaFkStatus::kNoSolution;
  S h_squared =
      S(0);  ///< h² of docs/sigma7_kinematics.md §6 [m²]; -> 0 at the direct singularity, < 0 without solution
  [[nodiscard]] bool ok() const noexcept { return status == DeltaFkStatus::kOk; }
};

using DeltaFkResult = DeltaFkResultT<double>;

namespace sigma7_detail {

/// Sphere centres c_i = E_i(θ_i) − r_E ê_ri and the trilateration of docs/sigma7_kinematics.md §6, from precomputed
/// sin θ_i and cos θ_i (shared with the Jacobian so each angle costs one sin/cos pair).
template <class S>
[[nodiscard]] DeltaFkResultT<S> delta_fk_from_trig(const DeltaGeometryT<S>& g, const S* st, const S* ct,
                                                   Vector3<S>* c) noexcept {
  DeltaFkResultT<S> out;
  const S rho0 = g.base_radius() - g.effector_radius();
  for (int i = 0; i < 3; ++i) {
    const S rho = rho0 + g.upper_arm() * ct[i];
    c[i] = Vector3<S>(rho * g.cos_phi(i), rho * g.sin_phi(i), -g.upper_arm() * st[i]);
  }
  const S Lb = g.forearm();
  const S tiny = S(kDeltaDegenerateDistance) * Lb;
  const Vector3<S> d21 = c[1] - c[0];
  const Vector3<S> d31 = c[2] - c[0];
  const S D = d21.norm();
  if (!(D > tiny)) {
    out.status = DeltaFkStatus::kDegenerate;
    return out;
  }
  const Vector3<S> ex = d21 * (S(1) / D);
  const S i = ex.dot(d31);
  Vector3<S> ey = d31 - i * ex;
  const S ey_norm = ey.norm();  // = j, the distance of c_3 from the line c_1 c_2
  if (!(ey_norm > tiny)) {
    out.status = DeltaFkStatus::kDegenerate;
    return out;
  }
  const S inv_j = S(1) / ey_norm;
  ey *= inv_j;
  const S j = ey_norm;
  const Vector3<S> ez = ex.cross(ey);
  const S x = D / S(2);
  const S y = (i * i + j * j - S(2) * i * x) * (S(0.5) * inv_j);
  const S h2 = Lb * Lb - x * x - y * y;
  out.h_squared = h2;
  if (!(h2 >= S(0))) {  // also catches NaN input
    out.status = DeltaFkStatus::kNoSolution;
    return out;
  }
  const S h = std::sqrt(h2);
  const Vector3<S> mid = c[0] + x * ex + y * ey;
  // Two roots mid ± h ez; the effector is below the base (smaller z_Δ).
  out.position = (ez.z() > S(0)) ? Vector3<S>(mid - h * ez) : Vector3<S>(mid + h * ez);
  out.status = DeltaFkStatus::kOk;
  return out;
}

}  // namespace sigma7_detail

/// Effector centre p_Δ [m] in {Δ} for model angles θ [rad] (docs/sigma7_kinematics.md §6).
/// Sphere i has centre c_i = E_i(θ_i) − r_E ê_ri and radius L_b; of the two intersections the one with the
/// smaller z_Δ (below the base) is returned.
/// Angles that are NaN, infinite or beyond one turn give kInvalidInput (position zero). No limit check.
template <class S>
[[nodiscard]] DeltaFkResultT<S> delta_fk(const DeltaGeometryT<S>& g, const Vector3<NonDeduced<S>>& theta) noexcept {
  if (!(theta.cwiseAbs().array() <= S(kDeltaMaxAngle)).all()) {  // also NaN
    DeltaFkResultT<S> out;
    out.status = DeltaFkStatus::kInvalidInput;
    return out;
  }
  S st[3], ct[3];
  for (int i = 0; i < 3; ++i) {
    st[i] = std::sin(theta[i]);
    ct[i] = std::cos(theta[i]);
  }
  Vector3<S> c[3];
  return sigma7_detail::delta_fk_from_trig(g, st, ct, c);
}

}  // namespace robossis
