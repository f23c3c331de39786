/// @file
/// The Robossis 3-RRPS model: leg geometry, joint limits, home pose and actuator ratings
/// (docs/robossis_kinematics.md §3, §10). The bones the robot holds are not part of it: scene/scene.hpp pairs
/// the robot with its bone model.
///
/// Leg model (docs/robossis_kinematics.md §3). Leg i has its universal-joint centre A_i (base frame {F}) and its
/// spherical-joint centre b_i (moving-ring frame {M}). The leg frame Q_i = [a1 a2 e0] (columns, in {F}):
///   a1 = actuated revolute axis (angle theta_i),
///   a2 = passive revolute axis at theta_i = 0 (angle psi_i; it turns with theta_i: y'_i = Q_i Rx(theta_i) e_y),
///   e0 = leg direction at theta_i = psi_i = 0,
/// with a1 x a2 = e0. The leg direction is u_i = Q_i Rx(theta_i) Ry(psi_i) e_z and d_i = |B_i - A_i| is the
/// pivot-to-pivot length. The default ("radial") layout has a1 = r_i (radial), a2 = t_i (tangent), e0 = z;
/// the "tangent" variant a1 = t_i, a2 = -r_i, e0 = z is built by make_robossis_model(LegAxisLayout::kTangent)
/// (singular at home, docs/robossis_kinematics.md §7). Only Q_i changes between the two.
///
/// The spherical joint's socket rotation C_i (in {M}) defines the spherical-joint rotation
/// R_S,i = R_leg,i^T R C_i and its cone angle kappa_i = acos(e_z . R_S,i e_z) (docs/robossis_kinematics.md §4).
/// The default C_i is Q_i (expressed in {M}) rather than I, so R_S,i = I at
/// home; the cone angle is the same either way because Q_i e_z = e_z.
///
/// Every number here is an ASSUMPTION (docs/robossis_kinematics.md §10): no Robossis dimensions are published. The
/// bundled urdf/robossis.urdf carries the same defaults; load_robossis() reads them from the file.
#pragma once

#include <array>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "robossis/core/check.hpp"
#include "robossis/core/non_deduced.hpp"
#include "robossis/core/pose.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"
#include "robossis/core/units.hpp"

namespace robossis {

/// Closed interval [lower, upper] of a joint coordinate (m or rad).
template <class S>
struct JointRangeT {
  S lower = S(0);
  S upper = S(0);
  [[nodiscard]] bool contains(S x) const noexcept { return x >= lower && x <= upper; }
  /// How far x lies outside the range (0 inside) [m or rad].
  [[nodiscard]] S excess(S x) const noexcept { return x < lower ? lower - x : (x > upper ? x - upper : S(0)); }
};

/// Default range of the actuated and passive revolute joints, +-35 deg (docs/robossis_kinematics.md §10,
/// an assumption) [rad].
inline constexpr double kDefaultLegJointLimit = 35.0 * kDegree;
/// Default largest cone angle of the spherical joint, 40 deg (docs/robossis_kinematics.md §10, an
/// assumption) [rad].
inline constexpr double kDefaultConeLimit = 40.0 * kDegree;

/// One RRPS leg (see the file comment for the meaning of each member).
template <class S>
struct LegT {
  Vector3<S> base_anchor = Vector3<S>::Zero();          ///< A_i in {F} [m]: universal-joint centre
  Vector3<S> platform_anchor = Vector3<S>::Zero();      ///< b_i in {M} [m]: spherical-joint centre
  Matrix3<S> frame = Matrix3<S>::Identity();            ///< Q_i = [a1 a2 e0] in {F}
  Matrix3<S> socket_rotation = Matrix3<S>::Identity();  ///< C_i in {M}
  JointRangeT<S> length{S(0.18), S(0.33)};              ///< d_i [m], pivot to pivot
  JointRangeT<S> active{S(-kDefaultLegJointLimit), S(kDefaultLegJointLimit)};   ///< theta_i [rad]
  JointRangeT<S> passive{S(-kDefaultLegJointLimit), S(kDefaultLegJointLimit)};  ///< psi_i [rad]
  S cone_limit = S(kDefaultConeLimit);  ///< max spherical cone angle kappa_i [rad]
  S max_force = S(500);                 ///< linear actuator force rating [N] (URDF effort)
  S max_torque = S(50);                 ///< rotary actuator torque rating [N*m] (URDF effort)
  S length_offset = S(0);               ///< calibration: actuator reading s_i = d_i - length_offset [m]
  S angle_offset = S(0);                ///< calibration: motor angle = theta_i + angle_offset [rad]

