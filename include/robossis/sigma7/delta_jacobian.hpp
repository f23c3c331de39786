/// @file
/// Delta velocity Jacobian, statics and singularities in {Δ}. Implements docs/sigma7_kinematics.md §7:
///   s_i = p + r_E ê_ri − E_i,  A = [s_1ᵀ; s_2ᵀ; s_3ᵀ],  B = diag(s_iᵀ ∂E_i/∂θ_i),
///   ṗ = A⁻¹ B θ̇ = J θ̇,  τ = Jᵀ F.
/// Direct singularity: det A ≈ 0 (effector loses stiffness); inverse singularity: B_ii ≈ 0 (arm stretched
/// or folded, the workspace boundary). Both are reported as normalised, dimensionless measures and flags.
/// Noexcept, no heap.
#pragma once

#include <cmath>

#include "robossis/core/tolerances.hpp"
#include "robossis/sigma7/delta_fk.hpp"

namespace robossis {

template <class S>
struct DeltaJacobianResultT {
  Matrix3<S> J = Matrix3<S>::Zero();         ///< ṗ = J θ̇ [m/rad]; zero when !ok()
  Vector3<S> position = Vector3<S>::Zero();  ///< effector centre the Jacobian was evaluated at [m]
  /// det A / L_b³: |value| ≤ 1; 0 at the direct singularity.
  S direct_measure = S(0);
  /// B_ii / (L_a L_b): each in [−1, 1]; 0 at an inverse singularity of arm i.
  Vector3<S> inverse_measure = Vector3<S>::Zero();
  bool direct_singular = true;   ///< |direct_measure| < tolerance; J is then left zero
  bool inverse_singular = true;  ///< some |inverse_measure_i| < tolerance; J is then rank deficient
  DeltaFkStatus fk_status = DeltaFkStatus::kNoSolution;  ///< status of the FK run for θ (when no p given)
  /// J is valid: the configuration exists and A is invertible.
  [[nodiscard]] bool ok() const noexcept { return fk_status == DeltaFkStatus::kOk && !direct_singular; }
};

using DeltaJacobianResult = DeltaJacobianResultT<double>;

namespace sigma7_detail {

/// A, B and J from sin/cos of θ and the forearm vectors s_i (docs/sigma7_kinematics.md §7).
template <class S>
void delta_jacobian_from_trig(const DeltaGeometryT<S>& g, const S* st, const S* ct, const Vector3<S>* s, S tolerance,
                              DeltaJacobianResultT<S>& out) noexcept {
  Matrix3<S> A;
  Vector3<S> b;
  const S La = g.upper_arm(), Lb = g.forearm();
  for (int i = 0; i < 3; ++i) {
    A.row(i) = s[i].transpose();
    // s_iᵀ ∂E_i/∂θ_i with ∂E_i/∂θ_i = L_a (−sin θ ê_ri − cos θ ẑ).
    b[i] = -La * (st[i] * (g.cos_phi(i) * s[i].x() + g.sin_phi(i) * s[i].y()) + ct[i] * s[i].z());
  }
  // det A and A⁻¹ = adj(A) / det A from the row cross products.
  const Vector3<S> c0 = s[1].cross(s[2]), c1 = s[2].cross(s[0]), c2 = s[0].cross(s[1]);
  const S det = s[0].dot(c0);
  out.direct_measure = det / (Lb * Lb * Lb);
  out.inverse_measure = b / (La * Lb);
  out.direct_singular = !(std::abs(out.direct_measure) >= tolerance);
  out.inverse_singular = !(out.inverse_measure.cwiseAbs().minCoeff() >= tolerance);
  if (out.direct_singular) return;
  const S inv = S(1) / det;
  // J = A⁻¹ diag(b): column k of A⁻¹ (= c_k / det) scaled by b_k.
  out.J.col(0) = c0 * (b[0] * inv);
  out.J.col(1) = c1 * (b[1] * inv);
  out.J.col(2) = c2 * (b[2] * inv);
}

}  // namespace sigma7_detail

/// J at a known configuration (θ, p) in {Δ} (p must satisfy the forearm constraints for θ).
template <class S>
[[nodiscard]] DeltaJacobianResultT<S> delta_jacobian(const DeltaGeometryT<S>& g, const Vector3<NonDeduced<S>>& theta,
                                                     const Vector3<NonDeduced<S>>& p,
                                                     NonDeduced<S> tolerance = S(kDeltaSingularityTolerance)) noexcept {
  DeltaJacobianResultT<S> out;
  out.position = p;
  out.fk_status = DeltaFkStatus::kOk;
  S st[3], ct[3];
  Vector3<S> s[3];
  for (int i = 0; i < 3; ++i) {
    st[i] = std::sin(theta[i]);
    ct[i] = std::cos(theta[i]);
    s[i] = g.forearm_vector(i, theta[i], p);
  }
  sigma7_detail::delta_jacobian_from_trig(g, st, ct, s, tolerance, out);
  return out;
}

/// J for model angles θ: runs the FK first (sharing sin/cos); when it fails, fk_status says why and J is zero.
template <class S>
[[nodiscard]] DeltaJacobianResultT<S> delta_jacobian(const DeltaGeometryT<S>& g, const Vector3<NonDeduced<S>>& theta,
                                                     NonDeduced<S> tolerance = S(kDeltaSingularityTolerance)) noexcept {
  S st[3], ct[3];
  for (int i = 0; i < 3; ++i) {
    st[i] = std::sin(theta[i]);
    ct[i] = std::cos(theta[i]);
  }
  Vector3<S> c[3];
  const DeltaFkResultT<S> fk = sigma7_detail::delta_fk_from_trig(g, st, ct, c);
  DeltaJacobianResultT<S> out;
  out.fk_status = fk.status;
  if (!fk.ok()) return out;
  out.position = fk.position;
  // s_i = p + r_E ê_ri − E_i = p − c_i.
  Vector3<S> s[3];
  for (int i = 0; i < 3; ++i) s[i] = fk.position - c[i];
  sigma7_detail::delta_jacobian_from_trig(g, st, ct, s, tolerance, out);
  return out;
}

}  // namespace robossis
