// The browser's setpoint mailbox and the hand it drives: the hand walks to the setpoint at bounded speed,
// a setpoint older than the timeout (or a released one) makes the hand let go: the target holds, the clutch
// is held, and no force reaches the device.
#include <memory>

#include <gtest/gtest.h>

#include "hand_presence_device.hpp"
#include "robossis/device/simulated_sigma7.hpp"
#include "robossis/sigma7/load_sigma7.hpp"
#include "setpoint_mailbox.hpp"
#include "setpoint_script.hpp"

namespace robossis::viewer {
namespace {

double g_now = 100.0;
double fake_now() noexcept { return g_now; }

Setpoint at(const Vector3d& p) {
  Setpoint s;
  s.position_D = p;
  return s;
}

TEST(ViewerMailbox, ReleasedUntilFirstSetpointAndAfterTheTimeout) {
  g_now = 100.0;
  SetpointMailbox box(0.25, &fake_now);
  EXPECT_TRUE(box.released());
  Setpoint s;
  EXPECT_FALSE(box.latest(s));
  box.post(at({0.01, 0, 0}));
  ASSERT_TRUE(box.latest(s));
  EXPECT_EQ(s.received, 100.0);
  EXPECT_FALSE(box.released());
  g_now = 100.25;
  EXPECT_FALSE(box.released());  // the timeout itself is still in time
  g_now = 100.2501;
  EXPECT_TRUE(box.released());
  box.post(at({0.01, 0, 0}));
  EXPECT_FALSE(box.released());
  Setpoint r = at({0.01, 0, 0});
  r.released = true;
  box.post(r);
  EXPECT_TRUE(box.released());
}

TEST(ViewerMailbox, HandFollowsTheSetpointAtBoundedSpeedThenLetsGoAndHolds) {
  g_now = 0.0;
  SetpointMailbox box(0.25, &fake_now);
  SetpointScriptLimits limits;
  limits.max_speed = 0.1;
  const SetpointScript script(box, Pose{}, 0, limits);
  ScriptSample out;
  script.sample(0.0, out);
  EXPECT_EQ(out.buttons, 1u) << "no setpoint yet: released, clutch held";
  EXPECT_TRUE(out.X_DH.position.isZero());

  box.post(at({0.02, 0, 0}));
  script.sample(0.1, out);  // 0.1 s at 0.1 m/s: 10 mm of the 20
  EXPECT_EQ(out.buttons, 0u);
  EXPECT_NEAR(out.X_DH.position.x(), 0.01, 1e-12);
  script.sample(0.3, out);
  EXPECT_NEAR(out.X_DH.position.x(), 0.02, 1e-12);

  box.post(at({0.05, 0, 0}));
  script.sample(0.4, out);
  EXPECT_NEAR(out.X_DH.position.x(), 0.03, 1e-12);
  g_now = 0.3;  // the browser went silent for longer than the timeout
  script.sample(0.5, out);
  script.sample(0.9, out);
  EXPECT_NEAR(out.X_DH.position.x(), 0.03, 1e-12) << "released: the hand holds where it was";
  EXPECT_EQ(out.buttons, 1u) << "released: the clutch holds the robot";
  EXPECT_TRUE(script.released());
}

TEST(ViewerMailbox, ReleasedHandGetsNoForce) {
  g_now = 0.0;
  SetpointMailbox box(0.25, &fake_now);
  auto script = std::make_shared<SetpointScript>(box, Pose{}, 0);
  SimulatedSigma7 sim(load_sigma7(), script);
  HandPresenceDevice device(sim, box);
  ASSERT_EQ(device.open(), DeviceResult::kOk);
  ASSERT_EQ(device.enable_forces(true), DeviceResult::kOk);
  DeviceReading r;
  box.post(at({0.0, 0.0, 0.0}));
  ASSERT_EQ(device.read(r), DeviceResult::kOk);
  DeviceCommand c;
  c.force_D = Vector3d(1.0, 0.0, 0.0);
  c.expiry = 1.0;
  ASSERT_EQ(device.write(c), DeviceResult::kOk);
  HandOutput o;
  ASSERT_TRUE(device.last_output(o));
  EXPECT_FALSE(o.released);
  EXPECT_EQ(o.force_D.x(), 1.0);
  EXPECT_EQ(sim.last_command().force_D.x(), 1.0);

  g_now = 1.0;  // timeout
  ASSERT_EQ(device.read(r), DeviceResult::kOk);
  EXPECT_TRUE(r.button(0)) << "the clutch is held";
  ASSERT_EQ(device.write(c), DeviceResult::kOk);
  ASSERT_TRUE(device.last_output(o));
  EXPECT_TRUE(o.released);
  EXPECT_TRUE(o.force_D.isZero());
  EXPECT_TRUE(sim.last_command().force_D.isZero()) << "no force reaches the device once the hand let go";
  // The hand settles from the force of the tick before it let go (micrometres), then stays put.
  const Vector3d held = sim.hand().X_DH.position;
  auto run = [&](int ticks) {
    for (int i = 0; i < ticks; ++i) {
      (void)device.read(r);
      (void)device.write(c);
    }
  };
  run(500);
  EXPECT_LT((sim.hand().X_DH.position - held).norm(), 2e-5) << "released: no motion beyond the settling";
  const Vector3d settled = sim.hand().X_DH.position;
  run(500);
  EXPECT_LT((sim.hand().X_DH.position - settled).norm(), 1e-9) << "released: the hand holds";
}

}  // namespace
}  // namespace robossis::viewer
