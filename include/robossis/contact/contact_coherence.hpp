/// @file
/// Contact quality options for the bone penalty force: temporal coherence (hysteresis) on the
/// winning SAT axis per box pair, a pop-through guard, and Hunt-Crossley damping
/// ([HuntCrossley1975]; docs/teleoperation.md, "Rendering bounds").
///
/// - Coherence: plain SAT (sat.hpp) takes argmin over the 15 axis overlaps every tick, so two nearly equal
///   overlaps make the normal chatter between their axes. Here the previous tick's axis is kept unless the
///   new minimum is smaller than its overlap by more than rel * o_prev + abs (the hysteresis of docs/teleoperation.md,
///   "Rendering bounds", decided each step).
/// - Pop-through guard: once the depth exceeds the thinner box's half width along the axis,
///   min(r_a(L), r_b(L)) with r(L) = sum_i w_i |A_i . L|, sign(t . L) (and with it the normal) can flip and
///   push the fragment through. If the chosen normal points against the previous one (n . n_prev < 0) at
///   such a depth, the previous axis and orientation are kept and the depth is the travel still needed to
///   separate along it: d = r_a + r_b - t . n_prev (equal to the SAT overlap while t . n_prev >= 0, and
///   continuous through t . n_prev = 0).
/// - Hunt-Crossley: lambda = k d^p + lambda_c d^p d_dot per pair, F = max(lambda, 0) n, with
///   d_dot = -v . n the penetration rate (v: the ring's linear velocity). It replaces eq. 7's -c v.
/// Departures: with a kept axis the contact point is sat_contact's estimate for its own winning axis (only
/// the torque arm uses it; near a face-edge tie that estimate is the face's, so it does not alternate with
/// the argmin). Defaults (all off) give exactly compute_bone_contact (paper eq. 6-7).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "robossis/contact/penalty_force.hpp"
#include "robossis/contact/sat.hpp"
#include "robossis/core/check.hpp"

namespace robossis {

template <class S>
struct ContactQualityOptionsT {
  bool coherence = false;           ///< keep the previous axis unless another is smaller by the margin
  S relative_margin = S(0.05);      ///< rel: fraction of the previous axis's overlap
  S absolute_margin = S(1e-4);      ///< abs [m]  // structure: not-a-tolerance (a default parameter)
  bool pop_through_guard = false;   ///< keep the previous normal's orientation once deeper than half a box
  bool hunt_crossley = false;       ///< lambda = k d^p + lambda_c d^p d_dot instead of eq. 7's damping
  S hunt_crossley_damping = S(0);   ///< lambda_c [N*s/m^(p+1)]
  S hunt_crossley_exponent = S(1);  ///< p (1..1.5 typical); k of PenaltyParameters then has unit N/m^p

