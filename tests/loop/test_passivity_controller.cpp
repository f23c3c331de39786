// Hannaford-Ryu passivity observer/controller: an active sequence is made passive, a passive one untouched.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "robossis/loop/passivity_controller.hpp"

namespace {

using namespace robossis;

TEST(PassivityController, PassiveDamperUntouched) {
  PassivityController pc;
  const double B = 5.0, dt = 1e-3;
  double e = 0;
  for (int n = 0; n < 1000; ++n) {
    const Vector3d v(0.1 * std::sin(0.01 * n), 0.05, 0.0);
    const PassivityOutput o = pc.step(-B * v, v, dt);
    e += dt * B * v.squaredNorm();
    EXPECT_EQ(o.status, PassivityStatus::kPassive);
    EXPECT_EQ((o.force + B * v).norm(), 0.0);
  }
  EXPECT_NEAR(pc.energy(), e, 1e-12);
}

// A wall with one tick of delay: f(n) = -k x(n-1), x = A (1 - cos w t) >= 0. Over a cycle the delayed spring
// returns more energy than it takes (active); with the controller the observed energy never goes below 0.
TEST(PassivityController, DelayedWallMadePassive) {
  const double k = 2000.0, A = 0.005, w = 2 * EIGEN_PI * 5, dt = 1e-3;
  PassivityControllerParameters p;
  p.max_damping = 1e9;  // no cap: exact Hannaford-Ryu
  p.velocity_floor = 1e-9;
  PassivityController pc(p);
  double e_raw = 0, x_prev = 0, e_min = 0;
  for (int n = 1; n <= 2000; ++n) {
    const double x = A * (1 - std::cos(w * n * dt)), v = (x - x_prev) / dt;
    const Vector3d f(-k * x_prev, 0, 0), vel(v, 0, 0);
    e_raw -= dt * f.dot(vel);
    const PassivityOutput o = pc.step(f, vel, dt);
    e_min = std::min(e_min, o.energy);
    if (o.status == PassivityStatus::kDamped) {
      EXPECT_NEAR(o.energy, 0.0, 1e-15);  // exactly the negative energy was dissipated
      EXPECT_NEAR(o.force.x(), f.x() - o.alpha * v, 1e-12);
    }
    x_prev = x;
  }
  EXPECT_LT(e_raw, -1e-3);  // the raw delayed wall injected energy into the hand
  EXPECT_GE(e_min, 0.0);
  EXPECT_GT(pc.dissipated(), -e_raw * 0.99);
}

// step_delayed on a held (zero-order hold) wall: the force decided at n acts while x goes to x(n+1). Raw, the
// hand gets the closed form k/2 sum (Delta x)^2 - k x_end^2 / 2 (wall at x >= 0, f = -k x); the observer
// equals minus the energy measured at the port, and the controller brings the net energy back to at most one
// tick's excess k/2 max (Delta x)^2 (its damper is measured one tick after it acts).
TEST(PassivityController, DelayedPortObservesTheAppliedForce) {
  const double k = 2000.0, A = 0.005, w = 2 * EIGEN_PI * 5, dt = 1e-3;
  double raw = 0.0;  // energy into the hand without the controller
  for (int controlled = 0; controlled < 2; ++controlled) {
    PassivityControllerParameters p;
    p.max_damping = 1e9;
    p.velocity_floor = 1e-9;
    PassivityController pc(p);
    Vector3d applied = Vector3d::Zero();
    double x_prev = 0.0, e_hand = 0.0, sum_dx2 = 0.0, max_dx2 = 0.0, x = 0.0;
    for (int n = 1; n <= 2000; ++n) {
      x = A * (1 - std::cos(w * n * dt));
      const Vector3d dx(x - x_prev, 0, 0);
      e_hand += applied.dot(dx);  // the force held over this step, on the hand
      sum_dx2 += dx.squaredNorm();
      max_dx2 = std::max(max_dx2, dx.squaredNorm());
      const Vector3d f(-k * x, 0, 0);
      const PassivityOutput o = pc.step_delayed(applied, dx, f, dx / dt, dt);
      ASSERT_NEAR(o.energy, -e_hand, 1e-15) << n;  // observer = port energy
      applied = controlled ? o.force : f;
      x_prev = x;
    }
    if (!controlled) {
      raw = e_hand;
      EXPECT_NEAR(e_hand, 0.5 * k * sum_dx2 - 0.5 * k * x * x, 1e-12);
      EXPECT_GT(e_hand, 1e-3);
    } else {
      EXPECT_LE(e_hand, 0.5 * k * max_dx2);
      EXPECT_LE(e_hand, 1e-3 * raw);
      EXPECT_GT(pc.dissipated(), 0.99 * raw);
    }
  }
}

TEST(PassivityController, SaturationAndInvalidInput) {
  PassivityControllerParameters p;
  p.max_damping = 1.0;
  PassivityController pc(p);
  // f . v = 10 N * 1 m/s for 1 ms: E = -0.01 J; alpha needed = 0.01 / (1e-3 * 1) = 10 -> capped at 1,
  // which dissipates 1e-3 J: E = -0.009 J, force 10 - 1 = 9 N.
  const PassivityOutput o = pc.step(Vector3d(10, 0, 0), Vector3d(1, 0, 0), 1e-3);
  EXPECT_EQ(o.status, PassivityStatus::kSaturated);
  EXPECT_DOUBLE_EQ(o.alpha, 1.0);
  EXPECT_NEAR(o.energy, -0.009, 1e-15);
  EXPECT_NEAR(o.force.x(), 9.0, 1e-15);
  const PassivityOutput bad = pc.step(Vector3d(NAN, 0, 0), Vector3d::Zero(), 1e-3);
  EXPECT_EQ(bad.status, PassivityStatus::kInvalidInput);
  EXPECT_EQ(bad.force.norm(), 0.0);
}

}  // namespace
