/// @file
/// The sigma.7 model: constant parameters (delta geometry, delta -> device mapping, joint limits, joint
/// offsets and signs, wrist axes, grasp geometry, handedness) and the device-frame kinematics built on the
/// {Δ}-frame functions of delta_fk.hpp, delta_ik.hpp, delta_jacobian.hpp, wrist.hpp and grasp.hpp.
/// Implements docs/sigma7_kinematics.md §3 (device frame, handedness), §4 (mapping p_dev = M (p_Δ − c_0), joint
/// offsets and signs), §5–§8 through the functions it calls; paper IV.B (the virtual sigma.7 driven joint by joint).
///
/// Angles. `q` are the device's joint angles (dhdGetDeltaJointAngles / dhdGetOrientationRad order, SDK joint
/// indices 0–2 delta, 3–5 wrist). The delta model angle of docs/sigma7_kinematics.md §4 is θ = sign ∘ q + offset; with
/// the default sign +1 and offset 0 (the SDK's zero and sign are unknown: assumed) θ = q, and θ is also the value
/// of the URDF joint `arm<i>_motor`. Wrist angles enter wrist.hpp unchanged (its axis signs absorb sign).
///
/// Positions are in the device frame {D}: x toward the operator, y to the operator's right, z up, origin at
/// the workspace centre ([FDSDK], [CHAI3D]; ASSUMPTION for the mapping M, c_0, to verify on hardware).
///
/// Hot-path members are noexcept, allocate nothing and report failures as status values. validate() and
/// mirrored() throw InvalidArgument naming the offending value.
#pragma once

#include <cmath>
#include <limits>

#include "robossis/core/check.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"
#include "robossis/core/units.hpp"
#include "robossis/sigma7/arm_joints.hpp"
#include "robossis/sigma7/delta_fk.hpp"
#include "robossis/sigma7/delta_geometry.hpp"
#include "robossis/sigma7/delta_ik.hpp"
#include "robossis/sigma7/delta_jacobian.hpp"
#include "robossis/sigma7/grasp.hpp"
#include "robossis/sigma7/wrist.hpp"

namespace robossis {

template <class S>
struct DeltaTorquesResultT {
  Vector3<S> torques = Vector3<S>::Zero();               ///< τ = Jᵀ F [N·m] per device joint; zero unless ok()
  DeltaFkStatus fk_status = DeltaFkStatus::kNoSolution;  ///< of the FK run for q
  bool direct_singular = true;                           ///< J unavailable (det A ≈ 0)
  [[nodiscard]] bool ok() const noexcept { return fk_status == DeltaFkStatus::kOk && !direct_singular; }
};

using DeltaTorquesResult = DeltaTorquesResultT<double>;

/// Default model-angle range of each delta motor, [-30 deg, 80 deg] (docs/sigma7_kinematics.md §4, an
/// assumption) [rad].
inline constexpr double kDefaultDeltaLower = -30.0 * kDegree;
inline constexpr double kDefaultDeltaUpper = 80.0 * kDegree;

template <class S>
struct Sigma7ModelT {
  // ---- delta (docs/sigma7_kinematics.md §4) ---------------------------------------------------------
  DeltaGeometryT<S> delta{};  ///< R_B, r_E, L_a, L_b, φ_i (assumed defaults)
  /// M: rotation from {Δ} to {D}, p_dev = M (p_Δ − c_0). Default Ry(−90°) = [[0,0,−1],[0,1,0],[1,0,0]] (assumption).
  Matrix3<S> delta_to_device = default_delta_to_device();
  /// c_0: workspace centre in {Δ} [m], the device-frame origin. Default (0, 0, −0.150) (assumption).
  Vector3<S> workspace_centre = Vector3<S>(S(0), S(0), S(-0.150));
  /// Model-angle (θ) range of each motor [rad]; default [−30°, 80°] (assumption).
  Vector3<S> delta_lower = Vector3<S>::Constant(S(kDefaultDeltaLower));
  Vector3<S> delta_upper = Vector3<S>::Constant(S(kDefaultDeltaUpper));
  /// Motor torque limits [N·m] (URDF `effort`), informative only.
  Vector3<S> delta_effort = Vector3<S>::Constant(S(1.0));
  Vector3<S> delta_sign = Vector3<S>::Ones();    ///< θ = sign ∘ q + offset; each ±1 (assumed +1)
  Vector3<S> delta_offset = Vector3<S>::Zero();  ///< [rad] (assumed 0)

