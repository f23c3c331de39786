/// @file
/// Robossis forward kinematics, numerical (docs/robossis_kinematics.md §6: three unknowns, the passive angles).
///
/// Given the actuated joints (d_i, theta_i), each spherical centre lies on a circle parameterised by the
/// passive angle psi_i:
///   B_i(psi_i) = A_i + d_i (sin psi_i a1_i + cos psi_i n_i),   n_i = Q_i Rx(theta_i) e_z,
/// and the three centres must keep the ring's distances: g_ij(psi) = |B_i - B_j|^2 - l_ij^2 = 0 for
/// (i,j) in {12, 23, 13}. The 3x3 system is solved by Newton steps, switching to Levenberg-Marquardt
/// damping whenever a Newton step does not reduce |g| (near singularities), warm-started from `seed`
/// (the previous cycle's psi; zeros at start-up). The pose is then recovered from the three points with
/// the frame construction of docs/robossis_kinematics.md §6 (R = F_B F_b^T, P = mean(B) - R mean(b)), and
/// validated by the IK limits (§6): psi within range and the spherical cone angle within its limit, d and theta
/// within range. Noexcept, no heap.
/// The branch found is the one continuous with the seed; every branch is listed by assembly_modes().
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "robossis/core/pose.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"
#include "robossis/robot/ik.hpp"
#include "robossis/robot/model.hpp"

namespace robossis {

/// The circle of leg i's spherical centre for fixed (d_i, theta_i): B(psi) = center + p sin psi + q cos psi,
/// with p = d a1 and q = d n (orthogonal, |p| = |q| = d).
template <class S>
struct LegCircleT {
  Vector3<S> center = Vector3<S>::Zero();
  Vector3<S> p = Vector3<S>::Zero();
  Vector3<S> q = Vector3<S>::Zero();

  [[nodiscard]] static LegCircleT from(const LegT<S>& leg, S length, S angle) noexcept {
    const Vector3<S> n = std::cos(angle) * leg.frame.col(2) - std::sin(angle) * leg.frame.col(1);
    return {leg.base_anchor, length * leg.frame.col(0), length * n};
  }
  [[nodiscard]] Vector3<S> point(S psi) const noexcept { return center + std::sin(psi) * p + std::cos(psi) * q; }
  [[nodiscard]] Vector3<S> point(S s, S c) const noexcept { return center + s * p + c * q; }
};

/// The three ring-side distances l_12, l_23, l_13 and the reference frame of the b_i.
template <class S>
struct RingTriangleT {
  Vector3<S> l2 = Vector3<S>::Zero();  ///< squared distances (l12^2, l23^2, l13^2)
  Matrix3<S> F_b = Matrix3<S>::Identity();
  Vector3<S> centroid_b = Vector3<S>::Zero();

