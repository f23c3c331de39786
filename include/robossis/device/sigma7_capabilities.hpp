/// @file
/// The Force Dimension sigma.7's rendering limits as CHAI3D 3.3.0 configures the device ([CHAI3D] in
/// docs/references.md, docs/sigma7_kinematics.md §1): conservative continuous values below the published
/// peak figures of [Tobergte2011] (20 N, about 0.4 N m, 8 N grasp). rated_rate_hz = 4 kHz, the sigma.7's top
/// update rate ([FDSigma7Datasheet]), is this library's reading of the rate the stiffness and damping limits
/// hold at (docs/references.md quotes CHAI3D's limits at 1 kHz; the two are not yet reconciled).
#pragma once

#include "robossis/core/handedness.hpp"
#include "robossis/device/haptic_device.hpp"

namespace robossis {

/// The sigma.7 (right hand): 12 N, 0.2 N m, 8 N grasp; 4000 N/m and 1 N m/rad stiffness, 30 N s/m and
/// 0.07 N m s/rad damping at 4 kHz; workspace radius 0.075 m; active wrist and gripper; one button.
/// The simulated sigma.7, the Force Dimension driver before open(), the C API's default capabilities and
/// the stability guard's default device use it. Python: `sigma7_capabilities()`.
[[nodiscard]] inline DeviceCapabilities sigma7_capabilities() {
  DeviceCapabilities c;
  c.name = "sigma.7";
  c.max_force = 12.0;
  c.max_torque = 0.2;
  c.max_gripper_force = 8.0;
  c.max_linear_stiffness = 4000.0;
  c.max_angular_stiffness = 1.0;
  c.max_linear_damping = 30.0;
  c.max_angular_damping = 0.07;
  c.rated_rate_hz = 4000.0;
  c.workspace_radius = 0.075;
  c.handedness = Handedness::kRight;
  c.has_wrist = c.has_active_wrist = c.has_gripper = c.has_active_gripper = true;
  c.button_count = 1;
  return c;
}

}  // namespace robossis
