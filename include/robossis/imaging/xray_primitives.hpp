/// @file
/// X-ray primitives and their exact chord lengths (paper section IV.C, done here by ray casting
/// instead of Unreal's additive-blended scene capture).
///
/// A primitive is a convex solid given by its centre and rotation (columns = the primitive's local axes in
/// the world) and its size. Every ray meets it in one interval of the ray parameter t, so the chord
/// length is exact: |direction| * (t_exit - t_enter), clipped to the ray's segment [0, t_max].
///   box        |x_k| <= h_k                                   (half extents h)
///   ellipsoid  sum_k (x_k / r_k)^2 <= 1                       (radii r)
///   cylinder   x^2 + y^2 <= r^2, |z| <= h                     (axis = local z, flat caps, half length h)
///   capsule    distance to the segment z in [-h, h] <= r      (axis = local z; total length 2 (h + r))
///   tube       r_in^2 <= x^2 + y^2 <= r^2, |z| <= h           (a cylinder minus its coaxial bore: the
///              cortical shaft of a long bone; chord = outer cylinder's chord - bore's chord)
/// The intersection is done in the primitive's unit frame (box -> [-1, 1]^3, ellipsoid -> unit sphere,
/// cylinder -> unit radius and half length, capsule -> unit radius): t is invariant under that affine map,
/// so no square root or normalisation of the direction is needed until the final length.
/// Solids are closed: a ray lying in a face plane of a box counts as inside; a tangent ray gives 0.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "robossis/core/types.hpp"

