/// @file
/// Twists and wrenches. As 6-vectors both are ordered [linear; angular]: twist = [v; w] (velocity of the
/// frame origin [m/s]; angular velocity [rad/s]), wrench = [f; tau] (force [N]; torque [N*m] about a
/// stated point). The frame they are expressed in is part of the variable name (`V_F`, `W_F`).
#pragma once

#include "robossis/core/types.hpp"

namespace robossis {

template <class S>
struct TwistT {
  Vector3<S> linear = Vector3<S>::Zero();   ///< v [m/s]
  Vector3<S> angular = Vector3<S>::Zero();  ///< w [rad/s]

  [[nodiscard]] Vector6<S> vector() const noexcept {
    Vector6<S> x;
    x << linear, angular;
    return x;
  }
  [[nodiscard]] static TwistT from_vector(const Vector6<S>& x) noexcept {
    return {x.template head<3>(), x.template tail<3>()};
  }
  [[nodiscard]] bool is_finite() const noexcept { return linear.allFinite() && angular.allFinite(); }
};

template <class S>
struct WrenchT {
  Vector3<S> force = Vector3<S>::Zero();   ///< f [N]
  Vector3<S> torque = Vector3<S>::Zero();  ///< tau [N*m] about the stated reference point

  [[nodiscard]] Vector6<S> vector() const noexcept {
    Vector6<S> x;
    x << force, torque;
    return x;
  }
  [[nodiscard]] static WrenchT from_vector(const Vector6<S>& x) noexcept {
    return {x.template head<3>(), x.template tail<3>()};
  }
  [[nodiscard]] bool is_finite() const noexcept { return force.allFinite() && torque.allFinite(); }
  /// Power [W] of this wrench on a twist expressed in the same frame about the same point.
  [[nodiscard]] S power(const TwistT<S>& V) const noexcept { return force.dot(V.linear) + torque.dot(V.angular); }
};

using Twist = TwistT<double>;
using Wrench = WrenchT<double>;

}  // namespace robossis
