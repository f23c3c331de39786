/// @file
/// Penalty force between the bone fragments (paper eq. 6-7, Algorithm 2 lines 25-26).
///
/// For every proximal x distal box pair in contact (sat_contact with a = proximal, b = distal, so the
/// normal points from the proximal box toward the distal one):
///   F_col = sum_pairs k * d * n                                        (eq. 6, summed as in Algorithm 2)
///   F_g   = F_col - c * v                                              (eq. 7)
/// Departures from the paper, on purpose:
/// - The damping term -c v is applied only while at least one pair is in contact (the paper's eq. 7 is
///   evaluated every tick, which would drag the free hand through empty space).
/// - A torque about the moving-ring centre is returned as well: sum (p - P) x (k d n) over the pairs,
///   with p the contact point estimate of sat_contact, minus an optional angular damping (0 by default,
///   as in the paper). Callers that, like the paper, only render a force can ignore it.
/// - Every pair is tested; the paper's Algorithm 2 returns from the whole double loop at the first
///   separating axis of any pair.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "robossis/contact/bone_model.hpp"
#include "robossis/contact/sat.hpp"
#include "robossis/core/check.hpp"
#include "robossis/core/pose.hpp"
#include "robossis/core/spatial.hpp"

namespace robossis {

template <class S>
struct PenaltyParametersT {
  S stiffness = S(1000);     ///< k [N/m], eq. 6 (paper: 1000 N/m)
  S damping = S(10);         ///< c [N*s/m], eq. 7 (paper: 10 N*s/m)
  S angular_damping = S(0);  ///< [N*m*s/rad] on the ring's angular velocity; not in the paper

  /// Throws InvalidArgument naming the value unless all are finite and k > 0, c >= 0, angular >= 0.
  [[nodiscard]] static PenaltyParametersT checked(S stiffness, S damping, S angular_damping = S(0)) {
    ROBOSSIS_THROW_UNLESS(std::isfinite(stiffness) && stiffness > S(0),
                          "stiffness = " << stiffness << " N/m; expected a finite value > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(damping) && damping >= S(0),
                          "damping = " << damping << " N*s/m; expected a finite value >= 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(angular_damping) && angular_damping >= S(0),
                          "angular_damping = " << angular_damping << " N*m*s/rad; expected a finite value >= 0");
    return {stiffness, damping, angular_damping};
  }
};

using PenaltyParameters = PenaltyParametersT<double>;

/// One proximal x distal pair and its SAT result (frame {F}).
template <class S>
struct PairContactT {
  int proximal = 0;  ///< index into BoneModel::proximal_F
  int distal = 0;    ///< index into BoneModel::distal_M
  ContactT<S> contact;
};

enum class BoneContactStatus : std::uint8_t {
  kOk,
  kNonFiniteInput,  ///< X_FM or the twist had NaN/Inf, or finite values so large that the wrench
                    ///< overflows (e.g. a velocity near 1e308 m/s): zero wrench, no contacts
  kSizeMismatch,    ///< the data was made for a model with other box counts: zero wrench
};

[[nodiscard]] inline const char* to_string(BoneContactStatus s) noexcept {
  switch (s) {
    case BoneContactStatus::kOk: return "ok";
    case BoneContactStatus::kNonFiniteInput: return "non-finite input";
    case BoneContactStatus::kSizeMismatch: return "size mismatch";
  }
  return "?";
}

/// Preallocated workspace and result of compute_bone_contact (Pinocchio's Model/Data split): make it once
/// per model (allocates), then every update writes into it without allocating.
template <class S>
struct BoneContactDataT {
  BoneContactDataT() = default;
  explicit BoneContactDataT(const BoneModelT<S>& model) : distal_F(model.distal_M.size()), pairs(model.pair_count()) {}

  std::vector<ObbT<S>> distal_F;       ///< distal boxes in {F} at the last update
  std::vector<PairContactT<S>> pairs;  ///< every pair, index = proximal * n_distal + distal
  std::size_t contact_count = 0;       ///< pairs in contact
  S max_depth = S(0);                  ///< [m] deepest pair
  WrenchT<S> spring_F;                 ///< eq. 6 alone: on the distal fragment, in {F}, torque about the ring centre
  WrenchT<S> wrench_F;                 ///< eq. 7: spring_F plus damping (only while in contact)
  BoneContactStatus status = BoneContactStatus::kOk;
};

using PairContact = PairContactT<double>;
using BoneContactData = BoneContactDataT<double>;

namespace detail {
/// The wrench of a finished update is finite, else the update becomes kNonFiniteInput: zero wrench, no
/// contacts (a finite input may still overflow, e.g. c v with v near the double range).
template <class S>
[[nodiscard]] inline bool bone_wrench_finite(BoneContactDataT<S>& data) noexcept {
  if (data.wrench_F.force.allFinite() && data.wrench_F.torque.allFinite() && data.spring_F.force.allFinite() &&
      data.spring_F.torque.allFinite()) {
    return true;
  }
  data.contact_count = 0;
  data.max_depth = S(0);
  data.spring_F = {};
  data.wrench_F = {};
  for (auto& pair : data.pairs) pair.contact = {};
  data.status = BoneContactStatus::kNonFiniteInput;
  return false;
}
}  // namespace detail

/// Contact and penalty wrench on the distal fragment for the moving-ring pose X_FM and its twist V_F
/// (linear = velocity of the ring centre, angular = angular velocity, both in {F}). Noexcept, no heap.
/// On failure the wrench is zero and the status says why; a wrench that overflows is a failure too.
template <class S>
BoneContactStatus compute_bone_contact(const BoneModelT<S>& model, const PenaltyParametersT<S>& params,
                                       const PoseT<S>& X_FM, const TwistT<S>& V_F, BoneContactDataT<S>& data) noexcept {
  data.contact_count = 0;
  data.max_depth = S(0);
  data.spring_F = {};
  data.wrench_F = {};
  const std::size_t nd = model.distal_M.size(), np = model.proximal_F.size();
  if (data.distal_F.size() != nd || data.pairs.size() != np * nd) {
    return data.status = BoneContactStatus::kSizeMismatch;
  }
  if (!X_FM.is_finite() || !V_F.is_finite()) {
    for (auto& pair : data.pairs) pair.contact = {};
    return data.status = BoneContactStatus::kNonFiniteInput;
  }
  for (std::size_t d = 0; d < nd; ++d) data.distal_F[d] = model.distal_M[d].transformed(X_FM);

  Vector3<S> force = Vector3<S>::Zero(), torque = Vector3<S>::Zero();
  for (std::size_t p = 0; p < np; ++p) {
    for (std::size_t d = 0; d < nd; ++d) {
      PairContactT<S>& pair = data.pairs[p * nd + d];
      pair.proximal = static_cast<int>(p);
      pair.distal = static_cast<int>(d);
      pair.contact = sat_contact(model.proximal_F[p], data.distal_F[d]);
      if (!pair.contact.colliding) continue;
      const Vector3<S> f = params.stiffness * pair.contact.depth * pair.contact.normal;
      force += f;
      torque += (pair.contact.point - X_FM.position).cross(f);
      ++data.contact_count;
      data.max_depth = std::max(data.max_depth, pair.contact.depth);
    }
  }
  data.spring_F = {force, torque};
  data.wrench_F = data.spring_F;
  if (data.contact_count > 0) {
    data.wrench_F.force -= params.damping * V_F.linear;
    data.wrench_F.torque -= params.angular_damping * V_F.angular;
  }
  if (!detail::bone_wrench_finite(data)) return data.status;
  return data.status = BoneContactStatus::kOk;
}

}  // namespace robossis
