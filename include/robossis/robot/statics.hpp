/// @file
/// Robossis statics (docs/robossis_kinematics.md §5): actuator efforts <-> wrench on the moving ring.
///
/// Efforts tau = (f1, tau_th1, f2, tau_th2, f3, tau_th3) in the joint order of the Jacobian (f_i [N] along
/// u_i, tau_th,i [N*m] about the actuated axis). The wrench w = [f; m] acts on the moving ring, expressed in
/// {F}, with the moment about the ring centre (origin of {M}). By virtual work (tau . q_dot = w . t for
/// every twist t): w = J^T tau. Each linear actuator pushes along u_i through B_i; each rotary actuator
/// contributes a force tau_th,i / (d_i cos psi_i) along -y'_i through B_i.
/// To size the actuators for an external load, solve J^T tau = w_ext (efforts_from_wrench).
/// Noexcept, no heap.
#pragma once

#include <Eigen/LU>

#include "robossis/core/spatial.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"
#include "robossis/robot/model.hpp"

namespace robossis {

/// w = J^T tau. No status: where the efforts may come near the double range (the product can overflow),
/// use wrench_from_efforts_checked.
template <class S>
[[nodiscard]] inline Vector6<S> wrench_from_efforts(const Matrix6<S>& J,
                                                    const Vector6<NonDeduced<S>>& efforts) noexcept {
  return J.transpose() * efforts;
}

template <class S>
struct WrenchResultT {
  Vector6<S> wrench = Vector6<S>::Zero();  ///< [f; m] on the moving ring in {F}; zero unless ok
  bool ok = false;                         ///< false for non-finite J or efforts, or a wrench that overflows
};

/// w = J^T tau with a status: a non-finite J or efforts, or a product that overflows, gives ok = false and
/// a zero wrench (never an Inf or NaN with ok = true).
template <class S>
[[nodiscard]] inline WrenchResultT<S> wrench_from_efforts_checked(const Matrix6<S>& J,
                                                                  const Vector6<NonDeduced<S>>& efforts) noexcept {
  WrenchResultT<S> r;
  if (!J.allFinite() || !efforts.allFinite()) return r;
  const Vector6<S> w = J.transpose() * efforts;
  if (!w.allFinite()) return r;
  r.wrench = w;
  r.ok = true;
  return r;
}

template <class S>
struct EffortsResultT {
  Vector6<S> efforts = Vector6<S>::Zero();  ///< (f1, tau_th1, f2, tau_th2, f3, tau_th3)
  bool ok = false;                          ///< false at a singular J (efforts meaningless) or on overflow
};

/// Efforts that balance the wrench: J^T tau = wrench (FullPivLU on the fixed 6x6, no heap).
template <class S>
[[nodiscard]] inline EffortsResultT<S> efforts_from_wrench(const Matrix6<S>& J,
                                                           const Vector6<NonDeduced<S>>& wrench) noexcept {
  EffortsResultT<S> r;
  if (!J.allFinite() || !wrench.allFinite()) return r;
  Eigen::FullPivLU<Matrix6<S>> lu(J.transpose());
  lu.setThreshold(S(kEffortsPivotThreshold));
  if (!lu.isInvertible()) return r;
  const Vector6<S> efforts = lu.solve(wrench);
  if (!efforts.allFinite()) return r;  // a finite wrench near the double range can overflow the solve
  r.efforts = efforts;
  r.ok = true;
  return r;
}

/// The same for a Wrench on the moving ring, expressed in {F} with the torque about the ring centre.
template <class S>
[[nodiscard]] inline EffortsResultT<S> efforts_from_wrench(const Matrix6<S>& J,
                                                           const WrenchT<NonDeduced<S>>& wrench_F) noexcept {
  return efforts_from_wrench(J, Vector6<S>(wrench_F.vector()));
}

/// True when every effort is within the leg ratings (|f_i| <= max_force, |tau_i| <= max_torque).
template <class S>
[[nodiscard]] inline bool efforts_within_ratings(const RobossisModelT<S>& model,
                                                 const Vector6<NonDeduced<S>>& efforts) noexcept {
  for (int i = 0; i < 3; ++i) {
    const auto& leg = model.legs[static_cast<std::size_t>(i)];
    if (!(std::abs(efforts[2 * i]) <= leg.max_force) || !(std::abs(efforts[2 * i + 1]) <= leg.max_torque)) return false;
  }
  return true;
}

using EffortsResult = EffortsResultT<double>;
using WrenchResult = WrenchResultT<double>;

}  // namespace robossis
