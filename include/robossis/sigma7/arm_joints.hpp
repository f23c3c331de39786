/// @file
/// Passive joint values of the three delta arms, so a frontend can draw every joint of the URDF chains
/// (paper IV.B: the virtual sigma.7 in Unreal is driven joint by joint, one active and several passive
/// joints per arm). Implements the arm-chain convention of urdf/sigma7.urdf and docs/sigma7_kinematics.md:
///
///   arm<i>_motor (θ_i, about y) -> arm<i>_elbow_flex (ψ_i, about y) -> arm<i>_elbow_swing (χ_i, about z)
///   -> forearm of length L_b along x -> arm<i>_effector_swing (−χ_i, about z)
///   -> arm<i>_effector_flex (−(θ_i + ψ_i), about y) -> link arm<i>_tip,
///
/// all in the arm frame Rz(φ_i) at the motor. The forearm direction u = s_i / L_b (docs/sigma7_kinematics.md §7) in
/// that frame is (cos a cos χ, sin χ, −sin a cos χ) with a = θ + ψ, which gives ψ and χ in closed form. The
/// two distal joints undo the proximal ones, so link arm<i>_tip keeps the orientation Rz(φ_i) of the
/// parallelogram and coincides with the effector link effector_arm<i> (the loop-closure convention).
/// Noexcept, no heap.
#pragma once

#include <algorithm>
#include <cmath>

#include "robossis/sigma7/delta_geometry.hpp"

namespace robossis {

template <class S>
struct DeltaArmJointsT {
  Vector3<S> motor = Vector3<S>::Zero();           ///< θ_i (model angle) [rad]
  Vector3<S> elbow_flex = Vector3<S>::Zero();      ///< ψ_i [rad]
  Vector3<S> elbow_swing = Vector3<S>::Zero();     ///< χ_i [rad]
  Vector3<S> effector_swing = Vector3<S>::Zero();  ///< −χ_i [rad]
  Vector3<S> effector_flex = Vector3<S>::Zero();   ///< −(θ_i + ψ_i) [rad]
  /// max_i | |s_i| − L_b | [m]: how far (θ, p) is from closing the loops (0 on a valid configuration).
  S loop_error = S(0);
};

using DeltaArmJoints = DeltaArmJointsT<double>;

/// Passive joint values for model angles θ and effector centre p_Δ in {Δ} (from delta_fk or the input of
/// delta_ik). The forearm direction is normalised, so the values are finite even off the constraint.
template <class S>
[[nodiscard]] DeltaArmJointsT<S> delta_arm_joints(const DeltaGeometryT<S>& g, const Vector3<NonDeduced<S>>& theta,
                                                  const Vector3<NonDeduced<S>>& p) noexcept {
  DeltaArmJointsT<S> out;
  out.motor = theta;
  for (int i = 0; i < 3; ++i) {
    const Vector3<S> s = g.forearm_vector(i, theta[i], p);
    const S n = s.norm();
    out.loop_error = std::max(out.loop_error, std::abs(n - g.forearm()));
    // Arm-frame components: along ê_ri, ê_ti, ẑ.
    const S ux = g.cos_phi(i) * s.x() + g.sin_phi(i) * s.y();
    const S uy = -g.sin_phi(i) * s.x() + g.cos_phi(i) * s.y();
    const S uz = s.z();
    const S chi = std::atan2(uy, std::sqrt(ux * ux + uz * uz));
    const S a = std::atan2(-uz, ux);
    S psi = a - theta[i];
    psi = std::atan2(std::sin(psi), std::cos(psi));
    out.elbow_flex[i] = psi;
    out.elbow_swing[i] = chi;
    out.effector_swing[i] = -chi;
    out.effector_flex[i] = -(theta[i] + psi);
  }
  return out;
}

}  // namespace robossis
