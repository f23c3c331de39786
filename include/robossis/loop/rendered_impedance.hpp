/// @file
/// The impedance the hand feels through the loop (RenderedImpedance, rendered_impedance()): a quick
/// configuration-time check next to the full stability guard (loop/stability_guard.hpp).
#pragma once

#include <algorithm>

#include "robossis/device/haptic_device.hpp"
#include "robossis/loop/haptic_loop_config.hpp"
#include "robossis/loop/loop_rate.hpp"
#include "robossis/teleop/mapper.hpp"

namespace robossis {

/// The impedance the hand feels from the penalty law through the motion scale and the force gain,
/// k_dev = g s k and c_dev = g s c (docs/teleoperation.md, "Rendering bounds"), against half the device's
/// limits (CHAI3D's margin) scaled to the loop rate (a stiffness limit quoted at rated_rate_hz scales with
/// the rate).
struct RenderedImpedance {
  double stiffness = 0.0, damping = 0.0;              ///< [N/m], [N*s/m] at the hand
  double stiffness_limit = 0.0, damping_limit = 0.0;  ///< 0.5 x device limits at the loop rate
  [[nodiscard]] bool ok() const noexcept { return stiffness <= stiffness_limit && damping <= damping_limit; }
};

[[nodiscard]] inline RenderedImpedance rendered_impedance(const HapticLoopConfig& c, const TeleopMapper& m,
                                                          const DeviceCapabilities& caps,
                                                          double rate_hz = kDefaultLoopRateHz) noexcept {
  RenderedImpedance r;
  r.stiffness = c.force_gain * m.scale() * c.penalty.stiffness;
  r.damping = c.force_gain * m.scale() * c.penalty.damping;
  const double f = caps.rated_rate_hz > 0 ? std::min(1.0, rate_hz / caps.rated_rate_hz) : 1.0;
  r.stiffness_limit = 0.5 * caps.max_linear_stiffness * f;
  r.damping_limit = 0.5 * caps.max_linear_damping;
  return r;
}

}  // namespace robossis
