/// @file
/// Geometry of the sigma.7 delta (Clavel type, revolute actuators, parallelogram forearms), expressed in
/// the delta frame {Δ}. Implements the model of docs/sigma7_kinematics.md §4
/// (frame {Δ}, symbols R_B, r_E, L_a, L_b, arm angles φ_i, the elbow point E_i(θ_i)).
///
/// Frame {Δ}: origin at the base centre, z_Δ normal to the base pointing away from the effector (the
/// effector lies at z_Δ < 0). Arm i sits at angle φ_i with radial direction ê_ri = [cos φ_i, sin φ_i, 0] and
/// tangent ê_ti = [-sin φ_i, cos φ_i, 0]; its motor axis is parallel to ê_ti at distance R_B from the centre.
/// θ_i (the "model angle") is the angle of the upper arm below the base plane; positive moves the elbow
/// toward the effector side.
///
/// Every length default is an ASSUMPTION (docs/sigma7_kinematics.md §4, §12): Force Dimension does not publish them.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "robossis/core/check.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"
#include "robossis/core/non_deduced.hpp"
#include "robossis/core/units.hpp"

namespace robossis {

/// Constant delta geometry with the per-arm directions cached. Construct with the checked constructor;
/// the default constructor gives the defaults of docs/sigma7_kinematics.md §4.
template <class S>
class DeltaGeometryT {
 public:
  /// Assumed defaults (docs/sigma7_kinematics.md §4): R_B 0.060 m, r_E 0.020 m, L_a 0.100 m, L_b 0.160 m,
  /// φ = 0/120/240 deg.
  DeltaGeometryT() : DeltaGeometryT(S(0.060), S(0.020), S(0.100), S(0.160), default_arm_angles()) {}

  /// @param base_radius      R_B [m], motor axis to base centre, > 0
  /// @param effector_radius  r_E [m], forearm attachment to effector centre, >= 0 and < R_B + L_a
  /// @param upper_arm        L_a [m], motor axis to elbow, > 0
  /// @param forearm          L_b [m], elbow to effector attachment (parallelogram length), > 0
  /// @param arm_angles       φ_i [rad], pairwise distinct modulo 2π (|sin((φ_i-φ_j)/2)| > kDeltaArmSeparation)
  /// @throws InvalidArgument naming the offending value.
  DeltaGeometryT(S base_radius, S effector_radius, S upper_arm, S forearm, const Vector3<S>& arm_angles)
      : base_radius_(base_radius),
        effector_radius_(effector_radius),
        upper_arm_(upper_arm),
        forearm_(forearm),
        arm_angles_(arm_angles) {
    ROBOSSIS_THROW_UNLESS(std::isfinite(base_radius) && base_radius > S(0),
                          "delta base radius R_B = " << base_radius << " m; expected finite and > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(effector_radius) && effector_radius >= S(0),
                          "delta effector radius r_E = " << effector_radius << " m; expected finite and >= 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(upper_arm) && upper_arm > S(0),
                          "delta upper arm L_a = " << upper_arm << " m; expected finite and > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(forearm) && forearm > S(0),
                          "delta forearm L_b = " << forearm << " m; expected finite and > 0");
    ROBOSSIS_THROW_UNLESS(arm_angles.allFinite(),
                          "delta arm angles phi = [" << arm_angles.transpose() << "] rad; expected finite values");
    for (int i = 0; i < 3; ++i) {
      for (int j = i + 1; j < 3; ++j) {
        ROBOSSIS_THROW_UNLESS(std::abs(std::sin((arm_angles[i] - arm_angles[j]) / S(2))) > S(kDeltaArmSeparation),
                              "delta arm angles phi_" << i << " = " << arm_angles[i] << " rad and phi_" << j << " = "
                                                      << arm_angles[j] << " rad coincide; expected distinct arms");
      }
    }
    for (int i = 0; i < 3; ++i) {
      cos_phi_[i] = std::cos(arm_angles[i]);
      sin_phi_[i] = std::sin(arm_angles[i]);
    }
  }

  /// φ = 0, 2π/3, 4π/3 [rad] (docs/sigma7_kinematics.md §4).
  [[nodiscard]] static Vector3<S> default_arm_angles() noexcept {
    const S pi = S(kPi);
    return Vector3<S>(S(0), S(2) * pi / S(3), S(4) * pi / S(3));
  }

  [[nodiscard]] S base_radius() const noexcept { return base_radius_; }                ///< R_B [m]
  [[nodiscard]] S effector_radius() const noexcept { return effector_radius_; }        ///< r_E [m]
  [[nodiscard]] S upper_arm() const noexcept { return upper_arm_; }                    ///< L_a [m]
  [[nodiscard]] S forearm() const noexcept { return forearm_; }                        ///< L_b [m]
  [[nodiscard]] const Vector3<S>& arm_angles() const noexcept { return arm_angles_; }  ///< φ_i [rad]
  [[nodiscard]] S cos_phi(int i) const noexcept { return cos_phi_[i]; }
  [[nodiscard]] S sin_phi(int i) const noexcept { return sin_phi_[i]; }

  /// ê_ri, the radial direction of arm i in {Δ}.
  [[nodiscard]] Vector3<S> radial(int i) const noexcept { return Vector3<S>(cos_phi_[i], sin_phi_[i], S(0)); }
  /// ê_ti, the tangent direction (motor axis) of arm i in {Δ}.
  [[nodiscard]] Vector3<S> tangent(int i) const noexcept { return Vector3<S>(-sin_phi_[i], cos_phi_[i], S(0)); }
  /// Motor axis point R_B ê_ri in {Δ} [m].
  [[nodiscard]] Vector3<S> motor_point(int i) const noexcept { return base_radius_ * radial(i); }
  /// Elbow point E_i(θ) = (R_B + L_a cos θ) ê_ri − L_a sin θ ẑ in {Δ} [m] (docs/sigma7_kinematics.md §4).
  [[nodiscard]] Vector3<S> elbow(int i, S theta) const noexcept {
    const S rho = base_radius_ + upper_arm_ * std::cos(theta);
    return Vector3<S>(rho * cos_phi_[i], rho * sin_phi_[i], -upper_arm_ * std::sin(theta));
  }
  /// ∂E_i/∂θ = L_a (−sin θ ê_ri − cos θ ẑ) (docs/sigma7_kinematics.md §7).
  [[nodiscard]] Vector3<S> elbow_derivative(int i, S theta) const noexcept {
    const S s = std::sin(theta), c = std::cos(theta);
    return Vector3<S>(-upper_arm_ * s * cos_phi_[i], -upper_arm_ * s * sin_phi_[i], -upper_arm_ * c);
  }
  /// Effector attachment point of arm i for effector centre p: p + r_E ê_ri [m].
  [[nodiscard]] Vector3<S> attachment(int i, const Vector3<S>& p) const noexcept {
    return p + effector_radius_ * radial(i);
  }
  /// Forearm vector s_i = p + r_E ê_ri − E_i(θ) (docs/sigma7_kinematics.md §5); its norm is L_b on a valid
  /// configuration.
  [[nodiscard]] Vector3<S> forearm_vector(int i, S theta, const Vector3<S>& p) const noexcept {
    return attachment(i, p) - elbow(i, theta);
  }

 private:
  S base_radius_;
  S effector_radius_;
  S upper_arm_;
  S forearm_;
  Vector3<S> arm_angles_;
  S cos_phi_[3];
  S sin_phi_[3];
};

using DeltaGeometry = DeltaGeometryT<double>;

}  // namespace robossis
