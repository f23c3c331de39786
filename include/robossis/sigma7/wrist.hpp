/// @file
/// sigma.7 wrist: three intersecting revolute axes in series, starting at the joint nearest the wrist base
/// plate. Implements docs/sigma7_kinematics.md §8: R = R_1(q_1) R_2(q_2) R_3(q_3) with q =
/// dhdGetOrientationRad, R the rotation of the handle in the device frame (the identity at q = 0,
/// [FDLambda7Manual], assumed for the sigma.7), and the Jacobian J_w = [a_1, R_1 a_2, R_1 R_2 a_3] (ω = J_w q̇,
/// τ_joint = J_wᵀ τ). The axis order and signs are a parameter (default x-y-z, all +1, the model of [ICubeFD])
/// so that they can be fitted on hardware. Paper IV.B: joints J_HC F, G, H (α, β, γ).
/// Noexcept, no heap.
#pragma once

#include <array>
#include <cmath>
#include <string>

#include "robossis/core/check.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"
#include "robossis/core/non_deduced.hpp"

namespace robossis {

/// Axis order of the wrist (a Tait–Bryan sequence: three distinct device axes).
enum class WristAxisOrder { kXYZ, kXZY, kYXZ, kYZX, kZXY, kZYX };

[[nodiscard]] inline const char* to_string(WristAxisOrder o) noexcept {
  switch (o) {
    case WristAxisOrder::kXYZ: return "xyz";
    case WristAxisOrder::kXZY: return "xzy";
    case WristAxisOrder::kYXZ: return "yxz";
    case WristAxisOrder::kYZX: return "yzx";
    case WristAxisOrder::kZXY: return "zxy";
    case WristAxisOrder::kZYX: return "zyx";
  }
  return "unknown";
}

/// Device-axis indices (0 = x, 1 = y, 2 = z) of joints 1, 2, 3 for an order.
[[nodiscard]] inline std::array<int, 3> axis_indices(WristAxisOrder o) noexcept {
  switch (o) {
    case WristAxisOrder::kXYZ: return {0, 1, 2};
    case WristAxisOrder::kXZY: return {0, 2, 1};
    case WristAxisOrder::kYXZ: return {1, 0, 2};
    case WristAxisOrder::kYZX: return {1, 2, 0};
    case WristAxisOrder::kZXY: return {2, 0, 1};
    case WristAxisOrder::kZYX: return {2, 1, 0};
  }
  return {0, 1, 2};
}

/// Order from three distinct axis indices; throws InvalidArgument otherwise.
[[nodiscard]] inline WristAxisOrder wrist_axis_order_from_indices(int a, int b, int c) {
  const WristAxisOrder all[6] = {WristAxisOrder::kXYZ, WristAxisOrder::kXZY, WristAxisOrder::kYXZ,
                                 WristAxisOrder::kYZX, WristAxisOrder::kZXY, WristAxisOrder::kZYX};
  for (WristAxisOrder o : all) {
    const auto ix = axis_indices(o);
    if (ix[0] == a && ix[1] == b && ix[2] == c) return o;
  }
  ROBOSSIS_THROW_UNLESS(false, "wrist axis indices (" << a << ", " << b << ", " << c
                                                      << "); expected a permutation of (0, 1, 2) = (x, y, z)");
  return WristAxisOrder::kXYZ;
}

/// Wrist axes in the device frame at q = 0: joint k turns about sign_k ê_{axis_k}.
template <class S>
struct WristAxesT {
  WristAxisOrder order = WristAxisOrder::kXYZ;
  Vector3<S> sign = Vector3<S>::Ones();  ///< each +1 or −1

