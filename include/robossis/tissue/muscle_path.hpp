/// @file
/// A muscle's line of action: straight segments through path points, each fixed to one fragment. Points on
/// the proximal side (pelvis, proximal femur) are given in {F}; points on the distal side (distal femur,
/// tibia with the knee locked) are given in {M}, the moving ring the distal fragment is fixed to.
///
/// The path's tension T pulls every point toward its neighbours: segment i (unit vector u_i from point i to
/// point i + 1) pulls point i by T u_i and point i + 1 by -T u_i. Summing
/// the forces on the distal points gives the wrench on the fragment, in {F} with the torque about the origin
/// of {M} (the convention of robot/statics.hpp). Its power on the fragment's twist is -T dL/dt: the muscle
/// resists lengthening, which tests/tissue checks against finite differences of the length.
#pragma once

#include <cstddef>

#include "robossis/core/pose.hpp"
#include "robossis/core/spatial.hpp"

namespace robossis {

/// Which fragment a path point moves with.
enum class MuscleBody {
  kProximal,  ///< fixed in {F}: pelvis, proximal femur
  kDistal,    ///< fixed in {M}: distal femur, tibia (knee locked)
};

/// One path point: the fragment it is fixed to and its position in that fragment's frame ({F} or {M}) [m].
struct PathPoint {
  MuscleBody body = MuscleBody::kProximal;
  Vector3d position = Vector3d::Zero();
};

/// Length [m] and rate of lengthening [m/s] of a path.
struct PathLength {
  double length = 0.0;
  double velocity = 0.0;
};

namespace detail {
/// Position in {F} and velocity in {F} of a path point, for the distal fragment at X_FM moving with twist
/// V_FM = [velocity of the origin of {M}; angular velocity], both in {F}.
inline void path_point_motion(const PathPoint& p, const Pose& X_FM, const Twist& V_FM, Vector3d& r_F,
                              Vector3d& v_F) noexcept {
  if (p.body == MuscleBody::kProximal) {
    r_F = p.position;
    v_F.setZero();
    return;
  }
  const Vector3d lever_F = X_FM.rotation * p.position;
  r_F = lever_F + X_FM.position;
  v_F = V_FM.linear + V_FM.angular.cross(lever_F);
}
}  // namespace detail

/// Length and lengthening rate of the path `points[0..count)` (count >= 2) with the distal fragment at X_FM
/// moving with V_FM. A zero-length segment contributes no rate (its direction is undefined).
[[nodiscard]] inline PathLength path_length(const PathPoint* points, std::size_t count, const Pose& X_FM,
                                            const Twist& V_FM) noexcept {
  PathLength out;
  Vector3d r0, v0, r1, v1;
  detail::path_point_motion(points[0], X_FM, V_FM, r0, v0);
  for (std::size_t i = 1; i < count; ++i) {
    detail::path_point_motion(points[i], X_FM, V_FM, r1, v1);
    const Vector3d d = r1 - r0;
    const double n = d.norm();
    out.length += n;
    if (n > 0.0) out.velocity += d.dot(v1 - v0) / n;
    r0 = r1;
    v0 = v1;
  }
  return out;
}

/// Adds to W_F the wrench that tension `tension` [N] along the path puts on the distal fragment (in {F},
/// torque about the origin of {M}). Points on the proximal side take the reaction and are not summed.
inline void add_path_wrench(const PathPoint* points, std::size_t count, const Pose& X_FM, double tension,
                            Wrench& W_F) noexcept {
  // Segment by segment: tension T u pulls its start point forward, -T u pulls its end point back.
  const Twist still;
  Vector3d r_start, r_end, unused;
  detail::path_point_motion(points[0], X_FM, still, r_start, unused);
  for (std::size_t i = 0; i + 1 < count; ++i) {
    detail::path_point_motion(points[i + 1], X_FM, still, r_end, unused);
    const Vector3d d = r_end - r_start;
    const double n = d.norm();
    if (n > 0.0) {
      const Vector3d f_F = (tension / n) * d;
      if (points[i].body == MuscleBody::kDistal) {
        W_F.force += f_F;
        W_F.torque += (r_start - X_FM.position).cross(f_F);
      }
      if (points[i + 1].body == MuscleBody::kDistal) {
        W_F.force -= f_F;
        W_F.torque -= (r_end - X_FM.position).cross(f_F);
      }
    }
    r_start = r_end;
  }
}

}  // namespace robossis
