/// The runner on bad input: a rate below 1 / kMaxTickDt, a second runner or a tick while a runner runs, a
/// stop during a long period, and tick latencies beyond the histogram's range.
#include <chrono>
#include <cstdint>
#include <limits>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "robossis/session/loop_runner.hpp"
#include "support/tampered_device.hpp"

namespace {

using namespace robossis;
using robossis::test::Rig;
using robossis::test::still_hand;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(LoopRunnerHardening, RatesBelowTheLoopsLargestDtAreRefused) {
  Rig r(still_hand());
  for (const double rate : {1e-9, 9.99, 0.0, kNaN, 4001.0}) {
    try {
      LoopRunner runner(r.loop, rate);
      ADD_FAILURE() << "rate " << rate << " accepted";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("expected in [10, 4000]"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(LoopRunner(r.loop, 1.0 / kMaxTickDt));
}

TEST(LoopRunnerHardening, OneRunnerAtATimeAndNoTickBesideIt) {
  Rig r(still_hand());
  LoopRunner a(r.loop, 1000.0), b(r.loop, 1000.0);
  a.start();
  EXPECT_TRUE(r.loop.runner_active());
  EXPECT_THROW(b.start(), InvalidArgument);
  EXPECT_FALSE(b.running());
  const HapticSnapshot& refused = r.loop.tick(1e-3);
  EXPECT_EQ(refused.status, LoopStatus::kRunnerActive);
  EXPECT_EQ(refused.tick, 0u);  // not the loop's snapshot
  EXPECT_THROW(r.loop.start(), InvalidArgument);
  EXPECT_THROW(r.loop.reenable(), InvalidArgument);
  EXPECT_THROW((void)r.loop.set_motion_scale(0.4), InvalidArgument);
  HapticSnapshot s;
  while (!a.latest(s)) std::this_thread::yield();
  a.stop();
  EXPECT_FALSE(r.loop.runner_active());
  const std::uint64_t ticks = a.statistics().ticks;
  EXPECT_GT(ticks, 0u);
  // After the stop the loop is the caller's again, and another runner may take it.
  const HapticSnapshot& own = r.loop.tick(1e-3);
  EXPECT_EQ(own.status, LoopStatus::kOk);
  EXPECT_EQ(own.counters.ticks, ticks + 1);
  EXPECT_NO_THROW(r.loop.reenable());
  b.start();
  EXPECT_TRUE(b.running());
  b.stop();
  EXPECT_FALSE(r.loop.runner_active());
}

TEST(LoopRunnerHardening, StopDoesNotWaitForTheNextPeriod) {
  // At the slowest rate the period is 100 ms. A stop right after the first tick that slept out its period
  // would take ~100 ms; waking the runner takes microseconds. The bound (half a period) only tells the two
  // apart; it is no speed measurement.
  Rig r(still_hand());
  LoopRunner runner(r.loop, 1.0 / kMaxTickDt);
  runner.start();
  HapticSnapshot s;
  while (!runner.latest(s)) std::this_thread::yield();
  const auto t0 = std::chrono::steady_clock::now();
  runner.stop();
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(took, 0.5 * runner.period());
  EXPECT_EQ(runner.statistics().ticks, 1u);
}

TEST(LoopRunnerHardening, StatisticsOfSlowTicksAreNotCappedAtTheRange) {
  Rig r(still_hand());
  r.dev.read_delay = std::chrono::milliseconds(20);  // every tick takes >= 20 ms, beyond the 5 ms range
  LoopRunner runner(r.loop, 1.0 / kMaxTickDt);
  runner.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(350));
  runner.stop();
  const RunnerStatistics st = runner.statistics();
  ASSERT_GE(st.ticks, 2u);
  EXPECT_EQ(st.latency_range, 5e-3);
  EXPECT_EQ(st.latency_overflows, st.ticks);
  EXPECT_GE(st.latency_p50, 0.02);
  EXPECT_GE(st.latency_p99, 0.02);
  EXPECT_EQ(st.latency_p99, st.latency_max);
  EXPECT_GE(st.latency_mean, 0.02);
}

}  // namespace