  // ---- wrist (docs/sigma7_kinematics.md §8) ----------------------------------------------------------
  WristAxesT<S> wrist{};  ///< order x-y-z, signs +1 (assumption)
  /// Wrist joint ranges [rad] (assumption: half the 235 x 140 x 200 deg of [FDSigma7Datasheet]).
  Vector3<S> wrist_lower = Vector3<S>(S(-2.0507), S(-1.2217), S(-1.7453));
  Vector3<S> wrist_upper = Vector3<S>(S(2.0507), S(1.2217), S(1.7453));

  // ---- grasp (docs/sigma7_kinematics.md §8) ----------------------------------------------------------
  GraspGeometryT<S> grasp{};
  Handedness handedness = Handedness::kRight;

  S singularity_tolerance = S(kDeltaSingularityTolerance);

  [[nodiscard]] static Matrix3<S> default_delta_to_device() noexcept {
    Matrix3<S> M;
    M << S(0), S(0), S(-1), S(0), S(1), S(0), S(1), S(0), S(0);
    return M;
  }

  /// Throws InvalidArgument naming the offending value unless the parameters are consistent.
  void validate() const {
    validate_rotation(delta_to_device, "sigma7 delta_to_device M");
    ROBOSSIS_THROW_UNLESS(workspace_centre.allFinite(),
                          "sigma7 workspace_centre c_0 = [" << workspace_centre.transpose() << "] m; expected finite");
    ROBOSSIS_THROW_UNLESS(workspace_centre.z() < S(0), "sigma7 workspace_centre c_0 = ["
                                                           << workspace_centre.transpose()
                                                           << "] m; expected below the base (z < 0)");
    for (int i = 0; i < 3; ++i) {
      ROBOSSIS_THROW_UNLESS(std::isfinite(delta_lower[i]) && std::isfinite(delta_upper[i]) &&
                                delta_lower[i] < delta_upper[i],
                            "sigma7 arm " << i << " motor limits [" << delta_lower[i] << ", " << delta_upper[i]
                                          << "] rad; expected finite lower < upper");
      ROBOSSIS_THROW_UNLESS(delta_sign[i] == S(1) || delta_sign[i] == S(-1),
                            "sigma7 delta_sign[" << i << "] = " << delta_sign[i] << "; expected +1 or -1");
      ROBOSSIS_THROW_UNLESS(std::isfinite(delta_offset[i]),
                            "sigma7 delta_offset[" << i << "] = " << delta_offset[i] << " rad; expected finite");
      ROBOSSIS_THROW_UNLESS(std::isfinite(wrist_lower[i]) && std::isfinite(wrist_upper[i]) &&
                                wrist_lower[i] < wrist_upper[i],
                            "sigma7 wrist joint " << i << " limits [" << wrist_lower[i] << ", " << wrist_upper[i]
                                                  << "] rad; expected finite lower < upper");
    }
    wrist.validate();
    grasp.validate();
    ROBOSSIS_THROW_UNLESS(std::isfinite(singularity_tolerance) && singularity_tolerance > S(0),
                          "sigma7 singularity_tolerance = " << singularity_tolerance << "; expected > 0");
    // The workspace centre (device origin) must be an assembled, in-limit configuration.
    const DeltaIkResultT<S> home = delta_ik(Vector3<S>::Zero());
    ROBOSSIS_THROW_UNLESS(home.ok(), "sigma7 workspace_centre c_0 = ["
                                         << workspace_centre.transpose()
                                         << "] m is not reachable within the motor limits (" << to_string(home.status)
                                         << ", arm " << home.arm
                                         << "); expected the device origin inside the workspace");
  }

  // ---- frames and angle conventions -----------------------------------------------------------------
  /// p_dev = M (p_Δ − c_0).
  [[nodiscard]] Vector3<S> delta_to_device_point(const Vector3<S>& p_delta) const noexcept {
    return delta_to_device * (p_delta - workspace_centre);
  }
  /// p_Δ = Mᵀ p_dev + c_0.
  [[nodiscard]] Vector3<S> device_to_delta_point(const Vector3<S>& p_device) const noexcept {
    return delta_to_device.transpose() * p_device + workspace_centre;
  }
  /// θ = sign ∘ q + offset (device joint angles -> model angles).
  [[nodiscard]] Vector3<S> delta_model_angles(const Vector3<S>& q) const noexcept {
    return delta_sign.cwiseProduct(q) + delta_offset;
  }
  /// q = sign ∘ (θ − offset) (model angles -> device joint angles; sign is ±1).
  [[nodiscard]] Vector3<S> delta_device_angles(const Vector3<S>& theta) const noexcept {
    return delta_sign.cwiseProduct(theta - delta_offset);
  }
  /// First arm whose model angle leaves [delta_lower, delta_upper], or −1.
  [[nodiscard]] int delta_limit_violation(const Vector3<S>& q) const noexcept {
    const Vector3<S> th = delta_model_angles(q);
    for (int i = 0; i < 3; ++i) {
      if (!(th[i] >= delta_lower[i] && th[i] <= delta_upper[i])) return i;
    }
    return -1;
  }
  /// First wrist joint outside [wrist_lower, wrist_upper], or −1.
  [[nodiscard]] int wrist_limit_violation(const Vector3<S>& q) const noexcept {
    for (int k = 0; k < 3; ++k) {
      if (!(q[k] >= wrist_lower[k] && q[k] <= wrist_upper[k])) return k;
    }
    return -1;
  }

