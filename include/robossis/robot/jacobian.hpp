/// @file
/// Robossis velocity Jacobian (derived in docs/robossis_kinematics.md §5; checked by central differences in the tests).
///
/// Twist t = [v; w] of {M} in {F} (v = velocity of the ring centre, w = angular velocity), r_i = R b_i,
/// so the spherical centre moves with dB_i/dt = v + w x r_i. Active joints q = (d1, th1, d2, th2, d3, th3):
///   d_dot_i     =  u_i . v + (r_i x u_i) . w
///   theta_dot_i = -[ y'_i . v + (r_i x y'_i) . w ] / (d_i cos psi_i)
/// stacked as q_dot = J t (J is 6x6, the "inverse Jacobian" J_inv of parallel-robot texts). Passive rates:
///   psi_dot_i = (y'_i x u_i) . dB_i/dt / d_i.
/// The dimensionally homogeneous Jacobian J_h (docs/robossis_kinematics.md §5) scales the w columns by 1/L_c
/// (L_c = model.characteristic_length) and multiplies the theta rows by d_i, so every entry is unitless.
/// Noexcept, no heap. At a Type-I singularity (cos psi_i = 0) the theta rows are not finite.
#pragma once

#include "robossis/core/types.hpp"
#include "robossis/robot/ik.hpp"
#include "robossis/robot/model.hpp"

namespace robossis {

/// J with q_dot = J t, from an IK result at the pose (any status but kInvalidInput / kDegenerate).
template <class S>
[[nodiscard]] inline Matrix6<S> jacobian(const IkResultT<S>& ik) noexcept {
  Matrix6<S> J;
  for (int i = 0; i < 3; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const Vector3<S> r = ik.spherical_centers[k] - ik.position;
    const Vector3<S> u = ik.leg_direction(i);
    const Vector3<S> yp = ik.passive_axis(i);
    const S denom = ik.lengths[i] * std::cos(ik.passive_angles[i]);
    J.template block<1, 3>(2 * i, 0) = u.transpose();
    J.template block<1, 3>(2 * i, 3) = r.cross(u).transpose();
    J.template block<1, 3>(2 * i + 1, 0) = -yp.transpose() / denom;
    J.template block<1, 3>(2 * i + 1, 3) = -r.cross(yp).transpose() / denom;
  }
  return J;
}

/// J at the pose (position, rotation); runs the IK. Python: `model.jacobian(position, rotation)`.
template <class S>
[[nodiscard]] inline Matrix6<S> jacobian(const RobossisModelT<S>& model, const Vector3<NonDeduced<S>>& position,
                                         const Matrix3<NonDeduced<S>>& rotation) noexcept {
  return jacobian(ik(model, position, rotation));
}

/// Passive-rate Jacobian: psi_dot = J_psi t (3x6).
template <class S>
[[nodiscard]] inline Eigen::Matrix<S, 3, 6> passive_jacobian(const IkResultT<S>& ik) noexcept {
  Eigen::Matrix<S, 3, 6> J;
  for (int i = 0; i < 3; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const Vector3<S> r = ik.spherical_centers[k] - ik.position;
    const Vector3<S> w = ik.passive_axis(i).cross(ik.leg_direction(i)) / ik.lengths[i];
    J.template block<1, 3>(i, 0) = w.transpose();
    J.template block<1, 3>(i, 3) = r.cross(w).transpose();  // w . (omega x r) = (r x w) . omega
  }
  return J;
}

/// Dimensionally homogeneous Jacobian J_h (see the file comment).
template <class S>
[[nodiscard]] inline Matrix6<S> homogeneous_jacobian(const RobossisModelT<S>& model, const IkResultT<S>& ik) noexcept {
  Matrix6<S> J = jacobian(ik);
  J.template rightCols<3>() /= model.characteristic_length;
  for (int i = 0; i < 3; ++i) J.row(2 * i + 1) *= ik.lengths[i];
  return J;
}

}  // namespace robossis
