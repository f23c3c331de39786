/// sigma7_capabilities(): the Sigma.7's rendering limits as CHAI3D configures the device (docs/references.md
/// [CHAI3D], docs/sigma7_kinematics.md §1), and the places that default to them.
#include <gtest/gtest.h>

#include "robossis/device/force_dimension.hpp"
#include "robossis/device/sigma7_capabilities.hpp"
#include "robossis/device/simulated_sigma7.hpp"
#include "robossis/loop/stability_guard.hpp"

namespace {

using namespace robossis;

void expect_same(const DeviceCapabilities& a, const DeviceCapabilities& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.max_force, b.max_force);
  EXPECT_EQ(a.max_torque, b.max_torque);
  EXPECT_EQ(a.max_gripper_force, b.max_gripper_force);
  EXPECT_EQ(a.max_linear_stiffness, b.max_linear_stiffness);
  EXPECT_EQ(a.max_angular_stiffness, b.max_angular_stiffness);
  EXPECT_EQ(a.max_linear_damping, b.max_linear_damping);
  EXPECT_EQ(a.max_angular_damping, b.max_angular_damping);
  EXPECT_EQ(a.rated_rate_hz, b.rated_rate_hz);
  EXPECT_EQ(a.workspace_radius, b.workspace_radius);
  EXPECT_EQ(a.handedness, b.handedness);
  EXPECT_EQ(a.button_count, b.button_count);
}

TEST(Sigma7Capabilities, MatchTheDocumentedFigures) {
  const DeviceCapabilities c = sigma7_capabilities();
  EXPECT_NO_THROW(c.validate());
  EXPECT_EQ(c.name, "sigma.7");
  EXPECT_EQ(c.max_force, 12.0);               // [N]
  EXPECT_EQ(c.max_torque, 0.2);               // [N m]
  EXPECT_EQ(c.max_gripper_force, 8.0);        // [N]
  EXPECT_EQ(c.max_linear_stiffness, 4000.0);  // [N/m]
  EXPECT_EQ(c.max_angular_stiffness, 1.0);    // [N m/rad]
  EXPECT_EQ(c.max_linear_damping, 30.0);      // [N s/m]
  EXPECT_EQ(c.max_angular_damping, 0.07);     // [N m s/rad]
  EXPECT_EQ(c.rated_rate_hz, 4000.0);         // [Hz]
  EXPECT_EQ(c.workspace_radius, 0.075);       // [m]
  EXPECT_EQ(c.handedness, Handedness::kRight);
  EXPECT_TRUE(c.has_wrist && c.has_active_wrist && c.has_gripper && c.has_active_gripper);
  EXPECT_EQ(c.button_count, 1);
}

TEST(Sigma7Capabilities, AreTheDefaultsOfTheSigma7DevicesAndOfTheStabilityGuard) {
  const DeviceCapabilities c = sigma7_capabilities();
  expect_same(SimulatedSigma7Options{}.capabilities, c);
  expect_same(SimulatedSigma7(Sigma7Model{}, std::make_shared<LineScript>(Pose{}, Pose{}, 1.0)).capabilities(), c);
  expect_same(StabilityGuardInput{}.capabilities, c);
  const ForceDimensionOptions fd;
  EXPECT_EQ(fd.max_force, c.max_force);
  EXPECT_EQ(fd.max_torque, c.max_torque);
  EXPECT_EQ(fd.max_gripper_force, c.max_gripper_force);
}

}  // namespace