  // ---- delta, device frame ----------------------------------------------------------------------------
  /// Effector position [m] in {D} for device joint angles q [rad] (docs/sigma7_kinematics.md §6). No limit check.
  [[nodiscard]] DeltaFkResultT<S> delta_fk(const Vector3<S>& q) const noexcept {
    DeltaFkResultT<S> r = ::robossis::delta_fk(delta, delta_model_angles(q));
    if (r.ok()) r.position = delta_to_device_point(r.position);
    return r;
  }
  /// Device joint angles for an effector position p [m] in {D} (docs/sigma7_kinematics.md §5, elbow-out). Status
  /// kUnreachable or kJointLimit names the first failing arm; angles are always finite.
  [[nodiscard]] DeltaIkResultT<S> delta_ik(const Vector3<S>& p) const noexcept {
    DeltaIkResultT<S> r = ::robossis::delta_ik(delta, device_to_delta_point(p));
    if (r.status == DeltaIkStatus::kOk) {
      for (int i = 0; i < 3; ++i) {
        if (!(r.angles[i] >= delta_lower[i] && r.angles[i] <= delta_upper[i])) {
          r.status = DeltaIkStatus::kJointLimit;
          r.arm = i;
          break;
        }
      }
    }
    r.angles = delta_device_angles(r.angles);
    return r;
  }
  /// Full Jacobian result in {D}: J = M J_Δ diag(sign), so ṗ_dev = J q̇ (docs/sigma7_kinematics.md §7); position in {D}.
  [[nodiscard]] DeltaJacobianResultT<S> delta_jacobian_detailed(const Vector3<S>& q) const noexcept {
    DeltaJacobianResultT<S> r = ::robossis::delta_jacobian(delta, delta_model_angles(q), singularity_tolerance);
    if (r.fk_status == DeltaFkStatus::kOk) r.position = delta_to_device_point(r.position);
    if (r.ok()) r.J = delta_to_device * r.J * delta_sign.asDiagonal();
    return r;
  }
  /// J (3x3) with ṗ_dev = J q̇ [m/rad]; zero where no configuration exists or at a direct singularity.
  [[nodiscard]] Matrix3<S> delta_jacobian(const Vector3<S>& q) const noexcept { return delta_jacobian_detailed(q).J; }
  /// Joint torques τ = Jᵀ F [N·m] for a force F [N] on the effector, in {D} (docs/sigma7_kinematics.md §7).
  [[nodiscard]] DeltaTorquesResultT<S> delta_joint_torques(const Vector3<S>& q,
                                                           const Vector3<S>& force) const noexcept {
    const DeltaJacobianResultT<S> r = delta_jacobian_detailed(q);
    DeltaTorquesResultT<S> out;
    out.fk_status = r.fk_status;
    out.direct_singular = r.direct_singular;
    if (r.ok()) out.torques = r.J.transpose() * force;
    return out;
  }

  /// Values of every URDF arm joint (active θ_i and the passive ones) for device joint angles q, to drive a
  /// drawn model (arm_joints.hpp). All zero with loop_error = +inf when the delta FK has no solution.
  [[nodiscard]] DeltaArmJointsT<S> arm_joints(const Vector3<S>& q) const noexcept {
    const Vector3<S> th = delta_model_angles(q);
    const DeltaFkResultT<S> fk = ::robossis::delta_fk(delta, th);
    if (!fk.ok()) {
      DeltaArmJointsT<S> out;
      out.loop_error = std::numeric_limits<S>::infinity();
      return out;
    }
    return delta_arm_joints(delta, th, fk.position);
  }

