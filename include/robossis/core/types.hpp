/// @file
/// Eigen aliases and the conventions every robossis header follows. They are written here once.
///
/// Conventions
/// - Units: SI everywhere (m, rad, s, N, N*m, kg). Printed values may use mm or deg; the API never does.
/// - Poses: `X_AB` is the pose of frame B measured and expressed in frame A (see core/pose.hpp). A point
///   `p_B` given in B maps to A as `p_A = X_AB.rotation * p_B + X_AB.position`.
/// - Twists and wrenches are 6-vectors ordered [linear; angular]: twist = [v; w], wrench = [f; tau]
///   (see core/spatial.hpp). The frame they are expressed in is part of the name (`V_F` = in frame F).
/// - Names: one thing has one name in C++, Python and C, the C++ member's with its frame; the table is in
///   docs/conventions.md, "Names across C++, Python and C".
/// - Rotations are 3x3 matrices (orthonormal, det +1 within kRotationTolerance = 1e-9 at the API boundary;
///   core/rotation.hpp, core/tolerances.hpp).
/// - Errors: invalid input at an API boundary (constructors, loaders, Python) throws
///   robossis::InvalidArgument naming the value and what was expected (core/check.hpp). Functions on the
///   haptic-rate path are noexcept, do not allocate, and report failures as status values.
#pragma once

#include <Eigen/Core>

namespace robossis {

template <class S>
using Vector3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Vector6 = Eigen::Matrix<S, 6, 1>;  ///< [linear; angular]
template <class S>
using Matrix3 = Eigen::Matrix<S, 3, 3>;
template <class S>
using Matrix6 = Eigen::Matrix<S, 6, 6>;
/// Row-major N x 3 block: the layout of a numpy (N, 3) array.
template <class S>
using MatrixX3R = Eigen::Matrix<S, Eigen::Dynamic, 3, Eigen::RowMajor>;

using Vector3d = Vector3<double>;
using Vector6d = Vector6<double>;
using Matrix3d = Matrix3<double>;
using Matrix6d = Matrix6<double>;
using MatrixX3Rd = MatrixX3R<double>;

}  // namespace robossis
