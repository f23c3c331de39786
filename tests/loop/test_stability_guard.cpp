// Stability guard and tunnelling check against closed-form numbers.
#include <gtest/gtest.h>

#include "robossis/loop/stability_guard.hpp"

namespace {

using namespace robossis;

StabilityGuardInput base() {
  StabilityGuardInput in;
  in.rate_hz = 1000.0;
  in.physical_damping = 2.0;  // b
  in.stiffness = 1000.0;
  in.damping = 1.0;
  in.motion_scale = 0.5;
  return in;
}

TEST(StabilityGuard, OkWhenBothBoundsHold) {
  // k_dev = 500, B = 0.5: margin = 2 - 500 * 0.001 / 2 - 0.5 = 1.25; limits 0.5 * 4000 * 1000/4000 = 500, 15.
  const StabilityGuardResult r = check_stability(base());
  EXPECT_EQ(r.status, StabilityStatus::kOk);
  EXPECT_NEAR(r.passivity_margin, 1.25, 1e-12);
  EXPECT_NEAR(r.stiffness_limit, 500.0, 1e-12);
  EXPECT_NEAR(r.damping_limit, 15.0, 1e-12);
  EXPECT_EQ(r.stiffness, 1000.0);
}

TEST(StabilityGuard, ScaleChangeClampsWithValues) {
  StabilityGuardInput in = base();
  in.motion_scale = 2.0;  // k_dev = 2000 > 500 and margin = 2 - 1 - 2 = -1
  const StabilityGuardResult r = check_stability(in);
  EXPECT_EQ(r.status, StabilityStatus::kClamped);
  EXPECT_FALSE(r.passivity_ok);
  EXPECT_NEAR(r.passivity_margin, -1.0, 1e-12);
  // B = min(2, 15, b/2 = 1) = 1; K = min(2000, 500, 0.9 * 2 (2 - 1) / 0.001 = 1800) = 500 -> k = 250, c = 0.5.
  EXPECT_NEAR(r.stiffness, 250.0, 1e-9);
  EXPECT_NEAR(r.damping, 0.5, 1e-12);
  in.policy = StabilityPolicy::kRefuse;
  EXPECT_EQ(check_stability(in).status, StabilityStatus::kRefused);
}

TEST(StabilityGuard, DelayShrinksTheBound) {
  StabilityGuardInput in = base();
  in.delay = 0.004;  // T + 2 t_d = 0.009: margin = 2 - 500 * 0.009 / 2 - 0.5 = -0.75
  const StabilityGuardResult r = check_stability(in);
  EXPECT_NEAR(r.passivity_margin, -0.75, 1e-12);
  EXPECT_EQ(r.status, StabilityStatus::kClamped);
  // B = 0.5, K = min(500, 500, 0.9 * 2 * 1.5 / 0.009 = 300) -> k = 300 / 0.5 = 600.
  EXPECT_NEAR(r.stiffness, 600.0, 1e-9);
  EXPECT_NEAR(r.damping, 1.0, 1e-12);
}

TEST(StabilityGuard, EstimatedPhysicalDampingAndBadInput) {
  StabilityGuardInput in = base();
  in.physical_damping = -1;  // b = 4000 / (2 * 4000) = 0.5
  EXPECT_NEAR(check_stability(in).physical_damping, 0.5, 1e-15);
  in.rate_hz = 0;
  EXPECT_THROW((void)check_stability(in), InvalidArgument);
}

TEST(StabilityGuard, Tunnelling) {
  const BoneModel m = BoneModel::default_femur();  // smallest half extent 0.014 m
  const TunnellingCheck t = check_tunnelling(m, 0.05, 1000.0);
  EXPECT_NEAR(t.smallest_half_extent, 0.014, 1e-15);
  EXPECT_NEAR(t.step, 5e-5, 1e-15);
  EXPECT_TRUE(t.ok);
  const TunnellingCheck bad = check_tunnelling(m, 1.0, 60.0);  // 16.7 mm per tick
  EXPECT_FALSE(bad.ok);
  EXPECT_NEAR(bad.ratio, (1.0 / 60.0) / 0.014, 1e-12);
}

}  // namespace