  // ---- wrist and grasp ----------------------------------------------------------------------------------
  /// Handle rotation in {D} for wrist joint angles q (docs/sigma7_kinematics.md §8).
  [[nodiscard]] Matrix3<S> wrist_fk(const Vector3<S>& q) const noexcept { return ::robossis::wrist_fk(wrist, q); }
  /// Wrist joint angles for a handle rotation in {D} (cos q_2 >= 0 branch).
  [[nodiscard]] Vector3<S> wrist_ik(const Matrix3<S>& R) const noexcept { return ::robossis::wrist_ik(wrist, R); }
  /// As wrist_ik, with the gimbal and joint-limit status.
  [[nodiscard]] WristIkResultT<S> wrist_ik_detailed(const Matrix3<S>& R) const noexcept {
    WristIkResultT<S> r = ::robossis::wrist_ik_detailed(wrist, R);
    if (r.status == WristIkStatus::kOk) {
      const int k = wrist_limit_violation(r.angles);
      if (k >= 0) {
        r.status = WristIkStatus::kJointLimit;
        r.joint = k;
      }
    }
    return r;
  }
  /// ω_dev = J_w q̇ (docs/sigma7_kinematics.md §8).
  [[nodiscard]] Matrix3<S> wrist_jacobian(const Vector3<S>& q) const noexcept {
    return ::robossis::wrist_jacobian(wrist, q);
  }
  /// Gripper gap [m] for a signed gripper angle [rad] (grasp.hpp).
  [[nodiscard]] S grasp_gap(S angle) const noexcept { return ::robossis::grasp_gap(grasp, handedness, angle); }
  /// Signed gripper angle [rad] for a gap [m] (grasp.hpp).
  [[nodiscard]] S grasp_angle(S gap) const noexcept { return ::robossis::grasp_angle(grasp, handedness, gap); }
  /// Gripper angle range [rad] for this hand: [0, max] right, [−max, 0] left.
  [[nodiscard]] S grasp_lower() const noexcept { return handedness == Handedness::kRight ? S(0) : -grasp.max_opening; }
  [[nodiscard]] S grasp_upper() const noexcept { return handedness == Handedness::kRight ? grasp.max_opening : S(0); }

  // ---- handedness ---------------------------------------------------------------------------------------
  /// The mirror-image device (left <-> right), mirrored in the device x-z plane (y -> −y):
  /// - delta: the reflection S_Δ of {Δ} that M maps onto y_dev -> −y_dev must keep the base plane (Mᵀ ŷ
  ///   has no z_Δ component, true for the default M); arm i moves to φ'_i = 2ν + π − φ_i with ν the angle
  ///   of Mᵀ ŷ in the base plane (φ'_i = −φ_i for the default), and c_0' = S_Δ c_0. Then
  ///   mirrored().delta_fk(q).position = diag(1, −1, 1) delta_fk(q).position for the same q.
  /// - wrist: an axis a becomes −diag(1, −1, 1) a (axial vector), so wrist_fk' (q) = S wrist_fk(q) S.
  /// - grasp: handedness flips, so do the gripper angle sign and range.
  /// Joint limits, offsets and signs are kept. Throws InvalidArgument when the mirror is not expressible.
  [[nodiscard]] Sigma7ModelT mirrored() const {
    const Vector3<S> n = delta_to_device.transpose() * Vector3<S>::UnitY();
    ROBOSSIS_THROW_UNLESS(std::abs(n.z()) < S(kSigma7MirrorNormalTolerance),
                          "sigma7 mirrored(): the device mirror normal in the delta frame is ["
                              << n.transpose() << "]; expected it in the base plane (z = 0) so that the mirror "
                              << "is another delta with rotated arms");
    Sigma7ModelT m = *this;
    const S nu = std::atan2(n.y(), n.x());
    const S pi = S(kPi);
    Vector3<S> phi;
    for (int i = 0; i < 3; ++i) {
      const S a = S(2) * nu + pi - delta.arm_angles()[i];
      phi[i] = std::atan2(std::sin(a), std::cos(a));
    }
    m.delta = DeltaGeometryT<S>(delta.base_radius(), delta.effector_radius(), delta.upper_arm(), delta.forearm(), phi);
    const Vector3<S> nn = n.normalized();
    m.workspace_centre = workspace_centre - S(2) * nn.dot(workspace_centre) * nn;
    const auto ix = axis_indices(wrist.order);
    for (int k = 0; k < 3; ++k) {
      if (ix[k] != 1) m.wrist.sign[k] = -wrist.sign[k];
    }
    m.handedness = handedness == Handedness::kRight ? Handedness::kLeft : Handedness::kRight;
    return m;
  }
};

using Sigma7Model = Sigma7ModelT<double>;

}  // namespace robossis