  [[nodiscard]] Vector3<S> actuated_axis() const noexcept { return frame.col(0); }
  [[nodiscard]] Vector3<S> passive_axis_at_zero() const noexcept { return frame.col(1); }
  [[nodiscard]] Vector3<S> direction_at_zero() const noexcept { return frame.col(2); }
};

/// Which axis carries the actuated revolute joint in make_robossis_model (docs/robossis_kinematics.md §3, §7).
enum class LegAxisLayout {
  kRadial,   ///< actuated axis radial (default; home regular)
  kTangent,  ///< actuated axis tangent (home is a Type-II singularity)
};

[[nodiscard]] inline const char* to_string(LegAxisLayout l) noexcept {
  return l == LegAxisLayout::kRadial ? "radial" : "tangent";
}

/// "radial" or "tangent"; throws InvalidArgument otherwise.
[[nodiscard]] inline LegAxisLayout leg_axis_layout_from_string(const std::string& s) {
  if (s == "radial") return LegAxisLayout::kRadial;
  ROBOSSIS_THROW_UNLESS(s == "tangent", "layout = '" << s << "'; expected 'radial' or 'tangent'");
  return LegAxisLayout::kTangent;
}

/// Robossis model: three legs, home pose and characteristic length. Built at load time; every kinematics
/// function reads it without allocating.
/// Python: `model.home_position`, `model.home_rotation`, `model.base_anchors`, `model.platform_anchors`.
template <class S>
struct RobossisModelT {
  std::array<LegT<S>, 3> legs{};
  Vector3<S> home_position = Vector3<S>(S(0), S(0), S(0.25));  ///< P0 of {M} in {F} [m]
  Matrix3<S> home_rotation = Matrix3<S>::Identity();           ///< R0
  /// L_c of the dimensionally homogeneous Jacobian [m] (docs/robossis_kinematics.md §5: L_c = R_p, the mean |b_i|).
  S characteristic_length = S(0.15);
  std::string name = "robossis";

  /// Home pose X_FM0.
  [[nodiscard]] PoseT<S> home() const { return {home_position, home_rotation}; }
  /// 3x3, row i = A_i in {F} [m].
  [[nodiscard]] Matrix3<S> base_anchors() const noexcept {
    Matrix3<S> M;
    for (int i = 0; i < 3; ++i) M.row(i) = legs[static_cast<std::size_t>(i)].base_anchor.transpose();
    return M;
  }
  /// 3x3, row i = b_i in {M} [m].
  [[nodiscard]] Matrix3<S> platform_anchors() const noexcept {
    Matrix3<S> M;
    for (int i = 0; i < 3; ++i) M.row(i) = legs[static_cast<std::size_t>(i)].platform_anchor.transpose();
    return M;
  }

