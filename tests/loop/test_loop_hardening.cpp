/// The haptic loop and its drives on bad input: device capabilities that would make NaN forces, readings
/// with a NaN clock or a sequence number that goes backwards, a dt beyond kMaxTickDt, joints driven toward
/// (or past) their limits, and tick latencies beyond the histogram's range.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/loop_fixture.hpp"
#include "robossis/loop/joint_drive.hpp"
#include "robossis/loop/latency_histogram.hpp"
#include "support/tampered_device.hpp"

namespace {

using namespace robossis;
using robossis::test::push_script;
using robossis::test::Rig;
using robossis::test::still_hand;
using robossis::test::TamperedDevice;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// True when every joint of q (d1, theta1, ...) is within the model's ranges.
bool within_limits(const RobossisModel& m, const Vector6d& q) {
  for (std::size_t i = 0; i < 3; ++i) {
    const Leg& l = m.legs[i];
    if (!(q[2 * i] >= l.length.lower && q[2 * i] <= l.length.upper)) return false;
    if (!(q[2 * i + 1] >= l.active.lower && q[2 * i + 1] <= l.active.upper)) return false;
  }
  return true;
}

// ---------------------------------------------------------------- 2. capabilities

TEST(LoopHardening, CapabilitiesThatWouldGiveNanForcesAreRefused) {
  const Sigma7Model s7{};
  for (const double bad : {-1.0, kNaN, kInf}) {
    for (const char* field : {"max_force", "max_torque"}) {
      SCOPED_TRACE(std::string(field) + " = " + std::to_string(bad));
      DeviceCapabilities c;
      (std::string(field) == "max_force" ? c.max_force : c.max_torque) = bad;
      try {
        c.validate("caps");
        ADD_FAILURE() << "no InvalidArgument";
      } catch (const InvalidArgument& e) {
        EXPECT_NE(std::string(e.what()).find(std::string("caps: ") + field + " = "), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("expected a finite value >= 0"), std::string::npos) << e.what();
      }
      SimulatedSigma7Options o;
      o.capabilities = c;
      EXPECT_THROW(SimulatedSigma7(s7, still_hand(), o), InvalidArgument);
      // A device that reports such capabilities cannot drive a loop.
      SimulatedSigma7 sim(s7, still_hand());
      TamperedDevice dev(sim);
      dev.caps = c;
      const Scene scene = default_scene();
      try {
        HapticLoop loop(scene, dev, TeleopMapper(0.05, 0.5));
        ADD_FAILURE() << "HapticLoop accepted " << field << " = " << bad;
      } catch (const InvalidArgument& e) {
        EXPECT_NE(std::string(e.what()).find(std::string("HapticLoop: device capabilities: ") + field),
                  std::string::npos)
            << e.what();
      }
    }
  }
  DeviceCapabilities zero;  // a device that renders nothing is valid
  zero.max_force = zero.max_torque = zero.max_gripper_force = 0.0;
  EXPECT_NO_THROW(zero.validate());
}

// ---------------------------------------------------------------- 3. reading time and sequence

TEST(LoopHardening, ANanDeviceClockIsADeviceFaultAndNoCommandExpiresAtNan) {
  Rig r(push_script(0.03));
  for (int k = 0; k < 300; ++k) ASSERT_EQ(r.loop.tick(1e-3).status, LoopStatus::kOk);
  const double T = r.dev.last_good_time;
  ASSERT_TRUE(std::isfinite(T));
  r.dev.nan_time = true;
  const std::size_t first_bad = r.dev.written.size();
  const HapticSnapshot& s = r.loop.tick(1e-3);
  EXPECT_EQ(s.status, LoopStatus::kFaultLatched);  // a device fault latches in the tick that sees it
  EXPECT_EQ(s.counters.device_errors, 1u);
  EXPECT_TRUE(s.fault_latched);
  EXPECT_EQ(s.latched_fault, LoopFault::kDeviceFault);
  EXPECT_EQ(s.latched_device_reason, FaultReason::kNonFiniteData);
  EXPECT_EQ(s.command.force_D, Vector3d::Zero());
  EXPECT_EQ(s.command.expiry, T);  // the last finite device time: expires at once
  for (int k = 0; k < 20; ++k) EXPECT_EQ(r.loop.tick(1e-3).status, LoopStatus::kFaultLatched);
  ASSERT_GT(r.dev.written.size(), first_bad + 20);
  for (std::size_t k = first_bad; k < r.dev.written.size(); ++k) {
    EXPECT_TRUE(std::isfinite(r.dev.written[k].expiry)) << "command " << k;
    EXPECT_EQ(r.dev.written[k].force_D, Vector3d::Zero()) << "command " << k;
  }
  // reenable() names the clock while it is still NaN, and recovers once it is back.
  try {
    r.loop.reenable();
    ADD_FAILURE() << "reenable accepted a NaN device time";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("time = nan s; expected a finite device clock"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(r.loop.fault_latched());
  r.dev.nan_time = false;
  r.loop.reenable();
  EXPECT_EQ(r.loop.tick(1e-3).status, LoopStatus::kOk);
  EXPECT_GT(r.loop.snapshot().command.expiry, T);
}

TEST(LoopHardening, ANanClockWithoutLatchingRecoversWhenTheClockReturns) {
  HapticLoopConfig c;
  c.latch_device_faults = false;
  Rig r(still_hand(), c);
  for (int k = 0; k < 10; ++k) ASSERT_EQ(r.loop.tick(1e-3).status, LoopStatus::kOk);
  r.dev.nan_time = true;
  for (int k = 0; k < 5; ++k) {
    const HapticSnapshot& s = r.loop.tick(1e-3);
    EXPECT_EQ(s.status, LoopStatus::kDeviceError);
    EXPECT_FALSE(s.fault_latched);
    EXPECT_EQ(s.command.expiry, r.dev.last_good_time);
  }
  EXPECT_EQ(r.loop.snapshot().counters.device_errors, 5u);
  r.dev.nan_time = false;
  EXPECT_EQ(r.loop.tick(1e-3).status, LoopStatus::kOk);
}

TEST(LoopHardening, ASequenceGoingBackwardsIsStaleThenLatches) {
  Rig r(push_script(0.03));
  for (int k = 0; k < 200; ++k) ASSERT_EQ(r.loop.tick(1e-3).status, LoopStatus::kOk);
  const Vector6d q_target = r.loop.snapshot().q_target;
  r.dev.rewind = true;
  // Every sample is older than the last: stale (zero force, target held) until stale_timeout (20 ms), then
  // the stale fault latches.
  int stale = 0, latched = 0;
  for (int k = 0; k < 40; ++k) {
    const HapticSnapshot& s = r.loop.tick(1e-3);
    stale += s.status == LoopStatus::kStaleData;
    latched += s.status == LoopStatus::kFaultLatched;
    EXPECT_EQ(s.command.force_D, Vector3d::Zero()) << "tick " << k;
    EXPECT_EQ(s.q_target, q_target) << "tick " << k;
  }
  EXPECT_EQ(stale, 20);
  EXPECT_EQ(latched, 20);
  EXPECT_EQ(r.loop.latched_fault(), LoopFault::kStale);
  try {
    r.loop.reenable();
    ADD_FAILURE() << "reenable accepted an older sample";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("still stale (sequence " + std::to_string(r.dev.last_sequence)),
              std::string::npos)
        << e.what();
  }
  r.dev.rewind = false;  // the simulator's own counter is far ahead of the rewound numbers again
  r.loop.reenable();
  EXPECT_EQ(r.loop.tick(1e-3).status, LoopStatus::kOk);
}

// ---------------------------------------------------------------- 4. dt and joint limits

TEST(LoopHardening, ADtBeyondTheMaximumChangesNothing) {
  Rig r(push_script(0.03));
  for (int k = 0; k < 100; ++k) ASSERT_EQ(r.loop.tick(1e-3).status, LoopStatus::kOk);
  const HapticSnapshot before = r.loop.snapshot();
  for (const double dt : {std::nextafter(kMaxTickDt, 1.0), 5.0, 10.0, 100.0, 1e308, kInf, kNaN, 0.0, -1e-3}) {
    SCOPED_TRACE("dt = " + std::to_string(dt));
    const HapticSnapshot& s = r.loop.tick(dt);
    EXPECT_EQ(s.status, LoopStatus::kInvalidDt);
    EXPECT_EQ(s.tick, before.tick);
    EXPECT_EQ(s.time, before.time);
    EXPECT_EQ(s.q, before.q);
    EXPECT_EQ(s.qd, before.qd);
    EXPECT_EQ(s.X_FM.position, before.X_FM.position);
    EXPECT_EQ(s.counters.ticks, before.counters.ticks);
    EXPECT_EQ(s.command.force_D, Vector3d::Zero());
    EXPECT_TRUE(std::isfinite(s.command.expiry));
  }
  // The largest accepted dt is accepted, and the loop carries on; reenable() has nothing to repair.
  EXPECT_EQ(r.loop.tick(kMaxTickDt).status, LoopStatus::kOk);
  EXPECT_EQ(r.loop.tick(1e-3).status, LoopStatus::kOk);
  EXPECT_NO_THROW(r.loop.reenable());
  const HapticSnapshot& s = r.loop.tick(1e-3);
  EXPECT_EQ(s.status, LoopStatus::kOk);
  EXPECT_EQ(s.fk_status, FkStatus::kConverged);
  EXPECT_TRUE(within_limits(r.scene.robot, s.q));
}

TEST(LoopHardening, JointsStayWithinTheirLimitsAtTheLargestDt) {
  // Device and loop both at 10 Hz with a wide, fast hand motion: every tick is kMaxTickDt long.
  SimulatedSigma7Options o;
  o.sample_period = kMaxTickDt;
  Vector6d amp, freq;
  amp << 0.06, 0.06, 0.06, 0.5, 0.5, 0.5;
  freq << 0.7, 0.9, 1.1, 0.8, 1.0, 1.2;
  Rig r(std::make_shared<SineScript>(Pose{}, amp, freq, Vector6d::Zero(), 60.0), {}, o);
  for (int k = 0; k < 300; ++k) {
    const HapticSnapshot& s = r.loop.tick(kMaxTickDt);
    ASSERT_TRUE(within_limits(r.scene.robot, s.q)) << "tick " << k << " q = " << s.q.transpose();
    ASSERT_TRUE(s.q.allFinite() && s.X_FM.position.allFinite());
  }
}

TEST(JointDriveHardening, LargeStepsStayStableAndTooLargeOnesAreRefused) {
  const RobossisModel m = make_robossis_model<double>();
  const JointDriveParameters p = JointDriveParameters::for_model(m);
  JointDrive d(p);
  // The documented bound: kMaxSubsteps substeps with omega_n h = 0.25, omega_n of the stiffer drive.
  const double omega =
      std::max(std::sqrt(p.linear.stiffness / p.linear.inertia), std::sqrt(p.rotary.stiffness / p.rotary.inertia));
  EXPECT_DOUBLE_EQ(d.max_step(), JointDrive::kMaxSubsteps * 0.25 / omega);
  Vector6d q0, qt;
  q0 << 0.2, -0.3, 0.2, -0.3, 0.2, -0.3;
  qt << 0.3, 0.5, 0.31, 0.55, 0.29, 0.45;
  for (const double dt : {5.0, 10.0}) {
    d.reset(q0);
    d.step(q0, 1e-3);  // previous target = q0: no feed-forward surprise in the long step
    ASSERT_TRUE(d.step(qt, dt));
    // After 5 s or more the damped drive sits at its equilibrium, not blown up: with the feed-forward
    // target velocity v = (qt - q0) / dt held over the step, k (qt - q) + b v = 0, q = qt + (b / k) v.
    for (int i = 0; i < 6; ++i) {
      const ActuatorDrive& a = i % 2 == 0 ? p.linear : p.rotary;
      const double expected = qt[i] + a.damping / a.stiffness * (qt[i] - q0[i]) / dt;
      EXPECT_NEAR(d.state().q[i], expected, 1e-9) << "dt " << dt << " joint " << i;
      EXPECT_NEAR(d.state().qd[i], 0.0, 1e-9) << "dt " << dt << " joint " << i;
    }
  }
  const JointDriveState before = d.state();
  for (const double dt : {100.0, 1e308, kInf}) {
    EXPECT_FALSE(d.step(q0, dt)) << dt;
    EXPECT_EQ(d.state().q, before.q);
    EXPECT_EQ(d.state().qd, before.qd);
  }
}

TEST(JointDriveHardening, ALoopRefusesDrivesTooStiffForItsLargestDt) {
  // omega_n = sqrt(k / m) beyond kMaxSubsteps * 0.25 / kMaxTickDt = 163840 rad/s: a 0.1 s tick could not be
  // integrated stably, so the loop would silently not move.
  const Scene scene = default_scene();
  SimulatedSigma7 sim(Sigma7Model{}, still_hand());
  HapticLoopConfig c;
  c.drive.rotary.stiffness = 3e10 * c.drive.rotary.inertia;
  try {
    HapticLoop loop(scene, sim, TeleopMapper(0.05, 0.5), c);
    ADD_FAILURE() << "accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("expected at least kMaxTickDt = 0.1 s"), std::string::npos) << e.what();
  }
  c.drive.rotary.stiffness = 2e10 * c.drive.rotary.inertia;  // omega_n = 141421 rad/s: accepted
  EXPECT_NO_THROW(HapticLoop(scene, sim, TeleopMapper(0.05, 0.5), c));
}

TEST(JointDriveHardening, JointLimitsAreHardStops) {
  Vector6d lower, upper;
  lower << 0.18, -0.61, 0.18, -0.61, 0.18, -0.61;
  upper << 0.33, 0.61, 0.33, 0.61, 0.33, 0.61;
  Vector6d q0 = (lower + upper) / 2;
  Vector6d beyond = q0;
  beyond[0] = 0.5;   // d1 past its upper limit
  beyond[3] = -1.0;  // theta2 past its lower limit
  for (const DriveMode mode : {DriveMode::kDynamic, DriveMode::kIdeal}) {
    JointDriveParameters p;
    p.mode = mode;
    JointDrive d(p);
    d.set_limits(lower, upper);
    d.reset(q0);
    for (int k = 0; k < 500; ++k) {
      d.step(beyond, 1e-3);
      ASSERT_TRUE((d.state().q.array() >= lower.array()).all() && (d.state().q.array() <= upper.array()).all())
          << "step " << k << ": " << d.state().q.transpose();
    }
    EXPECT_EQ(d.state().q[0], upper[0]);
    EXPECT_EQ(d.state().q[3], lower[3]);
    EXPECT_EQ(d.state().qd[0], 0.0);
    EXPECT_EQ(d.state().limited, (1u << 0) | (1u << 3));
    for (int i : {1, 2, 4, 5}) EXPECT_NEAR(d.state().q[i], q0[i], 1e-12);
    d.step(q0, 1e-3);  // back inside: the stop releases
    if (mode == DriveMode::kIdeal) {
      EXPECT_EQ(d.state().limited, 0u);
    }
  }
  JointDrive d;
  Vector6d bad = upper;
  bad[4] = -1.0;  // upper < lower
  EXPECT_THROW(d.set_limits(lower, bad), InvalidArgument);
}

// ---------------------------------------------------------------- 5. latencies beyond the histogram

TEST(LatencyHistogramHardening, QuantilesBeyondTheRangeReportTheTrueMaximum) {
  LatencyHistogram h(25e-9, 5e-3);
  EXPECT_DOUBLE_EQ(h.range(), 5e-3);
  for (int k = 0; k < 100; ++k) h.add(0.05);
  EXPECT_EQ(h.overflow(), 100u);
  EXPECT_EQ(h.quantile(0.5), 0.05);
  EXPECT_EQ(h.quantile(0.99), 0.05);
  // Mixed: brute-force quantiles of the sorted sample (rank ceil(q n)); in range the reported value is the
  // upper edge of the bin, so it lies within one bin above the true one.
  LatencyHistogram g(25e-9, 5e-3);
  std::vector<double> v;
  for (int k = 0; k < 97; ++k) v.push_back(1e-6 + 1e-8 * k);
  v.push_back(0.02);
  v.push_back(0.03);
  v.push_back(0.07);
  for (double x : v) g.add(x);
  std::sort(v.begin(), v.end());
  const auto brute = [&](double q) {
    return v[static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1];
  };
  EXPECT_EQ(g.overflow(), 3u);
  EXPECT_GE(g.quantile(0.5), brute(0.5));
  EXPECT_LE(g.quantile(0.5), brute(0.5) + g.bin_width());
  EXPECT_EQ(brute(0.98), 0.02);
  EXPECT_EQ(g.quantile(0.98), 0.07);  // beyond the range: the bin's upper edge is the true maximum
  EXPECT_EQ(g.quantile(1.0), 0.07);
  EXPECT_EQ(g.max(), 0.07);
}

}  // namespace