  /// All of the paper's behaviour plus coherence and the guard (the recommended setting).
  [[nodiscard]] static ContactQualityOptionsT coherent() noexcept {
    ContactQualityOptionsT o;
    o.coherence = true;
    o.pop_through_guard = true;
    return o;
  }
  /// Throws InvalidArgument naming the value unless margins >= 0, lambda_c >= 0, p in [1, 2].
  void validate() const {
    ROBOSSIS_THROW_UNLESS(std::isfinite(relative_margin) && relative_margin >= S(0) && relative_margin < S(1),
                          "relative_margin = " << relative_margin << "; expected 0 <= value < 1");
    ROBOSSIS_THROW_UNLESS(std::isfinite(absolute_margin) && absolute_margin >= S(0),
                          "absolute_margin = " << absolute_margin << " m; expected a finite value >= 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(hunt_crossley_damping) && hunt_crossley_damping >= S(0),
                          "hunt_crossley_damping = " << hunt_crossley_damping << "; expected a finite value >= 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(hunt_crossley_exponent) && hunt_crossley_exponent >= S(1) &&
                              hunt_crossley_exponent <= S(2),
                          "hunt_crossley_exponent = " << hunt_crossley_exponent << "; expected 1 <= p <= 2");
  }
};
using ContactQualityOptions = ContactQualityOptionsT<double>;

/// What a pair remembers between ticks.
template <class S>
struct PairCoherenceT {
  int axis = -1;                           ///< axis in contact at the last tick, -1: not in contact
  Vector3<S> normal = Vector3<S>::Zero();  ///< oriented normal of the last tick
  bool kept = false;                       ///< this tick: coherence kept the previous axis over the argmin
  bool guarded = false;                    ///< this tick: the pop-through guard kept the orientation
};
using PairCoherence = PairCoherenceT<double>;

/// Half width of box o along unit direction L: sum_i w_i |A_i . L|.
template <class S>
[[nodiscard]] inline S obb_radius_along(const ObbT<S>& o, const Vector3<S>& L) noexcept {
  return o.half_extents[0] * std::abs(o.rotation.col(0).dot(L)) +
         o.half_extents[1] * std::abs(o.rotation.col(1).dot(L)) +
         o.half_extents[2] * std::abs(o.rotation.col(2).dot(L));
}

/// sat_contact with hysteresis on the axis and the pop-through guard (see @file); `state` carries the
/// previous tick of this pair and is updated. Noexcept, no heap. With both options off it returns
/// sat_contact(a, b) and only records the state.
template <class S>
[[nodiscard]] ContactT<S> sat_contact_coherent(const ObbT<S>& a, const ObbT<S>& b, const ContactQualityOptionsT<S>& opt,
                                               PairCoherenceT<S>& state) noexcept {
  ContactT<S> c = sat_contact(a, b);
  state.kept = state.guarded = false;
  if (!c.colliding) {
    state.axis = -1;
    state.normal.setZero();
    return c;
  }
  const int prev = state.axis;
  if (prev >= 0 && prev < 15 && (opt.coherence || opt.pop_through_guard)) {
    const Vector3<S> L = sat_axis_direction(a, b, prev);  // unit, not oriented; zero for a skipped edge pair
    if (L.squaredNorm() > S(0.5)) {
      const S ra = obb_radius_along(a, L), rb = obb_radius_along(b, L);
      const S tl = (b.center - a.center).dot(L);
      const S o_prev = ra + rb - std::abs(tl);  // same overlap as sat_axis_overlaps (up to rounding)
      const bool flips = c.normal.dot(state.normal) < S(0);
      const bool deep = c.depth > std::min(ra, rb);
      if (opt.pop_through_guard && flips && deep) {
        // Keep the previous axis and orientation; depth = travel needed to separate along it.
        const Vector3<S> n = state.normal.dot(L) >= S(0) ? L : Vector3<S>(-L);
        c.normal = n;
        c.depth = ra + rb - (b.center - a.center).dot(n);
        c.axis = prev;
        state.guarded = true;
      } else if (opt.coherence && c.axis != prev && o_prev >= S(0) &&
                 !(c.depth < o_prev * (S(1) - opt.relative_margin) - opt.absolute_margin)) {
        S s = tl >= S(0) ? S(1) : S(-1);
        if (opt.pop_through_guard && deep && (s * L).dot(state.normal) < S(0)) s = -s;  // do not flip through
        c.normal = s * L;
        c.depth = ra + rb - s * tl;
        c.axis = prev;
        state.kept = true;
      }
    }
  }
  if (!std::isfinite(c.depth + c.normal.sum())) {  // never a NaN to the force (cannot happen for valid boxes)
    c = ContactT<S>{};
    c.status = ContactStatus::kDegenerateInput;
    state.axis = -1;
    state.normal.setZero();
    return c;
  }
  state.axis = c.axis;
  state.normal = c.normal;
  return c;
}

/// Per-pair memory for compute_bone_contact with options; make once per model (allocates).
template <class S>
struct ContactCoherenceStateT {
  ContactCoherenceStateT() = default;
  explicit ContactCoherenceStateT(const BoneModelT<S>& model) : pairs(model.pair_count()) {}
  std::vector<PairCoherenceT<S>> pairs;
  void reset() noexcept {
    for (auto& p : pairs) p = PairCoherenceT<S>{};
  }
};
using ContactCoherenceState = ContactCoherenceStateT<double>;

/// compute_bone_contact (eq. 6-7) with the quality options of this header. `state` must be made for the
/// same model (else kSizeMismatch). Noexcept, no heap. With default options the result equals
/// compute_bone_contact(model, params, X_FM, V_F, data) bit for bit, including kNonFiniteInput for a
/// wrench that overflows (then the pair memory is reset too).
template <class S>
BoneContactStatus compute_bone_contact(const BoneModelT<S>& model, const PenaltyParametersT<S>& params,
                                       const ContactQualityOptionsT<S>& opt, const PoseT<S>& X_FM, const TwistT<S>& V_F,
                                       BoneContactDataT<S>& data, ContactCoherenceStateT<S>& state) noexcept {
  data.contact_count = 0;
  data.max_depth = S(0);
  data.spring_F = {};
  data.wrench_F = {};
  const std::size_t nd = model.distal_M.size(), np = model.proximal_F.size();
  if (data.distal_F.size() != nd || data.pairs.size() != np * nd || state.pairs.size() != np * nd) {
    return data.status = BoneContactStatus::kSizeMismatch;
  }
  if (!X_FM.is_finite() || !V_F.is_finite()) {
    for (auto& pair : data.pairs) pair.contact = {};
    state.reset();
    return data.status = BoneContactStatus::kNonFiniteInput;
  }
  for (std::size_t d = 0; d < nd; ++d) data.distal_F[d] = model.distal_M[d].transformed(X_FM);

  Vector3<S> force = Vector3<S>::Zero(), torque = Vector3<S>::Zero(), hc_force = Vector3<S>::Zero(),
             hc_torque = Vector3<S>::Zero();
  for (std::size_t p = 0; p < np; ++p) {
    for (std::size_t d = 0; d < nd; ++d) {
      const std::size_t k = p * nd + d;
      PairContactT<S>& pair = data.pairs[k];
      pair.proximal = static_cast<int>(p);
      pair.distal = static_cast<int>(d);
      pair.contact = sat_contact_coherent(model.proximal_F[p], data.distal_F[d], opt, state.pairs[k]);
      if (!pair.contact.colliding) continue;
      const ContactT<S>& c = pair.contact;
      const Vector3<S> arm = c.point - X_FM.position;
      if (opt.hunt_crossley) {
        const S dp = std::pow(c.depth, opt.hunt_crossley_exponent);
        const S d_dot = -V_F.linear.dot(c.normal);
        const S lam_spring = params.stiffness * dp;
        const S lam = std::max(lam_spring + opt.hunt_crossley_damping * dp * d_dot, S(0));  // never pulls
        const Vector3<S> fs = lam_spring * c.normal, f = lam * c.normal;
        force += fs;
        torque += arm.cross(fs);
        hc_force += f;
        hc_torque += arm.cross(f);
      } else {
        const Vector3<S> f = params.stiffness * c.depth * c.normal;
        force += f;
        torque += arm.cross(f);
      }
      ++data.contact_count;
      data.max_depth = std::max(data.max_depth, c.depth);
    }
  }
  data.spring_F = {force, torque};
  if (opt.hunt_crossley) {
    data.wrench_F = {hc_force, hc_torque};
    if (data.contact_count > 0) data.wrench_F.torque -= params.angular_damping * V_F.angular;
  } else {
    data.wrench_F = data.spring_F;
    if (data.contact_count > 0) {
      data.wrench_F.force -= params.damping * V_F.linear;
      data.wrench_F.torque -= params.angular_damping * V_F.angular;
    }
  }
  if (!detail::bone_wrench_finite(data)) {
    state.reset();
    return data.status;
  }
  return data.status = BoneContactStatus::kOk;
}

}  // namespace robossis
