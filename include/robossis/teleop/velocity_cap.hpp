/// @file
/// Second pass of a TeleopMapper step, eq. 2: the factors S_v = Max_v / |v| (1 below the cap) and S_w that
/// bring the robot's speeds to the caps, applied to the increment. The speeds are those of the scaled
/// increment over dt; paper mode reads them from the device twist when one is given (Algorithm 1 line 9).
/// Noexcept, no heap.
#pragma once

#include "robossis/core/spatial.hpp"
#include "robossis/teleop/mapper_increment.hpp"
#include "robossis/teleop/mapper_output.hpp"
#include "robossis/teleop/mapper_settings.hpp"

namespace robossis {

/// max / speed when speed exceeds max, else 1.
[[nodiscard]] inline double velocity_cap_factor(double speed, double max) noexcept {
  return speed > max ? max / speed : 1.0;
}

/// Scale `inc` to the caps over dt [s]; the factors and whether they capped go to `out`. `twist` may be null.
inline void cap_increment(const MapperSettings& settings, const Twist* twist, double dt, MapperIncrement& inc,
                          MapperOutput& out) noexcept {
  double v = inc.linear.norm() / dt, w = inc.angular.norm() / dt;
  if (settings.mode == MapperMode::kPaper && twist != nullptr) {
    v = settings.scale * twist->linear.norm();
    w = settings.rotation_scale * twist->angular.norm();
  }
  out.linear_scale = velocity_cap_factor(v, settings.max_linear_velocity);
  out.angular_scale = velocity_cap_factor(w, settings.max_angular_velocity);
  out.linear_capped = out.linear_scale < 1.0;
  out.angular_capped = out.angular_scale < 1.0;
  inc.linear *= out.linear_scale;
  inc.angular *= out.angular_scale;
}

}  // namespace robossis
