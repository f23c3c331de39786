/// @file
/// Robossis inverse kinematics, closed form (docs/robossis_kinematics.md §4; paper section V.A, "the length of the
/// linear actuator d_i and the rotation of the active joint theta_i are computed" from P, R).
///
/// For each leg i, given the moving-ring pose (P, R) = X_FM:
///   B_i = P + R b_i,  L_i = B_i - A_i,  d_i = |L_i|,  u_i = L_i / d_i,  u_bar = Q_i^T u_i,
///   psi_i = asin(u_bar_x) in [-pi/2, pi/2],  theta_i = atan2(-u_bar_y, u_bar_z),
///   R_leg,i = Q_i Rx(theta_i) Ry(psi_i),  R_S,i = R_leg,i^T R C_i,  kappa_i = acos(e_z . R_S,i e_z).
/// The other branch (psi' = pi - psi, theta' = theta + pi) is excluded by the limits (docs/robossis_kinematics.md §4).
/// Limits are checked in chain order theta, psi, d, spherical cone; a leg reports the first violated joint
/// and by how much, and a bit mask of every violated joint.
/// Noexcept, no heap: every member is fixed-size.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "robossis/core/pose.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"
#include "robossis/robot/model.hpp"

namespace robossis {

/// A joint of one leg, in chain order from the fixed ring.
enum class LegJoint : std::uint8_t {
  kNone = 0,
  kActive = 1,     ///< theta_i, actuated revolute (URDF leg{i}_theta)
  kPassive = 2,    ///< psi_i, passive revolute of the universal joint (leg{i}_psi)
  kLength = 3,     ///< d_i, prismatic actuator, pivot-to-pivot length (leg{i}_d)
  kSpherical = 4,  ///< cone angle kappa_i of the spherical joint (leg{i}_sph_*)
};

/// Name of a leg joint ("active theta", ...); static storage, no allocation.
[[nodiscard]] inline const char* to_string(LegJoint j) noexcept {
  switch (j) {
    case LegJoint::kNone: return "none";
    case LegJoint::kActive: return "active theta";
    case LegJoint::kPassive: return "passive psi";
    case LegJoint::kLength: return "length d";
    case LegJoint::kSpherical: return "spherical cone";
  }
  return "unknown";
}

/// Per-leg limit status.
template <class S>
struct LegStatusT {
  LegJoint joint = LegJoint::kNone;  ///< first violated joint along the chain (kNone: leg within limits)
  S excess = S(0);                   ///< how far that joint is beyond its limit [m or rad], > 0 when violated
  std::uint8_t violations = 0;       ///< bit (1 << LegJoint) set for every violated joint
  [[nodiscard]] bool ok() const noexcept { return joint == LegJoint::kNone; }
  [[nodiscard]] bool violates(LegJoint j) const noexcept {
    return (violations & static_cast<std::uint8_t>(1u << static_cast<unsigned>(j))) != 0;
  }
  void add(LegJoint j, S amount) noexcept {
    if (!(amount > S(0))) return;
    violations = static_cast<std::uint8_t>(violations | (1u << static_cast<unsigned>(j)));
    if (joint == LegJoint::kNone) {
      joint = j;
      excess = amount;
    }
  }
};

enum class IkStatus : std::uint8_t {
  kOk,            ///< every joint within its limits
  kJointLimit,    ///< solved, but some joint is outside its range (see legs[i])
  kDegenerate,    ///< a leg has d_i ~ 0 (direction undefined)
  kInvalidInput,  ///< the pose is not finite
};

[[nodiscard]] inline const char* to_string(IkStatus s) noexcept {
  switch (s) {
    case IkStatus::kOk: return "ok";
    case IkStatus::kJointLimit: return "joint limit";
    case IkStatus::kDegenerate: return "degenerate leg (zero length)";
    case IkStatus::kInvalidInput: return "invalid input (non-finite pose)";
  }
  return "unknown";
}

/// IK result. Python: `.ok`, `.lengths`, `.angles`, `.passive_angles`.
template <class S>
struct IkResultT {
  Vector3<S> lengths = Vector3<S>::Zero();         ///< d_i [m]
  Vector3<S> angles = Vector3<S>::Zero();          ///< theta_i [rad] (actuated)
  Vector3<S> passive_angles = Vector3<S>::Zero();  ///< psi_i [rad]
  Vector3<S> cone_angles = Vector3<S>::Zero();     ///< kappa_i [rad]
  std::array<Vector3<S>, 3> spherical_centers{Vector3<S>::Zero(), Vector3<S>::Zero(),
                                              Vector3<S>::Zero()};  ///< B_i in {F} [m]
  std::array<Matrix3<S>, 3>
      leg_rotations{Matrix3<S>::Identity(), Matrix3<S>::Identity(),
                    Matrix3<S>::Identity()};  ///< R_leg,i (z = leg axis u_i, y = passive axis y'_i)
  std::array<Matrix3<S>, 3> spherical_rotations{Matrix3<S>::Identity(), Matrix3<S>::Identity(),
                                                Matrix3<S>::Identity()};  ///< R_S,i = R_leg,i^T R C_i
  std::array<LegStatusT<S>, 3> legs{};
  Vector3<S> position = Vector3<S>::Zero();      ///< the input P
  Matrix3<S> rotation = Matrix3<S>::Identity();  ///< the input R
  IkStatus status = IkStatus::kInvalidInput;