  /// Throws InvalidArgument unless every sign is ±1.
  void validate() const {
    for (int k = 0; k < 3; ++k) {
      ROBOSSIS_THROW_UNLESS(sign[k] == S(1) || sign[k] == S(-1),
                            "wrist axis sign[" << k << "] = " << sign[k] << "; expected +1 or -1");
    }
  }
  /// Unit axis of joint k (0..2) in the device frame at q = 0.
  [[nodiscard]] Vector3<S> axis(int k) const noexcept {
    Vector3<S> a = Vector3<S>::Zero();
    a[axis_indices(order)[k]] = sign[k];
    return a;
  }
};

using WristAxes = WristAxesT<double>;

namespace sigma7_detail {

/// Rotation by angle t about coordinate axis `ax` (0, 1, 2).
template <class S>
[[nodiscard]] Matrix3<S> axis_rotation(int ax, S t) noexcept {
  const S c = std::cos(t), s = std::sin(t);
  Matrix3<S> R;
  switch (ax) {
    case 0: R << S(1), S(0), S(0), S(0), c, -s, S(0), s, c; break;
    case 1: R << c, S(0), s, S(0), S(1), S(0), -s, S(0), c; break;
    default: R << c, -s, S(0), s, c, S(0), S(0), S(0), S(1); break;
  }
  return R;
}

}  // namespace sigma7_detail

/// Handle rotation R (device frame) for wrist joint angles q [rad] (docs/sigma7_kinematics.md §8).
template <class S>
[[nodiscard]] Matrix3<S> wrist_fk(const WristAxesT<S>& axes, const Vector3<NonDeduced<S>>& q) noexcept {
  const auto ix = axis_indices(axes.order);
  return sigma7_detail::axis_rotation(ix[0], axes.sign[0] * q[0]) *
         sigma7_detail::axis_rotation(ix[1], axes.sign[1] * q[1]) *
         sigma7_detail::axis_rotation(ix[2], axes.sign[2] * q[2]);
}

enum class WristIkStatus {
  kOk,
  kGimbal,       ///< axes 1 and 3 aligned (|q_2| = 90°): q_3 set to 0, q_1 carries the whole rotation
  kJointLimit,   ///< solution outside the joint range (model-level check only)
  kInvalidInput  ///< R not finite
};

[[nodiscard]] inline const char* to_string(WristIkStatus s) noexcept {
  switch (s) {
    case WristIkStatus::kOk: return "ok";
    case WristIkStatus::kGimbal: return "gimbal";
    case WristIkStatus::kJointLimit: return "joint_limit";
    case WristIkStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

template <class S>
struct WristIkResultT {
  Vector3<S> angles = Vector3<S>::Zero();  ///< q [rad]; |s_2 q_2| <= π/2 branch; always finite
  WristIkStatus status = WristIkStatus::kInvalidInput;
  int joint = -1;  ///< for kJointLimit: first wrist joint (0..2) out of range
  [[nodiscard]] bool ok() const noexcept { return status == WristIkStatus::kOk; }
};

using WristIkResult = WristIkResultT<double>;

/// Wrist joint angles for a handle rotation R (device frame); the branch with cos(middle angle) >= 0.
/// For order (i, j, k) with parity e (+1 for cyclic orders) and unsigned angles (a, b, c):
/// b = asin(e R_ik), a = atan2(−e R_jk, R_kk), c = atan2(−e R_ij, R_ii); then q_k = angle_k / sign_k.
template <class S>
[[nodiscard]] WristIkResultT<S> wrist_ik_detailed(const WristAxesT<S>& axes, const Matrix3<NonDeduced<S>>& R,
                                                  NonDeduced<S> gimbal_tolerance = S(kWristGimbalTolerance)) noexcept {
  WristIkResultT<S> out;
  if (!R.allFinite()) return out;
  const auto ix = axis_indices(axes.order);
  const int i = ix[0], j = ix[1], k = ix[2];
  const S e = ((j - i + 3) % 3 == 1) ? S(1) : S(-1);
  const S sb = e * R(i, k);
  const S cb = std::sqrt(R(i, i) * R(i, i) + R(i, j) * R(i, j));
  S a, b, c;
  b = std::atan2(sb, cb);
  if (cb > gimbal_tolerance) {
    a = std::atan2(-e * R(j, k), R(k, k));
    c = std::atan2(-e * R(i, j), R(i, i));
    out.status = WristIkStatus::kOk;
  } else {
    // R_i(a) = R R_k(0)ᵀ R_j(b)ᵀ; for a rotation about axis i with (i, i1, i2) cyclic, sin a = M(i2, i1).
    const Matrix3<S> Mi = R * sigma7_detail::axis_rotation(j, b).transpose();
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    a = std::atan2(Mi(i2, i1), Mi(i1, i1));
    c = S(0);
    out.status = WristIkStatus::kGimbal;
  }
  out.angles = Vector3<S>(a * axes.sign[0], b * axes.sign[1], c * axes.sign[2]);  // sign is ±1: 1/s = s
  return out;
}

/// Wrist joint angles only (the Python-facing name); see wrist_ik_detailed for status.
template <class S>
[[nodiscard]] Vector3<S> wrist_ik(const WristAxesT<S>& axes, const Matrix3<NonDeduced<S>>& R) noexcept {
  return wrist_ik_detailed(axes, R).angles;
}

/// Wrist Jacobian in the device frame: ω = J_w q̇, J_w = [a_1, R_1 a_2, R_1 R_2 a_3] (docs/sigma7_kinematics.md §8).
template <class S>
[[nodiscard]] Matrix3<S> wrist_jacobian(const WristAxesT<S>& axes, const Vector3<NonDeduced<S>>& q) noexcept {
  const auto ix = axis_indices(axes.order);
  const Matrix3<S> R1 = sigma7_detail::axis_rotation(ix[0], axes.sign[0] * q[0]);
  const Matrix3<S> R2 = sigma7_detail::axis_rotation(ix[1], axes.sign[1] * q[1]);
  Matrix3<S> J;
  J.col(0) = axes.axis(0);
  J.col(1) = R1 * axes.axis(1);
  J.col(2) = R1 * (R2 * axes.axis(2));
  return J;
}

}  // namespace robossis
