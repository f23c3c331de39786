/// @file
/// Conditioning and singularity flag of Robossis (docs/robossis_kinematics.md §5, §7).
///
/// Singular values of the dimensionally homogeneous Jacobian J_h (jacobian.hpp): sigma_min -> 0 at a
/// Type-II (parallel) singularity, condition -> infinity also at a Type-I (U-joint, cos psi = 0) one.
/// With the default geometry cond(J_h) = 2.41 at home (docs/robossis_kinematics.md §10). Noexcept, no heap
/// (fixed-size JacobiSVD without U/V).
#pragma once

#include <cmath>
#include <limits>

#include <Eigen/SVD>

#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"
#include "robossis/robot/ik.hpp"
#include "robossis/robot/jacobian.hpp"
#include "robossis/robot/model.hpp"

namespace robossis {

/// Thresholds of the singularity flag (unitless, on J_h).
template <class S>
struct SingularityThresholdsT {
  S min_sigma = S(kSingularMinSigma);          ///< flag when sigma_min(J_h) < min_sigma
  S max_condition = S(kSingularMaxCondition);  ///< flag when cond(J_h) > max_condition
};

template <class S>
struct ConditioningT {
  S sigma_min = S(0);
  S sigma_max = S(0);
  S condition = std::numeric_limits<S>::infinity();  ///< sigma_max / sigma_min
  bool singular = true;
};

/// Conditioning at the pose of an IK result (kInvalidInput / kDegenerate IK -> singular).
template <class S>
[[nodiscard]] inline ConditioningT<S> conditioning(const RobossisModelT<S>& model, const IkResultT<S>& ik,
                                                   const SingularityThresholdsT<S>& th = {}) noexcept {
  ConditioningT<S> c;
  if (ik.status == IkStatus::kInvalidInput || ik.status == IkStatus::kDegenerate) return c;
  const Matrix6<S> Jh = homogeneous_jacobian(model, ik);
  if (!Jh.allFinite()) return c;
  const Eigen::JacobiSVD<Matrix6<S>> svd(Jh);
  const Vector6<NonDeduced<S>>& sv = svd.singularValues();
  c.sigma_max = sv[0];
  c.sigma_min = sv[5];
  c.condition = c.sigma_min > S(0) ? c.sigma_max / c.sigma_min : std::numeric_limits<S>::infinity();
  c.singular = !(c.sigma_min >= th.min_sigma) || !(c.condition <= th.max_condition);
  return c;
}

/// Conditioning at (position, rotation).
template <class S>
[[nodiscard]] inline ConditioningT<S> conditioning(const RobossisModelT<S>& model,
                                                   const Vector3<NonDeduced<S>>& position,
                                                   const Matrix3<NonDeduced<S>>& rotation,
                                                   const SingularityThresholdsT<S>& th = {}) noexcept {
  return conditioning(model, ik(model, position, rotation), th);
}

/// Singularity flag at (position, rotation).
template <class S>
[[nodiscard]] inline bool is_singular(const RobossisModelT<S>& model, const Vector3<NonDeduced<S>>& position,
                                      const Matrix3<NonDeduced<S>>& rotation,
                                      const SingularityThresholdsT<S>& th = {}) noexcept {
  return conditioning(model, position, rotation, th).singular;
}

using SingularityThresholds = SingularityThresholdsT<double>;
using Conditioning = ConditioningT<double>;

}  // namespace robossis
