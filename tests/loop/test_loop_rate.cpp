/// kDefaultLoopRateHz: the one default rate of the stability guard, the loop's stability settings, the
/// rendered-impedance check and the runner.
#include <gtest/gtest.h>

#include "robossis/device/sigma7_capabilities.hpp"
#include "robossis/loop/haptic_loop_config.hpp"
#include "robossis/loop/loop_rate.hpp"
#include "robossis/loop/rendered_impedance.hpp"
#include "robossis/loop/stability_guard.hpp"
#include "robossis/scene/scene.hpp"
#include "robossis/session/loop_runner.hpp"

namespace {

using namespace robossis;

TEST(LoopRate, OneDefaultRateForTheGuardTheLoopAndTheImpedanceCheck) {
  EXPECT_EQ(kDefaultLoopRateHz, 1000.0);  // the paper's haptic rate
  EXPECT_EQ(StabilityGuardInput{}.rate_hz, kDefaultLoopRateHz);
  EXPECT_EQ(HapticLoopConfig{}.stability.rate_hz, kDefaultLoopRateHz);
  const HapticLoopConfig c;
  const TeleopMapper m(0.05, 0.5, 0.5);
  const DeviceCapabilities caps = sigma7_capabilities();
  const RenderedImpedance by_default = rendered_impedance(c, m, caps);
  const RenderedImpedance at_default = rendered_impedance(c, m, caps, kDefaultLoopRateHz);
  EXPECT_EQ(by_default.stiffness_limit, at_default.stiffness_limit);
  EXPECT_NE(by_default.stiffness_limit, rendered_impedance(c, m, caps, 2.0 * kDefaultLoopRateHz).stiffness_limit);

  const Scene scene = default_scene();
  NullDevice device;
  HapticLoop loop(scene, device, m);
  loop.start();
  EXPECT_EQ(LoopRunner(loop).period(), 1.0 / kDefaultLoopRateHz);
}

}  // namespace
