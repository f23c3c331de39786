/// @file
/// Delta velocity Jacobian, statics and singularities in {Δ}. Implements kinematics.md section 2.7:
///   s_i = p + r_E ê_ri − E_i,  A = [s_1ᵀ; s_2ᵀ; s_3ᵀ],  B = diag(s_iᵀ ∂E_i/∂θ_i),
///   ṗ = A⁻¹ B θ̇ = J θ̇,  τ = Jᵀ F.
/// Direct singularity: det A ≈ 0 (effector loses stiffness); inverse singularity: B_ii ≈ 0 (arm stretched
/// or folded, the workspace boundary). Both are reported as normalised, dimensionless measures and flags.
/// Noexcept, no heap.
#pragma once

#include <cmath>

#include "robossis/sigma7/delta_fk.hpp"

namespace robossis {

/// Default tolerance on the normalised singularity measures below.
inline constexpr double kDeltaSingularityTolerance = 1e-6;

template <class S>
struct DeltaJacobianResultT {
  Matrix3<S> J = Matrix3<S>::Zero();       ///< ṗ = J θ̇ [m/rad]; zero when !ok()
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

/// J at a known configuration (θ, p) in {Δ} (p must satisfy the forearm constraints for θ).
template <class S>
[[nodiscard]] DeltaJacobianResultT<S> delta_jacobian(const DeltaGeometryT<S>& g, const Vector3In<S>& theta,
                                                     const Vector3In<S>& p,
                                                     ScalarIn<S> tolerance = S(kDeltaSingularityTolerance)) noexcept {
  DeltaJacobianResultT<S> out;
  out.position = p;
  out.fk_status = DeltaFkStatus::kOk;
  Matrix3<S> A;
  Vector3<S> b;
  const S La = g.upper_arm(), Lb = g.forearm();
  for (int i = 0; i < 3; ++i) {
    const S st = std::sin(theta[i]), ct = std::cos(theta[i]);
    const S rho = g.base_radius() + La * ct;
    const Vector3<S> e_r(g.cos_phi(i), g.sin_phi(i), S(0));
    const Vector3<S> E(rho * e_r.x(), rho * e_r.y(), -La * st);
    const Vector3<S> s = p + g.effector_radius() * e_r - E;
    const Vector3<S> dE(-La * st * e_r.x(), -La * st * e_r.y(), -La * ct);
    A.row(i) = s.transpose();
    b[i] = s.dot(dE);
  }
  const S det = A.determinant();
  out.direct_measure = det / (Lb * Lb * Lb);
  out.inverse_measure = b / (La * Lb);
  out.direct_singular = !(std::abs(out.direct_measure) >= tolerance);
  out.inverse_singular = !(out.inverse_measure.cwiseAbs().minCoeff() >= tolerance);
  if (out.direct_singular) return out;
  // A⁻¹ = adj(A) / det A; J = A⁻¹ diag(b): scale column k of A⁻¹ by b_k.
  Matrix3<S> Ainv;
  Ainv.col(0) = A.row(1).cross(A.row(2)).transpose();
  Ainv.col(1) = A.row(2).cross(A.row(0)).transpose();
  Ainv.col(2) = A.row(0).cross(A.row(1)).transpose();
  Ainv /= det;
  out.J = Ainv * b.asDiagonal();
  return out;
}

/// J for model angles θ: runs delta_fk first; when it fails, fk_status says why and J is zero.
template <class S>
[[nodiscard]] DeltaJacobianResultT<S> delta_jacobian(const DeltaGeometryT<S>& g, const Vector3In<S>& theta,
                                                     ScalarIn<S> tolerance = S(kDeltaSingularityTolerance)) noexcept {
  const DeltaFkResultT<S> fk = delta_fk(g, theta);
  if (!fk.ok()) {
    DeltaJacobianResultT<S> out;
    out.fk_status = fk.status;
    return out;
  }
  return delta_jacobian(g, theta, fk.position, tolerance);
}

}  // namespace robossis