  [[nodiscard]] static Matrix3<S> frame_of(const Vector3<NonDeduced<S>>& p1, const Vector3<NonDeduced<S>>& p2,
                                           const Vector3<NonDeduced<S>>& p3) noexcept {
    const Vector3<S> x = (p2 - p1).normalized();
    const Vector3<S> z = x.cross(p3 - p1).normalized();
    Matrix3<S> F;
    F << x, z.cross(x), z;
    return F;
  }
  [[nodiscard]] static RingTriangleT from(const RobossisModelT<S>& m) noexcept {
    const Vector3<NonDeduced<S>>& b1 = m.legs[0].platform_anchor;
    const Vector3<NonDeduced<S>>& b2 = m.legs[1].platform_anchor;
    const Vector3<NonDeduced<S>>& b3 = m.legs[2].platform_anchor;
    return {Vector3<S>((b1 - b2).squaredNorm(), (b2 - b3).squaredNorm(), (b1 - b3).squaredNorm()), frame_of(b1, b2, b3),
            (b1 + b2 + b3) / S(3)};
  }
  /// X_FM from the three spherical centres (docs/robossis_kinematics.md §6).
  void pose_from_points(const std::array<Vector3<S>, 3>& B, Vector3<S>& P, Matrix3<S>& R) const noexcept {
    R = frame_of(B[0], B[1], B[2]) * F_b.transpose();
    P = (B[0] + B[1] + B[2]) / S(3) - R * centroid_b;
  }
};

/// Residual g(psi) and its Jacobian dg/dpsi (docs/robossis_kinematics.md §6).
template <class S>
inline void fk_residual(const std::array<LegCircleT<S>, 3>& c, const Vector3<NonDeduced<S>>& l2,
                        const Vector3<NonDeduced<S>>& psi, Vector3<S>& g, Matrix3<S>& J,
                        std::array<Vector3<S>, 3>& B) noexcept {
  std::array<Vector3<S>, 3> dB;
  for (std::size_t i = 0; i < 3; ++i) {
    const S s = std::sin(psi[static_cast<Eigen::Index>(i)]), co = std::cos(psi[static_cast<Eigen::Index>(i)]);
    B[i] = c[i].point(s, co);
    dB[i] = co * c[i].p - s * c[i].q;
  }
  const Vector3<S> e12 = B[0] - B[1], e23 = B[1] - B[2], e13 = B[0] - B[2];
  g << e12.squaredNorm() - l2[0], e23.squaredNorm() - l2[1], e13.squaredNorm() - l2[2];
  J << S(2) * e12.dot(dB[0]), S(-2) * e12.dot(dB[1]), S(0),  //
      S(0), S(2) * e23.dot(dB[1]), S(-2) * e23.dot(dB[2]),   //
      S(2) * e13.dot(dB[0]), S(0), S(-2) * e13.dot(dB[2]);
}

enum class FkStatus : std::uint8_t {
  kConverged,      ///< |g| below tolerance and every joint within limits
  kJointLimit,     ///< converged, but a joint (input d/theta, or psi / cone) is outside its limits
  kMaxIterations,  ///< not converged within max_iterations (pose holds the best iterate)
  kSingular,       ///< no step could reduce |g| (singular configuration / no assembly near the seed)
  kInvalidInput,   ///< non-finite lengths, angles or seed, a length <= 0, or lengths so large that the
                   ///< iterates overflow (outputs zero / identity, never Inf or NaN)
};

[[nodiscard]] inline const char* to_string(FkStatus s) noexcept {
  switch (s) {
    case FkStatus::kConverged: return "converged";
    case FkStatus::kJointLimit: return "joint limit";
    case FkStatus::kMaxIterations: return "max iterations";
    case FkStatus::kSingular: return "singular";
    case FkStatus::kInvalidInput: return "invalid input";
  }
  return "unknown";
}

/// Default FK iteration budget: a warm-started solve converges in a few steps (docs/robossis_kinematics.md
/// §6); the rest leaves room for cold starts.
inline constexpr int kFkMaxIterations = 40;
/// Damping attempts per FK iteration before the solver stops looking for a decrease of |g|: each refused
/// attempt multiplies the damping by kFkDampingIncrease, so the attempts span twelve orders of magnitude.
inline constexpr int kFkDampingTries = 12;
/// Largest FK step in any passive angle [rad]: g is periodic in psi, and a longer step could jump to
/// another assembly branch.
inline constexpr double kFkMaxStep = 0.5;
/// Factor on the FK damping after an accepted step (toward Newton) ...
inline constexpr double kFkDampingDecrease = 0.1;
/// ... and after a refused one (toward gradient descent).
inline constexpr double kFkDampingIncrease = 10.0;
/// A solve that can no longer decrease |g| but is within this factor of the tolerance has reached the
/// rounding floor and counts as converged.
inline constexpr double kFkStallFactor = 100.0;

template <class S>
struct FkOptionsT {
  int max_iterations = kFkMaxIterations;
  S tolerance = S(kFkResidualTolerance);  ///< on max |g_ij| [m^2] (core/tolerances.hpp)
  bool check_limits = true;
};

/// FK result. Python: `.ok`, `.position`, `.rotation`.
template <class S>
struct FkResultT {
  Vector3<S> position = Vector3<S>::Zero();        ///< P [m]
  Matrix3<S> rotation = Matrix3<S>::Identity();    ///< R
  Vector3<S> passive_angles = Vector3<S>::Zero();  ///< psi_i [rad], wrapped to (-pi, pi]
  std::array<Vector3<S>, 3> spherical_centers{Vector3<S>::Zero(), Vector3<S>::Zero(),
                                              Vector3<S>::Zero()};  ///< B_i in {F}
  std::array<LegStatusT<S>, 3> legs{};                              ///< limit status per leg (when check_limits)
  int iterations = 0;                                               ///< accepted Newton / LM steps
  S residual = S(0);  ///< max_ij | |B_i - B_j| - l_ij | [m] at the returned pose
  /// max_i |wrap(psi_i - seed_i)| [rad]: how far the solution moved from the warm start. A jump much larger
  /// than one control period's motion suggests a switch of assembly branch (docs/robossis_kinematics.md §6: a fault).
  S seed_distance = S(0);
  FkStatus status = FkStatus::kInvalidInput;

