/// @file
/// Oriented bounding box.
#pragma once

#include <cmath>
#include <string>

#include "robossis/core/check.hpp"
#include "robossis/core/pose.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/types.hpp"

namespace robossis {

/// Oriented box: `center` and `rotation` (columns = the box's local axes) expressed in some frame A,
/// `half_extents` along the local axes [m]. Brace-constructible `{center, rotation, half_extents}` without
/// checks, for the hot path; ObbT::checked validates at API boundaries.
template <class S>
struct ObbT {
  Vector3<S> center = Vector3<S>::Zero();        ///< [m], in frame A
  Matrix3<S> rotation = Matrix3<S>::Identity();  ///< R_AO, box axes in A
  Vector3<S> half_extents = Vector3<S>::Ones();  ///< [m], each > 0

  /// Throws InvalidArgument naming `what` and the value when center or extents are not finite, an extent
  /// is <= 0, or rotation is not a rotation matrix (orthonormal, det +1 within 1e-9).
  [[nodiscard]] static ObbT checked(const Vector3<S>& center, const Matrix3<S>& rotation,
                                    const Vector3<S>& half_extents, const std::string& what = "obb") {
    ROBOSSIS_THROW_UNLESS(center.allFinite(), what << ".center = [" << center.transpose()
                                                   << "] is not finite; expected finite values in m");
    ROBOSSIS_THROW_UNLESS(half_extents.allFinite() && (half_extents.array() > S(0)).all(),
                          what << ".half_extents = [" << half_extents.transpose()
                               << "]; expected three finite values > 0 in m");
    validate_rotation(rotation, what + ".rotation");
    return {center, rotation, half_extents};
  }

  /// This box, given in frame B, expressed in frame A through X_AB.
  [[nodiscard]] ObbT transformed(const PoseT<S>& X_AB) const noexcept {
    return {X_AB.rotation * center + X_AB.position, X_AB.rotation * rotation, half_extents};
  }
  /// Corner k (0..7): bit b of k selects the sign along local axis b.
  [[nodiscard]] Vector3<S> corner(int k) const noexcept {
    Vector3<S> local;
    for (int b = 0; b < 3; ++b) local[b] = ((k >> b) & 1) ? half_extents[b] : -half_extents[b];
    return center + rotation * local;
  }
  /// True when p (frame A) lies inside the box inflated by `tol` [m].
  [[nodiscard]] bool contains(const Vector3<S>& p, S tol = S(0)) const noexcept {
    return ((rotation.transpose() * (p - center)).cwiseAbs().array() <= half_extents.array() + tol).all();
  }
};

using Obb = ObbT<double>;

}  // namespace robossis
