/// DeviceCapabilities{} declares nothing: it is valid, and a loop driving such a device renders zero force
/// (the output saturates to the declared 0 N), its stability guard reports the configuration refused with
/// finite numbers, and StabilityAction::kRefuse refuses to build the loop.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "robossis/device/haptic_device.hpp"
#include "robossis/device/simulated_sigma7.hpp"
#include "robossis/loop/haptic_loop.hpp"
#include "robossis/loop/rendered_impedance.hpp"
#include "robossis/loop/stability_guard.hpp"
#include "robossis/scene/scene.hpp"

namespace {

using namespace robossis;

/// A simulated Sigma.7 that reports the neutral capabilities.
class DeclaresNothing final : public HapticDevice {
 public:
  explicit DeclaresNothing(HapticDevice& inner) : inner_(inner) {}
  [[nodiscard]] DeviceCapabilities capabilities() const override { return DeviceCapabilities{}; }
  DeviceResult open() override { return inner_.open(); }
  void close() override { inner_.close(); }
  DeviceResult enable_forces(bool on) override { return inner_.enable_forces(on); }
  DeviceResult read(DeviceReading& out) noexcept override { return inner_.read(out); }
  DeviceResult write(const DeviceCommand& command) noexcept override { return inner_.write(command); }
  [[nodiscard]] DeviceState state() const noexcept override { return inner_.state(); }
  [[nodiscard]] FaultReason fault_reason() const noexcept override { return inner_.fault_reason(); }

 private:
  HapticDevice& inner_;
};

TEST(NeutralCapabilities, DeclareNothingAndAreValid) {
  const DeviceCapabilities c;
  EXPECT_NO_THROW(c.validate());
  EXPECT_EQ(c.max_force, 0.0);
  EXPECT_EQ(c.max_torque, 0.0);
  EXPECT_EQ(c.max_gripper_force, 0.0);
  EXPECT_EQ(c.max_linear_stiffness, 0.0);
  EXPECT_EQ(c.max_angular_stiffness, 0.0);
  EXPECT_EQ(c.max_linear_damping, 0.0);
  EXPECT_EQ(c.max_angular_damping, 0.0);
  EXPECT_EQ(c.workspace_radius, 0.0);
  EXPECT_FALSE(c.has_wrist || c.has_active_wrist || c.has_gripper || c.has_active_gripper);
  EXPECT_EQ(c.button_count, 0);
  EXPECT_TRUE(std::isfinite(c.rated_rate_hz) && c.rated_rate_hz > 0.0);
}

TEST(NeutralCapabilities, TheGuardAndTheImpedanceBoundsRefuseWithFiniteNumbers) {
  StabilityGuardInput in;
  in.capabilities = DeviceCapabilities{};
  for (const StabilityPolicy policy : {StabilityPolicy::kClamp, StabilityPolicy::kRefuse}) {
    in.policy = policy;
    const StabilityGuardResult r = check_stability(in);
    EXPECT_EQ(r.status, StabilityStatus::kRefused);
    EXPECT_FALSE(r.device_limits_ok);
    for (const double v :
         {r.physical_damping, r.passivity_margin, r.stiffness_limit, r.damping_limit, r.stiffness, r.damping})
      EXPECT_TRUE(std::isfinite(v)) << v;
  }
  const RenderedImpedance imp =
      rendered_impedance(HapticLoopConfig{}, TeleopMapper(0.05, 0.5, 0.5), DeviceCapabilities{});
  EXPECT_FALSE(imp.ok());
  EXPECT_EQ(imp.stiffness_limit, 0.0);
  EXPECT_EQ(imp.damping_limit, 0.0);
}

TEST(NeutralCapabilities, ALoopRendersZeroForceInContact) {
  const Scene scene = default_scene();
  TeleopMapper mapper(0.05, 0.5, 0.5);
  mapper.set_registration(
      Eigen::AngleAxisd(EIGEN_PI / 2, Vector3d::UnitX()).toRotationMatrix());  // device y -> robot z
  for (const StabilityAction action : {StabilityAction::kWarn, StabilityAction::kClamp}) {
    // The hand pushes the distal fragment 30 mm (15 mm at the robot) into the proximal one.
    SimulatedSigma7 sim(Sigma7Model{},
                        std::make_shared<LineScript>(Pose{}, Pose{Vector3d(0.0, -0.03, 0.0), Matrix3d::Identity()},
                                                     1.0));
    DeclaresNothing dev(sim);
    HapticLoopConfig config;
    config.stability.action = action;
    HapticLoop loop(scene, dev, mapper, config);
    loop.start();
    EXPECT_EQ(loop.stability().status, StabilityStatus::kRefused);
    bool touched = false;
    for (int k = 0; k < 1500; ++k) {
      const HapticSnapshot& s = loop.tick(1e-3);
      touched = touched || s.contact_count > 0;
      ASSERT_EQ(s.command.force_D, Vector3d::Zero()) << "tick " << k;
      ASSERT_EQ(s.command.torque_D, Vector3d::Zero()) << "tick " << k;
      ASSERT_TRUE(s.wrench_F.force.allFinite() && std::isfinite(s.penalty.stiffness)) << "tick " << k;
    }
    EXPECT_TRUE(touched) << "the push never reached the proximal fragment";
  }
}

TEST(NeutralCapabilities, StabilityActionRefuseRefusesTheLoop) {
  const Scene scene = default_scene();
  SimulatedSigma7 sim(Sigma7Model{}, std::make_shared<LineScript>(Pose{}, Pose{}, 1.0));
  DeclaresNothing dev(sim);
  HapticLoopConfig config;
  config.stability.action = StabilityAction::kRefuse;
  EXPECT_THROW(HapticLoop(scene, dev, TeleopMapper(0.05, 0.5, 0.5), config), InvalidArgument);
}

}  // namespace
