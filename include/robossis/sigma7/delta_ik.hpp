/// @file
/// Delta inverse kinematics in {Δ}: effector centre -> model angles θ, closed form for each arm (elbow-out
/// branch). Implements docs/sigma7_kinematics.md §5 (paper IV.B: active joints J_HC A_1-3). Noexcept, no heap, never NaN: an unreachable target comes
/// back as a status naming the first failing arm.
#pragma once

#include <algorithm>
#include <cmath>

#include "robossis/core/units.hpp"
#include "robossis/sigma7/delta_geometry.hpp"

namespace robossis {

enum class DeltaIkStatus {
  kOk,           ///< all three arms reach the target on the elbow-out branch (and within limits when checked)
  kUnreachable,  ///< arm `arm` cannot reach: |G| > sqrt(E² + F²); its angle is the closest approach
  kJointLimit,   ///< reachable, but arm `arm` would leave its joint range (model-level check only)
  kInvalidInput  ///< the target is not finite
};

[[nodiscard]] inline const char* to_string(DeltaIkStatus s) noexcept {
  switch (s) {
    case DeltaIkStatus::kOk: return "ok";
    case DeltaIkStatus::kUnreachable: return "unreachable";
    case DeltaIkStatus::kJointLimit: return "joint_limit";
    case DeltaIkStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

template <class S>
struct DeltaIkResultT {
  Vector3<S> angles = Vector3<S>::Zero();  ///< θ_i [rad]; always finite
  DeltaIkStatus status = DeltaIkStatus::kInvalidInput;
  int arm = -1;  ///< first arm (0, 1, 2) that failed; -1 when ok()
  [[nodiscard]] bool ok() const noexcept { return status == DeltaIkStatus::kOk; }
};

using DeltaIkResult = DeltaIkResultT<double>;

/// Closed-form angle of arm i for effector centre p (docs/sigma7_kinematics.md §5). With a = x' − (R_B − r_E):
/// E = −2 a L_a, F = 2 z' L_a, G = a² + y'² + z'² + L_a² − L_b², E cos θ + F sin θ + G = 0, and the elbow-out
/// root θ = atan2(F, E) + acos(−G / sqrt(E² + F²)), evaluated as one atan2 of its sine and cosine:
/// θ = atan2(E w − F G, −E G − F w), w = sqrt(E² + F² − G²).
/// @returns false (and the closest-approach angle in theta) when the arm cannot reach p.
template <class S>
[[nodiscard]] bool delta_ik_arm(const DeltaGeometryT<S>& g, int i, const Vector3<NonDeduced<S>>& p,
                                NonDeduced<S>& theta) noexcept {
  const S xr = g.cos_phi(i) * p.x() + g.sin_phi(i) * p.y();
  const S yt = -g.sin_phi(i) * p.x() + g.cos_phi(i) * p.y();
  const S z = p.z();
  const S La = g.upper_arm(), Lb = g.forearm();
  const S a = xr - (g.base_radius() - g.effector_radius());
  const S E = S(-2) * a * La;
  const S F = S(2) * z * La;
  const S G = a * a + yt * yt + z * z + La * La - Lb * Lb;
  const S w2 = E * E + F * F - G * G;
  if (w2 >= S(0)) {
    const S w = std::sqrt(w2);
    theta = std::atan2(E * w - F * G, -E * G - F * w);
    return true;
  }
  // Closest approach: acos clamped to 0 (G < 0, target too close) or π (G > 0, too far).
  const S psi = std::atan2(F, E);
  const S pi = S(kPi);
  theta = (G > S(0)) ? psi + pi : psi;
  theta = std::atan2(std::sin(theta), std::cos(theta));
  return false;
}

/// Model angles θ for effector centre p_Δ in {Δ} [m], elbow-out branch of every arm (docs/sigma7_kinematics.md §5).
/// No joint-limit check here; Sigma7ModelT::delta_ik adds it.
template <class S>
[[nodiscard]] DeltaIkResultT<S> delta_ik(const DeltaGeometryT<S>& g, const Vector3<NonDeduced<S>>& p) noexcept {
  DeltaIkResultT<S> out;
  if (!p.allFinite()) {
    out.status = DeltaIkStatus::kInvalidInput;
    out.arm = -1;
    return out;
  }
  out.status = DeltaIkStatus::kOk;
  for (int i = 0; i < 3; ++i) {
    S th;
    if (!delta_ik_arm(g, i, p, th) && out.status == DeltaIkStatus::kOk) {
      out.status = DeltaIkStatus::kUnreachable;
      out.arm = i;
    }
    out.angles[i] = th;
  }
  return out;
}

}  // namespace robossis