namespace robossis {

/// Ray p(t) = origin + t direction, t in [0, t_max]. `direction` need not be a unit vector.
template <class S>
struct RayT {
  Vector3<S> origin = Vector3<S>::Zero();
  Vector3<S> direction = Vector3<S>::UnitZ();
  S t_max = std::numeric_limits<S>::infinity();
};

template <class S>
struct XrayBoxT {
  Vector3<S> center = Vector3<S>::Zero();
  Matrix3<S> rotation = Matrix3<S>::Identity();
  Vector3<S> half_extents = Vector3<S>::Constant(S(0.01));  ///< [m]
};
template <class S>
struct XrayEllipsoidT {
  Vector3<S> center = Vector3<S>::Zero();
  Matrix3<S> rotation = Matrix3<S>::Identity();
  Vector3<S> radii = Vector3<S>::Constant(S(0.01));  ///< semi-axes along the local x, y, z [m]
};
template <class S>
struct XrayCylinderT {
  Vector3<S> center = Vector3<S>::Zero();
  Matrix3<S> rotation = Matrix3<S>::Identity();  ///< axis = rotation.col(2)
  S radius = S(0.01);                            ///< [m]
  S half_length = S(0.01);                       ///< half the axial length [m]
};
template <class S>
struct XrayCapsuleT {
  Vector3<S> center = Vector3<S>::Zero();
  Matrix3<S> rotation = Matrix3<S>::Identity();  ///< axis = rotation.col(2)
  S radius = S(0.01);                            ///< [m]
  S half_length = S(0.01);                       ///< half length of the core segment (caps excluded) [m]
};

/// Hollow cylinder: outer radius, bore radius (0 < inner_radius < radius), flat ends.
template <class S>
struct XrayTubeT {
  Vector3<S> center = Vector3<S>::Zero();
  Matrix3<S> rotation = Matrix3<S>::Identity();  ///< axis = rotation.col(2)
  S radius = S(0.014);                           ///< outer radius [m]
  S inner_radius = S(0.007);                     ///< bore radius [m]
  S half_length = S(0.01);                       ///< [m]
};

using Ray = RayT<double>;
using XrayBox = XrayBoxT<double>;
using XrayEllipsoid = XrayEllipsoidT<double>;
using XrayCylinder = XrayCylinderT<double>;
using XrayCapsule = XrayCapsuleT<double>;
using XrayTube = XrayTubeT<double>;

namespace imaging_detail {

/// The kernels: o, d are the ray in the unit frame; [t0, t1] the allowed parameter range. They return
/// the covered parameter length (>= 0). Branch-light, noexcept, no allocation: the renderer calls them
/// once per covered pixel.

/// Slab test of one axis against [-1, 1]; a NaN from 0 * inf (ray in the face plane) adds no constraint.
template <class S>
inline void slab(S o, S d, S& t0, S& t1) noexcept {
  const S inv = S(1) / d;
  const S a = (S(-1) - o) * inv, b = (S(1) - o) * inv;
  const S lo = a < b ? a : b, hi = a < b ? b : a;
  t0 = lo > t0 ? lo : t0;
  t1 = hi < t1 ? hi : t1;
}

template <class S>
[[nodiscard]] inline S unit_box(S ox, S oy, S oz, S dx, S dy, S dz, S t0, S t1) noexcept {
  slab(ox, dx, t0, t1);
  slab(oy, dy, t0, t1);
  slab(oz, dz, t0, t1);
  return t1 > t0 ? t1 - t0 : S(0);
}

/// Interval of the unit sphere centred at (0, 0, cz): writes [enter, exit] and returns false on a miss.
template <class S>
inline bool unit_sphere_interval(S ox, S oy, S oz, S dx, S dy, S dz, S& enter, S& exit) noexcept {
  const S a = dx * dx + dy * dy + dz * dz;
  const S b = ox * dx + oy * dy + oz * dz;
  const S c = ox * ox + oy * oy + oz * oz - S(1);
  const S disc = b * b - a * c;
  if (!(disc > S(0)) || !(a > S(0))) return false;
  const S s = std::sqrt(disc);
  const S inv = S(1) / a;
  enter = (-b - s) * inv;
  exit = (-b + s) * inv;
  return true;
}

template <class S>
[[nodiscard]] inline S unit_sphere(S ox, S oy, S oz, S dx, S dy, S dz, S t0, S t1) noexcept {
  S e, x;
  if (!unit_sphere_interval(ox, oy, oz, dx, dy, dz, e, x)) return S(0);
  e = e > t0 ? e : t0;
  x = x < t1 ? x : t1;
  return x > e ? x - e : S(0);
}

/// Interval of the infinite cylinder x^2 + y^2 <= r2 (1 by default); false on a miss. Parallel to the
/// axis: the whole line when inside.
template <class S>
inline bool unit_tube_interval(S ox, S oy, S dx, S dy, S& enter, S& exit, S r2 = S(1)) noexcept {
  const S a = dx * dx + dy * dy;
  const S b = ox * dx + oy * dy;
  const S c = ox * ox + oy * oy - r2;
  if (!(a > S(0))) {
    if (c > S(0)) return false;
    enter = -std::numeric_limits<S>::infinity();
    exit = std::numeric_limits<S>::infinity();
    return true;
  }
  const S disc = b * b - a * c;
  if (!(disc > S(0))) return false;
  const S s = std::sqrt(disc);
  const S inv = S(1) / a;
  enter = (-b - s) * inv;
  exit = (-b + s) * inv;
  return true;
}

/// Unit cylinder: radius 1, |z| <= 1.
template <class S>
[[nodiscard]] inline S unit_cylinder(S ox, S oy, S oz, S dx, S dy, S dz, S t0, S t1) noexcept {
  S e, x;
  if (!unit_tube_interval(ox, oy, dx, dy, e, x)) return S(0);
  t0 = e > t0 ? e : t0;
  t1 = x < t1 ? x : t1;
  slab(oz, dz, t0, t1);
  return t1 > t0 ? t1 - t0 : S(0);
}

/// Tube in the unit frame of its outer cylinder; k2 = (inner / outer radius)^2. The bore is inside the
/// outer cylinder, so its clipped interval is inside the outer one and the lengths subtract exactly.
template <class S>
[[nodiscard]] inline S unit_hollow(S ox, S oy, S oz, S dx, S dy, S dz, S k2, S t0, S t1) noexcept {
  S e, x;
  if (!unit_tube_interval(ox, oy, dx, dy, e, x)) return S(0);
  S a0 = e > t0 ? e : t0, a1 = x < t1 ? x : t1;
  slab(oz, dz, a0, a1);
  if (!(a1 > a0)) return S(0);
  S outer = a1 - a0;
  if (unit_tube_interval(ox, oy, dx, dy, e, x, k2)) {
    S b0 = e > a0 ? e : a0, b1 = x < a1 ? x : a1;
    if (b1 > b0) outer -= b1 - b0;
  }
  return outer > S(0) ? outer : S(0);
}

/// Unit-radius capsule with core segment z in [-L, L]: union of the capped tube and the two end spheres.
/// The capsule is convex, so the union of the three intervals is one interval [min enter, max exit].
template <class S>
[[nodiscard]] inline S unit_capsule(S ox, S oy, S oz, S dx, S dy, S dz, S L, S t0, S t1) noexcept {
  const S inf = std::numeric_limits<S>::infinity();
  S lo = inf, hi = -inf;
  S e, x;
  if (L > S(0) && unit_tube_interval(ox, oy, dx, dy, e, x)) {
    // Clip to the slab |z| <= L (scaled so that the slab helper's [-1, 1] applies).
    const S invL = S(1) / L;
    S a = e, b = x;
    slab(oz * invL, dz * invL, a, b);
    if (b > a) {
      lo = a;
      hi = b;
    }
  }
  if (unit_sphere_interval(ox, oy, oz - L, dx, dy, dz, e, x)) {
    lo = e < lo ? e : lo;
    hi = x > hi ? x : hi;
  }
  if (unit_sphere_interval(ox, oy, oz + L, dx, dy, dz, e, x)) {
    lo = e < lo ? e : lo;
    hi = x > hi ? x : hi;
  }
  lo = lo > t0 ? lo : t0;
  hi = hi < t1 ? hi : t1;
  return hi > lo ? hi - lo : S(0);
}

/// The ray in a primitive's local frame, scaled per axis by `inv_scale`.
template <class S>
inline void to_unit_frame(const RayT<S>& ray, const Vector3<S>& center, const Matrix3<S>& rotation,
                          const Vector3<S>& inv_scale, Vector3<S>& o, Vector3<S>& d) noexcept {
  o = (rotation.transpose() * (ray.origin - center)).cwiseProduct(inv_scale);
  d = (rotation.transpose() * ray.direction).cwiseProduct(inv_scale);
}

}  // namespace imaging_detail

/// Chord length [m] of the ray segment {origin + t direction, t in [0, t_max]} inside the box. A ray that
/// starts inside counts from its origin. Noexcept; 0 for a zero direction.
template <class S>
[[nodiscard]] S chord_length(const XrayBoxT<S>& box, const RayT<S>& ray) noexcept {
  if (!(ray.direction.squaredNorm() > S(0))) return S(0);
  Vector3<S> o, d;
  imaging_detail::to_unit_frame(ray, box.center, box.rotation, Vector3<S>(box.half_extents.cwiseInverse()), o, d);
  const S dt = imaging_detail::unit_box(o.x(), o.y(), o.z(), d.x(), d.y(), d.z(), S(0), ray.t_max);
  return dt > S(0) ? dt * ray.direction.norm() : S(0);
}

template <class S>
[[nodiscard]] S chord_length(const XrayEllipsoidT<S>& e, const RayT<S>& ray) noexcept {
  if (!(ray.direction.squaredNorm() > S(0))) return S(0);
  Vector3<S> o, d;
  imaging_detail::to_unit_frame(ray, e.center, e.rotation, Vector3<S>(e.radii.cwiseInverse()), o, d);
  const S dt = imaging_detail::unit_sphere(o.x(), o.y(), o.z(), d.x(), d.y(), d.z(), S(0), ray.t_max);
  return dt > S(0) ? dt * ray.direction.norm() : S(0);
}

template <class S>
[[nodiscard]] S chord_length(const XrayCylinderT<S>& c, const RayT<S>& ray) noexcept {
  if (!(ray.direction.squaredNorm() > S(0))) return S(0);
  Vector3<S> o, d;
  const Vector3<S> inv(S(1) / c.radius, S(1) / c.radius, S(1) / c.half_length);
  imaging_detail::to_unit_frame(ray, c.center, c.rotation, inv, o, d);
  const S dt = imaging_detail::unit_cylinder(o.x(), o.y(), o.z(), d.x(), d.y(), d.z(), S(0), ray.t_max);
  return dt > S(0) ? dt * ray.direction.norm() : S(0);
}

template <class S>
[[nodiscard]] S chord_length(const XrayCapsuleT<S>& c, const RayT<S>& ray) noexcept {
  if (!(ray.direction.squaredNorm() > S(0))) return S(0);
  Vector3<S> o, d;
  const Vector3<S> inv = Vector3<S>::Constant(S(1) / c.radius);
  imaging_detail::to_unit_frame(ray, c.center, c.rotation, inv, o, d);
  const S dt =
      imaging_detail::unit_capsule(o.x(), o.y(), o.z(), d.x(), d.y(), d.z(), c.half_length / c.radius, S(0), ray.t_max);
  return dt > S(0) ? dt * ray.direction.norm() : S(0);
}

template <class S>
[[nodiscard]] S chord_length(const XrayTubeT<S>& c, const RayT<S>& ray) noexcept {
  if (!(ray.direction.squaredNorm() > S(0))) return S(0);
  Vector3<S> o, d;
  const Vector3<S> inv(S(1) / c.radius, S(1) / c.radius, S(1) / c.half_length);
  imaging_detail::to_unit_frame(ray, c.center, c.rotation, inv, o, d);
  const S k = c.inner_radius / c.radius;
  const S dt = imaging_detail::unit_hollow(o.x(), o.y(), o.z(), d.x(), d.y(), d.z(), k * k, S(0), ray.t_max);
  return dt > S(0) ? dt * ray.direction.norm() : S(0);
}

}  // namespace robossis
