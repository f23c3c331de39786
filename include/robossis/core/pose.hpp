/// @file
/// Rigid pose X_AB: the pose of frame B measured and expressed in frame A.
/// Library frames: {F} fixed-ring (base) frame of Robossis, {M} moving-ring frame, {D} device frame of the
/// haptic controller (x toward the operator, y right, z up). A function that takes a pose names both
/// frames in its parameter (X_FM = moving ring in the base frame).
#pragma once

#include <string>

#include <Eigen/Geometry>

#include "robossis/core/check.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"

namespace robossis {

/// Pose X_AB = (position p_AB_A, rotation R_AB). Maps a point given in B to A: p_A = R p_B + position.
/// Brace-constructible `{position, rotation}` (unchecked); use Pose::checked at API boundaries.
template <class S>
struct PoseT {
  Vector3<S> position = Vector3<S>::Zero();      ///< origin of B in A [m]
  Matrix3<S> rotation = Matrix3<S>::Identity();  ///< columns: B's axes expressed in A

  [[nodiscard]] static PoseT identity() noexcept { return {}; }

  /// Validated construction: throws InvalidArgument naming `what` if position is not finite or rotation
  /// is not a rotation matrix (orthonormal, det +1 within kRotationTolerance = 1e-9).
  [[nodiscard]] static PoseT checked(const Vector3<S>& position, const Matrix3<S>& rotation,
                                     const std::string& what = "pose") {
    ROBOSSIS_THROW_UNLESS(position.allFinite(), what << ".position = [" << position.transpose()
                                                     << "] is not finite; expected finite values in m");
    validate_rotation(rotation, what + ".rotation");
    return {position, rotation};
  }

  /// From a quaternion (w, x, y, z), normalised here; throws if it is not finite or has zero norm.
  [[nodiscard]] static PoseT from_quaternion(const Vector3<S>& position, const Eigen::Quaternion<S>& q,
                                             const std::string& what = "pose") {
    const S n = q.norm();
    ROBOSSIS_THROW_UNLESS(std::isfinite(n) && n > S(kQuaternionNormFloor),
                          what << ".quaternion = [" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z()
                               << "] (w, x, y, z) has norm " << n << "; expected a finite non-zero quaternion");
    return checked(position, q.normalized().toRotationMatrix(), what);
  }

  [[nodiscard]] Eigen::Quaternion<S> quaternion() const noexcept { return Eigen::Quaternion<S>(rotation); }

  /// Composition X_AC = X_AB * X_BC.
  [[nodiscard]] PoseT operator*(const PoseT& X_BC) const noexcept {
    return {rotation * X_BC.position + position, rotation * X_BC.rotation};
  }
  /// X_BA from X_AB.
  [[nodiscard]] PoseT inverse() const noexcept {
    const Matrix3<S> Rt = rotation.transpose();
    return {-(Rt * position), Rt};
  }
  /// Point given in B, returned in A.
  [[nodiscard]] Vector3<S> transform_point(const Vector3<S>& p_B) const noexcept { return rotation * p_B + position; }
  /// Direction given in B, returned in A.
  [[nodiscard]] Vector3<S> transform_vector(const Vector3<S>& v_B) const noexcept { return rotation * v_B; }
  [[nodiscard]] bool is_finite() const noexcept { return position.allFinite() && rotation.allFinite(); }
};

using Pose = PoseT<double>;

}  // namespace robossis