  [[nodiscard]] bool ok() const noexcept { return status == FkStatus::kConverged; }
  [[nodiscard]] PoseT<S> pose() const noexcept { return {position, rotation}; }
};

/// Wrap an angle to (-pi, pi].
template <class S>
[[nodiscard]] inline S wrap_angle(S a) noexcept {
  const S two_pi = S(2 * EIGEN_PI);
  a = std::fmod(a, two_pi);
  if (a > S(EIGEN_PI)) a -= two_pi;
  if (a <= -S(EIGEN_PI)) a += two_pi;
  return a;
}

/// Solve g(psi) = 0 from `psi` (in/out); returns iterations (negative: failed, -1 singular, -2 max iter,
/// -3 the residual or its Jacobian overflowed: finite input far beyond the robot's size).
template <class S>
inline int fk_solve_passive(const std::array<LegCircleT<S>, 3>& c, const Vector3<NonDeduced<S>>& l2, Vector3<S>& psi,
                            const FkOptionsT<S>& opt, std::array<Vector3<S>, 3>& B) noexcept {
  Vector3<S> g;
  Matrix3<S> J;
  fk_residual(c, l2, psi, g, J, B);
  S r2 = g.squaredNorm();
  if (!std::isfinite(r2) || !J.allFinite()) return -3;
  S lambda = S(0);
  int it = 0;
  for (; it < opt.max_iterations; ++it) {
    if (g.cwiseAbs().maxCoeff() <= opt.tolerance) return it;
    bool accepted = false;
    for (int tries = 0; tries < kFkDampingTries && !accepted; ++tries) {
      Vector3<S> step;
      const S det = J.determinant();
      const S scale = J.cwiseAbs().maxCoeff();
      if (lambda == S(0) && std::abs(det) > S(kFkSingularDeterminant) * scale * scale * scale) {
        step = -(J.inverse() * g);
      } else {
        const Matrix3<S> JtJ = J.transpose() * J;
        if (lambda == S(0)) lambda = S(kFkInitialDamping) * (JtJ.trace() / S(3) + S(kFkDampingFloor));
        step = -((JtJ + lambda * Matrix3<S>::Identity()).inverse() * (J.transpose() * g));
      }
      // Keep steps bounded (the residual is periodic in psi).
      const S n = step.cwiseAbs().maxCoeff();
      if (n > S(kFkMaxStep)) step *= S(kFkMaxStep) / n;
      Vector3<S> psi_new = psi + step;
      Vector3<S> g_new;
      Matrix3<S> J_new;
      std::array<Vector3<S>, 3> B_new;
      fk_residual(c, l2, psi_new, g_new, J_new, B_new);
      const S r2_new = g_new.squaredNorm();
      if (std::isfinite(r2_new) && J_new.allFinite() && (r2_new < r2 || g_new.cwiseAbs().maxCoeff() <= opt.tolerance)) {
        psi = psi_new;
        g = g_new;
        J = J_new;
        B = B_new;
        r2 = r2_new;
        lambda = lambda * S(kFkDampingDecrease);
        if (lambda < S(kFkDampingReset)) lambda = S(0);
        accepted = true;
      } else {
        const Matrix3<S> JtJ = J.transpose() * J;
        lambda =
            std::max(lambda * S(kFkDampingIncrease), S(kFkInitialDamping) * (JtJ.trace() / S(3) + S(kFkDampingFloor)));
      }
    }
    if (!accepted) {
      // No decrease possible: converged to machine precision, or stuck at a singular point.
      if (g.cwiseAbs().maxCoeff() <= S(kFkStallFactor) * opt.tolerance) return it;
      return -1;
    }
  }
  if (g.cwiseAbs().maxCoeff() <= opt.tolerance) return it;
  return -2;
}

/// Numerical FK: actuated joints (lengths d_i [m], angles theta_i [rad]) -> moving-ring pose X_FM.
/// `seed` = initial passive angles psi (the previous solution for a warm start; zeros at start-up).
/// Noexcept, no heap. Python: `model.fk(lengths, angles, seed=None)`.
template <class S>
inline void fk(const RobossisModelT<S>& model, const Vector3<NonDeduced<S>>& lengths,
               const Vector3<NonDeduced<S>>& angles, const Vector3<NonDeduced<S>>& seed, FkResultT<S>& out,
               const FkOptionsT<S>& opt = {}) noexcept {
  out = FkResultT<S>{};
  if (!lengths.allFinite() || !angles.allFinite() || !seed.allFinite() || !(lengths.minCoeff() > S(0))) {
    out.status = FkStatus::kInvalidInput;
    return;
  }
  const RingTriangleT<S> tri = RingTriangleT<S>::from(model);
  std::array<LegCircleT<S>, 3> c;
  for (std::size_t i = 0; i < 3; ++i)
    c[i] =
        LegCircleT<S>::from(model.legs[i], lengths[static_cast<Eigen::Index>(i)], angles[static_cast<Eigen::Index>(i)]);
  Vector3<S> psi = seed;
  std::array<Vector3<S>, 3> B;
  const int it = fk_solve_passive(c, tri.l2, psi, opt, B);
  for (int i = 0; i < 3; ++i) {
    psi[i] = wrap_angle(psi[i]);
    out.seed_distance = std::max(out.seed_distance, std::abs(wrap_angle(psi[i] - seed[i])));
  }
  out.passive_angles = psi;
  out.spherical_centers = B;
  out.iterations = it >= 0 ? it : opt.max_iterations;
  tri.pose_from_points(B, out.position, out.rotation);
  out.residual = std::max({std::abs((B[0] - B[1]).norm() - std::sqrt(tri.l2[0])),
                           std::abs((B[1] - B[2]).norm() - std::sqrt(tri.l2[1])),
                           std::abs((B[0] - B[2]).norm() - std::sqrt(tri.l2[2]))});
  bool finite = it != -3 && out.position.allFinite() && out.rotation.allFinite() && std::isfinite(out.residual) &&
                psi.allFinite() && std::isfinite(out.seed_distance);
  for (const Vector3<S>& b : B) finite = finite && b.allFinite();
  if (!finite) {  // lengths far beyond the robot: no pose, and never an Inf or NaN in the result
    const int iterations = out.iterations;
    out = FkResultT<S>{};
    out.iterations = iterations;
    out.status = FkStatus::kInvalidInput;
    return;
  }
  if (it == -1) {
    out.status = FkStatus::kSingular;
    return;
  }
  if (it == -2) {
    out.status = FkStatus::kMaxIterations;
    return;
  }
  out.status = FkStatus::kConverged;
  if (!opt.check_limits) return;
  bool within = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const LegT<S>& leg = model.legs[i];
    LegStatusT<S>& st = out.legs[i];
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    const S ps = psi[k];
    // kappa = acos(e_z . R_S e_z) = acos(u . R C e_z), u = (B - A) / d the leg axis.
    const Vector3<S> u = (std::sin(ps) * c[i].p + std::cos(ps) * c[i].q) / lengths[k];
    const S cone_cos = u.dot(out.rotation * leg.socket_rotation.col(2));
    const S kappa = std::acos(std::clamp(cone_cos, S(-1), S(1)));
    st.add(LegJoint::kActive, leg.active.excess(angles[k]));
    st.add(LegJoint::kPassive, leg.passive.excess(ps));
    st.add(LegJoint::kLength, leg.length.excess(lengths[k]));
    st.add(LegJoint::kSpherical, kappa - leg.cone_limit);
    within = within && st.ok();
  }
  if (!within) out.status = FkStatus::kJointLimit;
}

/// Returning overload.
template <class S>
[[nodiscard]] inline FkResultT<S> fk(const RobossisModelT<S>& model, const Vector3<NonDeduced<S>>& lengths,
                                     const Vector3<NonDeduced<S>>& angles,
                                     const Vector3<NonDeduced<S>>& seed = Vector3<S>::Zero(),
                                     const FkOptionsT<S>& opt = {}) noexcept {
  FkResultT<S> r;
  fk(model, lengths, angles, seed, r, opt);
  return r;
}

using FkOptions = FkOptionsT<double>;
using FkResult = FkResultT<double>;

}  // namespace robossis
