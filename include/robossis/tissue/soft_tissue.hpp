/// @file
/// Soft tissue around the fracture (fascia, skin, periosteum) as a 6-DOF spring-damper that pulls the distal
/// fragment toward its anatomical pose. A lumped model: it stands for the envelope the muscles' lines of
/// action leave out, and its wrench adds to theirs.
///
/// W = [-K_lin (P - P_0) - D_lin v;  -K_ang log(R R_0^T) - D_ang w], in {F} with the torque about the origin
/// of {M} (the convention of robot/statics.hpp), for the distal fragment at X_FM = (P, R) moving with twist
/// [v; w]. K and D are diagonal in {F}'s axes, so the shaft axis (z_F) may be stiffer or softer than the
/// transverse ones. The rotation error log(R R_0^T) is the axis-angle vector of the rotation that takes the
/// anatomical orientation to the current one, expressed in {F}.
///
/// No published stiffness of the thigh's soft-tissue envelope at a shaft fracture is used here, so the
/// defaults are zero (no soft tissue); a scenario sets them (docs/muscles.md).
#pragma once

#include <cmath>

#include "robossis/core/check.hpp"
#include "robossis/core/pose.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/spatial.hpp"

namespace robossis {

struct SoftTissueParameters {
  Pose X_FM_anatomical{Vector3d(0, 0, 0.25), Matrix3d::Identity()};  ///< rest pose (the home pose)
  Vector3d linear_stiffness = Vector3d::Zero();                      ///< [N/m] along x_F, y_F, z_F
  Vector3d angular_stiffness = Vector3d::Zero();                     ///< [N m/rad] about x_F, y_F, z_F
  Vector3d linear_damping = Vector3d::Zero();                        ///< [N s/m]
  Vector3d angular_damping = Vector3d::Zero();                       ///< [N m s/rad]

  /// Throws InvalidArgument naming the field unless every gain is finite and >= 0 and the anatomical pose
  /// is a finite pose with a rotation matrix.
  void validate() const {
    (void)Pose::checked(X_FM_anatomical.position, X_FM_anatomical.rotation, "soft tissue X_FM_anatomical");
    const struct {
      const char* name;
      const Vector3d& value;
      const char* unit;
    } gains[] = {{"linear_stiffness", linear_stiffness, "N/m"},
                 {"angular_stiffness", angular_stiffness, "N m/rad"},
                 {"linear_damping", linear_damping, "N s/m"},
                 {"angular_damping", angular_damping, "N m s/rad"}};
    for (const auto& g : gains) {
      ROBOSSIS_THROW_UNLESS(g.value.allFinite() && g.value.minCoeff() >= 0.0,
                            "soft tissue: " << g.name << " = [" << g.value.transpose() << "] " << g.unit
                                            << "; expected finite values >= 0");
    }
  }
};

/// The soft tissue's wrench on the distal fragment (see the file comment). A non-finite pose or twist, or
/// one so far off that the wrench overflows, gives a zero wrench and `valid` false.
struct SoftTissueWrench {
  Wrench wrench_F;
  bool valid = true;
};
[[nodiscard]] inline SoftTissueWrench soft_tissue_wrench(const SoftTissueParameters& p, const Pose& X_FM,
                                                         const Twist& V_FM) noexcept {
  SoftTissueWrench out;
  if (!X_FM.is_finite() || !V_FM.is_finite()) {
    out.valid = false;
    return out;
  }
  const Vector3d offset = X_FM.position - p.X_FM_anatomical.position;
  const Vector3d rotation_error = so3_log(Matrix3d(X_FM.rotation * p.X_FM_anatomical.rotation.transpose()));
  out.wrench_F.force = -(p.linear_stiffness.cwiseProduct(offset) + p.linear_damping.cwiseProduct(V_FM.linear));
  out.wrench_F.torque =
      -(p.angular_stiffness.cwiseProduct(rotation_error) + p.angular_damping.cwiseProduct(V_FM.angular));
  if (!out.wrench_F.is_finite()) return {Wrench{}, false};  // a finite but absurd pose overflowed
  return out;
}

}  // namespace robossis
