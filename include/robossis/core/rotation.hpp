/// @file
/// Rotation matrices: validation at the API boundary and the SO(3) exponential and logarithm
/// (axis-angle vectors), used by the teleoperation mapper and the tests.
#pragma once

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Core>
#include <Eigen/LU>  // determinant()

#include "robossis/core/check.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"

namespace robossis {

/// so3_exp takes the scaled-axis branch from this theta^2 [rad^2] on: a wide margin below the overflow of
/// theta^2 and of K^2 in the plain Rodrigues branch (both near 1.8e308).
inline constexpr double kSo3ExpScaledAngleSquared = 1e200;
/// so3_log takes the axis from the symmetric part of R when cos(theta) is at or below this (theta beyond
/// about 172 deg), where the skew part 2 sin(theta) axis is too small to give it accurately.
inline constexpr double kSo3LogNearPiCosine = -0.99;

/// True when R is finite, orthonormal (max |R^T R - I| <= tol) and has det R = +1 within tol. Noexcept.
template <class Derived>
[[nodiscard]] bool is_rotation(const Eigen::MatrixBase<Derived>& R,
                               typename Derived::Scalar tol = typename Derived::Scalar(kRotationTolerance)) noexcept {
  using S = typename Derived::Scalar;
  static_assert(Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 3, "R must be 3x3");
  if (!R.allFinite()) return false;
  const Matrix3<S> E = R.transpose() * R - Matrix3<S>::Identity();
  return E.cwiseAbs().maxCoeff() <= tol && std::abs(R.determinant() - S(1)) <= tol;
}

/// Throw InvalidArgument naming `what` and the offending matrix unless is_rotation(R, tol).
template <class Derived>
void validate_rotation(const Eigen::MatrixBase<Derived>& R, const std::string& what,
                       typename Derived::Scalar tol = typename Derived::Scalar(kRotationTolerance)) {
  using S = typename Derived::Scalar;
  if (is_rotation(R, tol)) return;
  const Eigen::IOFormat fmt(Eigen::FullPrecision, Eigen::DontAlignCols, ", ", "; ", "", "", "[", "]");
  if (!R.allFinite()) {
    ROBOSSIS_THROW_UNLESS(false,
                          what << " = " << R.format(fmt) << " has a non-finite entry; expected a rotation matrix");
  }
  const S ortho = (R.transpose() * R - Matrix3<S>::Identity()).cwiseAbs().maxCoeff();
  ROBOSSIS_THROW_UNLESS(false, what << " = " << R.format(fmt) << " is not a rotation: max|R^T R - I| = " << ortho
                                    << ", det = " << R.determinant() << "; expected orthonormal with det +1 within "
                                    << tol);
}

/// Skew-symmetric matrix [w]x with [w]x v = w x v.
template <class S>
[[nodiscard]] Matrix3<S> hat(const Vector3<S>& w) noexcept {
  Matrix3<S> K;
  K << S(0), -w.z(), w.y(), w.z(), S(0), -w.x(), -w.y(), w.x(), S(0);
  return K;
}

/// SO(3) exponential: rotation by angle |w| about w/|w| (Rodrigues), with a Taylor branch near 0.
/// Contract for every finite w: the result is a rotation about w by the angle |w| taken modulo 2 pi (std::sin
/// and std::cos reduce any finite angle exactly). Beyond |w| ~ 1e15 rad one ulp of |w| exceeds a turn, so
/// the angle carries no information, but the axis does and the result is still a rotation. Where |w|^2
/// (about 1.3e154 per component) or |w| itself (about 1e308) would overflow, the axis and angle come from w
/// scaled by its largest component, and sin, 1 - cos of an angle that overflows come from the half angle.
/// Non-finite w gives a matrix with NaN entries (is_rotation rejects it). Noexcept, no heap.
template <class S>
[[nodiscard]] Matrix3<S> so3_exp(const Vector3<S>& w) noexcept {
  const S theta2 = w.squaredNorm();
  S a, b;  // R = I + a K + b K^2
  if (theta2 < S(kSo3ExpTaylorAngleSquared)) {
    a = S(1) - theta2 / S(6);
    b = S(0.5) - theta2 / S(24);
  } else if (theta2 < S(kSo3ExpScaledAngleSquared)) {  // also false for NaN: the scaled branch propagates it
    const S theta = std::sqrt(theta2);
    a = std::sin(theta) / theta;
    b = (S(1) - std::cos(theta)) / theta2;
  } else {
    // Unit axis u = v / |v| with v = w / max|w_i| (|v| in [1, sqrt 3]: no overflow), R = I + sin U + (1 - cos) U^2.
    const S m = w.cwiseAbs().maxCoeff();
    const Vector3<S> v = w / m;
    const S n = v.norm();
    const Vector3<S> u = v / n;
    const S half = (S(0.5) * m) * n;  // |w| / 2, finite even where |w| is not
    S sin_t, one_minus_cos;
    if (half < std::numeric_limits<S>::max() / S(2)) {
      const S theta = S(2) * half;
      sin_t = std::sin(theta);
      one_minus_cos = S(1) - std::cos(theta);
    } else {
      const S sh = std::sin(half), ch = std::cos(half);
      sin_t = S(2) * sh * ch;
      one_minus_cos = S(2) * sh * sh;
    }
    const Matrix3<S> U = hat(u);
    return Matrix3<S>::Identity() + sin_t * U + one_minus_cos * (U * U);
  }
  const Matrix3<S> K = hat(w);
  return Matrix3<S>::Identity() + a * K + b * K * K;
}

/// SO(3) logarithm: axis-angle vector w (|w| in [0, pi]) with so3_exp(w) = R. R must be a rotation.
/// The angle is atan2(sin, cos), well conditioned at every angle; near pi the axis comes from the
/// symmetric part of R, since the skew part (2 sin(theta) axis) vanishes there.
template <class S>
[[nodiscard]] Vector3<S> so3_log(const Matrix3<S>& R) noexcept {
  const S c = (R.trace() - S(1)) / S(2);
  const Vector3<S> v(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // 2 sin(theta) axis
  const S s = v.norm() / S(2);
  const S theta = std::atan2(s, c);
  if (c > S(kSo3LogNearPiCosine)) {
    if (s < S(kSo3LogZeroSine)) return Vector3<S>::Zero();
    return v * (theta / (S(2) * s));  // theta / sin(theta) -> 1 as theta -> 0: no cancellation
  }
  // Near pi: (R + R^T)/2 - cos I = (1 - cos) a a^T; the largest diagonal entry gives a stable column.
  const Matrix3<S> B = (R + R.transpose()) / S(2) - c * Matrix3<S>::Identity();
  int k = 0;
  B.diagonal().maxCoeff(&k);
  Vector3<S> axis = B.col(k).normalized();
  if (axis.dot(v) < S(0)) axis = -axis;  // sin(theta) >= 0: v points along the axis
  return axis * theta;
}

}  // namespace robossis