  [[nodiscard]] bool ok() const noexcept { return status == IkStatus::kOk; }
  /// Index (0..2) of the first leg out of limits, -1 if none.
  [[nodiscard]] int failed_leg() const noexcept {
    for (int i = 0; i < 3; ++i)
      if (!legs[static_cast<std::size_t>(i)].ok()) return i;
    return -1;
  }
  /// Active joint vector q = (d1, theta1, d2, theta2, d3, theta3) (the Jacobian's row order).
  [[nodiscard]] Vector6<S> q() const noexcept {
    Vector6<S> v;
    v << lengths[0], angles[0], lengths[1], angles[1], lengths[2], angles[2];
    return v;
  }
  /// Leg direction u_i.
  [[nodiscard]] Vector3<S> leg_direction(int i) const noexcept {
    return leg_rotations[static_cast<std::size_t>(i)].col(2);
  }
  /// Passive axis y'_i = Q_i Rx(theta_i) e_y.
  [[nodiscard]] Vector3<S> passive_axis(int i) const noexcept {
    return leg_rotations[static_cast<std::size_t>(i)].col(1);
  }
  /// ZYX Euler angles (z, y, x) of R_S,i, i.e. the URDF joint values leg{i}_sph_z, _y, _x.
  [[nodiscard]] Vector3<S> spherical_euler_zyx(int i) const noexcept {
    const Matrix3<NonDeduced<S>>& Rs = spherical_rotations[static_cast<std::size_t>(i)];
    const S sy = std::clamp(-Rs(2, 0), S(-1), S(1));
    return {std::atan2(Rs(1, 0), Rs(0, 0)), std::asin(sy), std::atan2(Rs(2, 1), Rs(2, 2))};
  }
};

/// Rx(a), Ry(a).
template <class S>
[[nodiscard]] inline Matrix3<S> rot_x(S a) noexcept {
  const S c = std::cos(a), s = std::sin(a);
  Matrix3<S> M;
  M << S(1), S(0), S(0), S(0), c, -s, S(0), s, c;
  return M;
}
template <class S>
[[nodiscard]] inline Matrix3<S> rot_y(S a) noexcept {
  const S c = std::cos(a), s = std::sin(a);
  Matrix3<S> M;
  M << c, S(0), s, S(0), S(1), S(0), -s, S(0), c;
  return M;
}

/// leg_ik takes an angle from asin below this |sine| (unitless) and from atan2 above: asin is several times
/// cheaper and well conditioned up to about 45 deg (sin 45 deg = 0.707), atan2 covers the rest of the range.
inline constexpr double kIkAsinLimit = 0.7;

/// Closed-form IK of one leg (docs/robossis_kinematics.md §4); writes entry i of `out` and returns false if the leg
/// is degenerate.
template <class S>
inline bool leg_ik(const LegT<S>& leg, const Vector3<NonDeduced<S>>& P, const Matrix3<NonDeduced<S>>& R, std::size_t i,
                   IkResultT<S>& out) noexcept {
  const Vector3<S> B = P + R * leg.platform_anchor;
  const Vector3<S> L = B - leg.base_anchor;
  const S d = L.norm();
  out.spherical_centers[i] = B;
  out.lengths[static_cast<Eigen::Index>(i)] = d;
  LegStatusT<S>& st = out.legs[i];
  st = LegStatusT<S>{};
  if (!(d > S(kLegLengthFloor))) {
    st.add(LegJoint::kLength, leg.length.excess(d) > S(0) ? leg.length.excess(d) : S(1));
    return false;
  }
  const Vector3<S> u = L * (S(1) / d);
  const Vector3<S> ub = leg.frame.transpose() * u;
  // cos(psi) = sqrt(u_bar_y^2 + u_bar_z^2) >= 0 on the IK branch |psi| <= pi/2; cos/sin(theta) follow from
  // u_bar without a trig call. At cos(psi) = 0 theta is undefined: take 0.
  const S cp = std::sqrt(ub.y() * ub.y() + ub.z() * ub.z());
  const S inv_cp = cp > S(0) ? S(1) / cp : S(0);
  const S ct = cp > S(0) ? ub.z() * inv_cp : S(1);
  const S stt = -ub.y() * inv_cp;
  // psi = asin(u_bar_x), theta = atan2(-u_bar_y, u_bar_z), each by asin where that is well conditioned.
  const S psi = std::abs(ub.x()) < S(kIkAsinLimit) ? std::asin(ub.x()) : std::atan2(ub.x(), cp);
  const S theta = (ct > S(0) && std::abs(stt) < S(kIkAsinLimit)) ? std::asin(stt) : std::atan2(-ub.y(), ub.z());
  out.angles[static_cast<Eigen::Index>(i)] = theta;
  out.passive_angles[static_cast<Eigen::Index>(i)] = psi;
  // R_leg = Q Rx(theta) Ry(psi) = [y' x u, y', u] with y' = Q Rx(theta) e_y = cos(theta) a2 + sin(theta) e0.
  const Vector3<S> yp = ct * leg.frame.col(1) + stt * leg.frame.col(2);
  Matrix3<S>& Rl = out.leg_rotations[i];
  Rl.col(0) = yp.cross(u);
  Rl.col(1) = yp;
  Rl.col(2) = u;
  const Matrix3<S> Rs = Rl.transpose() * (R * leg.socket_rotation);
  out.spherical_rotations[i] = Rs;
  const S kappa = std::acos(std::clamp(Rs(2, 2), S(-1), S(1)));
  out.cone_angles[static_cast<Eigen::Index>(i)] = kappa;
  st.add(LegJoint::kActive, leg.active.excess(theta));
  st.add(LegJoint::kPassive, leg.passive.excess(psi));
  st.add(LegJoint::kLength, leg.length.excess(d));
  st.add(LegJoint::kSpherical, kappa - leg.cone_limit);
  return true;
}

/// Closed-form IK for the moving-ring pose X_FM = (position, rotation). Noexcept, no heap.
/// @pre rotation is a rotation matrix (not checked on this path; non-finite input -> kInvalidInput).
template <class S>
inline void ik(const RobossisModelT<S>& model, const Vector3<NonDeduced<S>>& position,
               const Matrix3<NonDeduced<S>>& rotation, IkResultT<S>& out) noexcept {
  out.position = position;
  out.rotation = rotation;
  if (!position.allFinite() || !rotation.allFinite()) {
    out.status = IkStatus::kInvalidInput;
    return;
  }
  bool degenerate = false;
  for (std::size_t i = 0; i < 3; ++i) degenerate = !leg_ik(model.legs[i], position, rotation, i, out) || degenerate;
  if (degenerate) {
    out.status = IkStatus::kDegenerate;
    return;
  }
  const bool within = out.legs[0].ok() && out.legs[1].ok() && out.legs[2].ok();
  out.status = within ? IkStatus::kOk : IkStatus::kJointLimit;
}

/// Returning overload. Python: `model.ik(position, rotation)`.
template <class S>
[[nodiscard]] inline IkResultT<S> ik(const RobossisModelT<S>& model, const Vector3<NonDeduced<S>>& position,
                                     const Matrix3<NonDeduced<S>>& rotation) noexcept {
  IkResultT<S> r;
  ik(model, position, rotation, r);
  return r;
}

template <class S>
[[nodiscard]] inline IkResultT<S> ik(const RobossisModelT<S>& model, const PoseT<S>& X_FM) noexcept {
  return ik(model, X_FM.position, X_FM.rotation);
}

/// True when ik() gives the same result on both models at every pose: the leg parameters leg_ik reads are
/// equal (trivially for one object). Lets a caller reuse an IK solved on another copy of the model.
template <class S>
[[nodiscard]] inline bool same_ik_geometry(const RobossisModelT<S>& a, const RobossisModelT<S>& b) noexcept {
  if (&a == &b) return true;
  for (std::size_t i = 0; i < 3; ++i) {
    const LegT<S>& x = a.legs[i];
    const LegT<S>& y = b.legs[i];
    if (x.base_anchor != y.base_anchor || x.platform_anchor != y.platform_anchor || x.frame != y.frame ||
        x.socket_rotation != y.socket_rotation || x.length.lower != y.length.lower ||
        x.length.upper != y.length.upper || x.active.lower != y.active.lower || x.active.upper != y.active.upper ||
        x.passive.lower != y.passive.lower || x.passive.upper != y.passive.upper || x.cone_limit != y.cone_limit)
      return false;
  }
  return true;
}

using LegStatus = LegStatusT<double>;
using IkResult = IkResultT<double>;

}  // namespace robossis