  /// Throws InvalidArgument naming the leg and member unless the model is usable: finite anchors, Q_i and
  /// C_i rotations (Q_i columns a1, a2, e0 with a1 x a2 = e0), ranges with lower <= upper, 0 < d_min,
  /// |psi| < pi/2 inside the passive range, cone_limit > 0, non-collinear platform anchors, L_c > 0 and a
  /// valid home rotation. Returns *this for chaining.
  const RobossisModelT& validate() const {
    for (std::size_t i = 0; i < 3; ++i) {
      const LegT<S>& l = legs[i];
      const std::string leg = "leg " + std::to_string(i + 1);
      ROBOSSIS_THROW_UNLESS(l.base_anchor.allFinite(),
                            leg << " base_anchor = [" << l.base_anchor.transpose() << "]; expected finite values in m");
      ROBOSSIS_THROW_UNLESS(l.platform_anchor.allFinite(), leg << " platform_anchor = ["
                                                               << l.platform_anchor.transpose()
                                                               << "]; expected finite values in m");
      validate_rotation(l.frame, leg + " frame Q = [actuated axis, passive axis, leg direction]",
                        S(kLegFrameTolerance));
      validate_rotation(l.socket_rotation, leg + " socket_rotation", S(kLegFrameTolerance));
      ROBOSSIS_THROW_UNLESS(l.length.lower > S(0) && l.length.lower <= l.length.upper,
                            leg << " length range [" << l.length.lower << ", " << l.length.upper
                                << "] m; expected 0 < lower <= upper");
      ROBOSSIS_THROW_UNLESS(l.active.lower <= l.active.upper, leg << " active range [" << l.active.lower << ", "
                                                                  << l.active.upper
                                                                  << "] rad; expected lower <= upper");
      const S half_pi = S(EIGEN_PI / 2);
      ROBOSSIS_THROW_UNLESS(l.passive.lower <= l.passive.upper && l.passive.lower > -half_pi &&
                                l.passive.upper < half_pi,
                            leg << " passive range [" << l.passive.lower << ", " << l.passive.upper
                                << "] rad; expected -pi/2 < lower <= upper < pi/2 (cos psi = 0 is the U-joint "
                                   "singularity)");
      ROBOSSIS_THROW_UNLESS(l.cone_limit > S(0) && l.cone_limit <= S(EIGEN_PI),
                            leg << " cone_limit = " << l.cone_limit << " rad; expected in (0, pi]");
    }
    const Vector3<S> n =
        (legs[1].platform_anchor - legs[0].platform_anchor).cross(legs[2].platform_anchor - legs[0].platform_anchor);
    ROBOSSIS_THROW_UNLESS(n.norm() > S(kCollinearAnchorsFloor),
                          "platform anchors b_1, b_2, b_3 are collinear (|(b2-b1)x(b3-b1)| = "
                              << n.norm() << " m^2); expected a triangle");
    ROBOSSIS_THROW_UNLESS(characteristic_length > S(0) && std::isfinite(characteristic_length),
                          "characteristic_length = " << characteristic_length << " m; expected > 0");
    ROBOSSIS_THROW_UNLESS(home_position.allFinite(),
                          "home_position = [" << home_position.transpose() << "]; expected finite values in m");
    validate_rotation(home_rotation, "home_rotation");
    return *this;
  }
};

using JointRange = JointRangeT<double>;
using Leg = LegT<double>;
using RobossisModel = RobossisModelT<double>;

/// Leg frame Q for a leg at angle phi on the ring (docs/robossis_kinematics.md §3).
template <class S>
[[nodiscard]] Matrix3<S> leg_frame(S phi, LegAxisLayout layout = LegAxisLayout::kRadial) noexcept {
  const Vector3<S> r(std::cos(phi), std::sin(phi), S(0));
  const Vector3<S> t(-std::sin(phi), std::cos(phi), S(0));
  const Vector3<S> z = Vector3<S>::UnitZ();
  Matrix3<S> Q;
  if (layout == LegAxisLayout::kRadial) {
    Q << r, t, z;
  } else {
    Q << t, -r, z;
  }
  return Q;
}

/// The default model of docs/robossis_kinematics.md §10 built in code (ASSUMPTIONS): R_b = R_p = 0.150 m, legs at
/// 0/90/180 deg on both rings, home (0, 0, 0.250) m with R = I, d in [0.18, 0.33] m, theta and psi within
/// +-35 deg, cone <= 40 deg, 500 N / 50 N*m actuators (make_default_scene() adds the default femur).
/// The bundled URDF holds the same values (tested).
template <class S>
[[nodiscard]] RobossisModelT<S> make_robossis_model(LegAxisLayout layout = LegAxisLayout::kRadial) {
  RobossisModelT<S> m;
  const S radius_base = S(0.15), radius_platform = S(0.15);
  const S phis[3] = {S(0), S(EIGEN_PI / 2), S(EIGEN_PI)};
  for (std::size_t i = 0; i < 3; ++i) {
    const S phi = phis[i];
    LegT<S>& l = m.legs[i];
    l.base_anchor = radius_base * Vector3<S>(std::cos(phi), std::sin(phi), S(0));
    l.platform_anchor = radius_platform * Vector3<S>(std::cos(phi), std::sin(phi), S(0));
    l.frame = leg_frame(phi, layout);
    l.socket_rotation = leg_frame(phi, LegAxisLayout::kRadial);  // = Rz(phi): R_S = I at home
  }
  m.characteristic_length = radius_platform;
  if (layout == LegAxisLayout::kTangent) m.name = "robossis_tangent_axes";
  return m;
}

/// The same model with every leg's actuated axis moved to the tangent (docs/robossis_kinematics.md §3, §7): Q_i is
/// rebuilt from the leg's base anchor angle, all other parameters kept.
template <class S>
[[nodiscard]] RobossisModelT<S> with_leg_axis_layout(RobossisModelT<S> m, LegAxisLayout layout) {
  for (auto& l : m.legs) l.frame = leg_frame(std::atan2(l.base_anchor.y(), l.base_anchor.x()), layout);
  return m;
}

}  // namespace robossis
