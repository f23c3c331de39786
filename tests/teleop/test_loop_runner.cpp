// Fixed-rate runner smoke test (loose bounds: the machine is shared; speed is checked by benchmarks).
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "loop_fixture.hpp"
#include "robossis/sim/loop_runner.hpp"

namespace {

using namespace robossis;

TEST(LoopRunner, KeepsItsRateAndPublishesSnapshots) {
  TeleopMapper m(0.05, 0.5, 0.5);
  robossis::test::LoopSetup L(robossis::test::push_script(0.03), m);
  LoopRunner runner(*L.loop, 1000.0);
  HapticSnapshot s;
  EXPECT_FALSE(runner.latest(s));
  runner.start();
  std::uint64_t last = 0;
  int monotonic = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(600);
  while (std::chrono::steady_clock::now() < until) {  // a frontend polling at ~200 Hz
    if (runner.latest(s)) {
      monotonic += s.tick >= last;
      last = s.tick;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  runner.stop();
  const RunnerStatistics st = runner.statistics();
  EXPECT_GT(st.ticks, 300u);
  EXPECT_GT(st.achieved_rate, 500.0);   // nominal 1000 Hz
  EXPECT_LT(st.achieved_rate, 1100.0);  // never faster than the period
  EXPECT_GT(st.latency_p50, 0.0);
  EXPECT_LE(st.latency_p50, st.latency_p99);
  EXPECT_LE(st.latency_p99, st.latency_max + 1e-12);
  EXPECT_GT(monotonic, 50);
  EXPECT_GT(last, 0u);
  EXPECT_THROW(LoopRunner(*L.loop, 5000.0), InvalidArgument);
}

TEST(SeqlockCell, ReadersNeverSeeTornValues) {
  struct Pair {
    std::uint64_t a = 0, b = 0;
    double c[30] = {};
  };
  SeqlockCell<Pair> cell;
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    Pair p;
    for (std::uint64_t k = 1; !stop.load(); ++k) {
      p.a = k;
      p.b = 2 * k;
      for (double& c : p.c) c = static_cast<double>(k);
      cell.publish(p);
    }
  });
  int torn = 0, reads = 0;
  Pair out;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
  while (std::chrono::steady_clock::now() < until) {
    if (!cell.read(out)) continue;
    ++reads;
    torn += out.b != 2 * out.a || out.c[29] != static_cast<double>(out.a);
  }
  stop.store(true);
  writer.join();
  EXPECT_EQ(torn, 0);
  EXPECT_GT(reads, 100);
}

}  // namespace
