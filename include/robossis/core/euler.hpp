/// @file
/// Roll-pitch-yaw angles (alpha, beta, gamma) of a rotation, R = Rz(gamma) Ry(beta) Rx(alpha): the
/// orientation part of the paper's pose vector x in R^6 (section V.A, "orientation R(alpha, beta, gamma)"),
/// and Unreal's FRotator convention (roll about x, pitch about y, yaw about z, applied in that order).
/// Used by the mapper's paper mode (teleop/mapper.hpp) and by the muscle-set loader (the URDF-style rpy of
/// its frames). Noexcept, no heap.
#pragma once

#include <cmath>

#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"

namespace robossis {

/// (alpha, beta, gamma) [rad] with R = Rz(gamma) Ry(beta) Rx(alpha), beta in [-pi/2, pi/2]. At beta = +-pi/2
/// (gimbal lock) alpha is set to 0 and gamma carries the whole rotation about the remaining axis.
template <class S>
[[nodiscard]] Vector3<S> rpy_from_rotation(const Matrix3<S>& R) noexcept {
  const S sb = -R(2, 0);
  const S cb = std::sqrt(R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0));
  if (cb > S(kRpyGimbalTolerance))
    return {std::atan2(R(2, 1), R(2, 2)), std::atan2(sb, cb), std::atan2(R(1, 0), R(0, 0))};
  return {S(0), std::atan2(sb, cb), std::atan2(-R(0, 1), R(1, 1))};
}

/// R = Rz(gamma) Ry(beta) Rx(alpha) for rpy = (alpha, beta, gamma) [rad].
template <class S>
[[nodiscard]] Matrix3<S> rotation_from_rpy(const Vector3<S>& rpy) noexcept {
  const S ca = std::cos(rpy[0]), sa = std::sin(rpy[0]);
  const S cb = std::cos(rpy[1]), sb = std::sin(rpy[1]);
  const S cg = std::cos(rpy[2]), sg = std::sin(rpy[2]);
  Matrix3<S> R;
  R << cg * cb, cg * sb * sa - sg * ca, cg * sb * ca + sg * sa,  //
      sg * cb, sg * sb * sa + cg * ca, sg * sb * ca - cg * sa,   //
      -sb, cb * sa, cb * ca;
  return R;
}

/// a wrapped to (-pi, pi].
template <class S>
[[nodiscard]] S wrap_to_pi(S a) noexcept {
  const S two_pi = S(2 * EIGEN_PI);
  a = std::fmod(a, two_pi);
  if (a > S(EIGEN_PI)) a -= two_pi;
  if (a <= -S(EIGEN_PI)) a += two_pi;
  return a;
}

}  // namespace robossis
