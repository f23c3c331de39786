// Fixed-rate runner smoke test (loose bounds: the machine is shared; speed is checked by benchmarks).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "support/loop_fixture.hpp"
#include "robossis/loop/latency_histogram.hpp"
#include "robossis/session/loop_runner.hpp"
#include "support/random.hpp"

namespace {

using namespace robossis;

TEST(LoopRunner, KeepsItsRateAndPublishesSnapshots) {
  TeleopMapper m(0.05, 0.5, 0.5);
  robossis::test::LoopSetup L(robossis::test::push_script(0.03), m);
  LoopRunner runner(*L.loop, 1000.0);
  HapticSnapshot s;
  EXPECT_FALSE(runner.latest(s));
  runner.start();
  // Every observation is either the snapshot seen last (the loop has not ticked since the last poll: same
  // tick, same times) or a later one: tick, loop time and device time all strictly larger. Never backwards.
  std::uint64_t last = 0;
  double last_time = -1.0, last_device_time = -1.0;
  int observed = 0, advanced = 0, backwards = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(600);
  while (std::chrono::steady_clock::now() < until) {  // a frontend polling at ~200 Hz
    if (runner.latest(s)) {
      ++observed;
      if (s.tick == last) {
        EXPECT_EQ(s.time, last_time) << "tick " << s.tick;
        EXPECT_EQ(s.reading.time, last_device_time) << "tick " << s.tick;
      } else {
        const bool forward = s.tick > last && s.time > last_time && s.reading.time > last_device_time;
        EXPECT_TRUE(forward) << "tick " << last << " -> " << s.tick << ", time " << last_time << " -> " << s.time
                             << ", device time " << last_device_time << " -> " << s.reading.time;
        backwards += !forward;
        advanced += forward;
      }
      // The loop time is the sum of the runner's fixed periods.
      EXPECT_NEAR(s.time, 1e-3 * static_cast<double>(s.tick), 1e-9) << "tick " << s.tick;
      last = s.tick;
      last_time = s.time;
      last_device_time = s.reading.time;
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
  EXPECT_EQ(backwards, 0);
  EXPECT_GT(advanced, 50) << "of " << observed << " observations";
  EXPECT_GT(last, 0u);
  EXPECT_LE(last, st.ticks);
  EXPECT_THROW(LoopRunner(*L.loop, 5000.0), InvalidArgument);
}

TEST(LatencyHistogram, QuantilesCountMeanAndMaxAgainstASortedCopy) {
  // Bins of 1 us up to 1 ms. The q-quantile is the upper edge of the bin holding the ceil(q n)-th smallest
  // sample (capped at the max), so the reference is a sort of the samples themselves.
  const double w = 1e-6;
  LatencyHistogram h(w, 1e-3);
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.quantile(0.5), 0.0);
  EXPECT_EQ(h.mean(), 0.0);
  EXPECT_EQ(h.bin_width(), w);
  robossis::test::Rng rng(77);
  std::vector<double> x;
  for (int k = 0; k < 5000; ++k) x.push_back(robossis::test::uniform(rng, 0.0, 8e-4) * (k % 10 == 0 ? 0.1 : 1.0));
  for (double v : x) h.add(v);
  h.add(-1e-6);         // ignored
  h.add(std::nan(""));  // ignored
  EXPECT_EQ(h.count(), x.size());
  std::vector<double> sorted = x;
  std::sort(sorted.begin(), sorted.end());
  double sum = 0.0;
  for (double v : x) sum += v;
  EXPECT_NEAR(h.mean(), sum / static_cast<double>(x.size()), 1e-15);
  EXPECT_EQ(h.max(), sorted.back());
  for (double q : {0.0, 0.01, 0.1, 0.5, 0.9, 0.99, 0.999, 1.0}) {
    const std::size_t rank =
        std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(x.size()))));
    const double v = sorted[rank - 1];
    const double edge = std::min((std::floor(v / w) + 1.0) * w, sorted.back());
    EXPECT_NEAR(h.quantile(q), edge, 1e-15) << "q = " << q;
    EXPECT_GE(h.quantile(q), v) << "q = " << q;  // an upper bound of the true quantile
    EXPECT_LE(h.quantile(q), v + w) << "q = " << q;
  }
  // Beyond the range: the overflow bin, still the true max.
  h.add(0.25);
  EXPECT_EQ(h.max(), 0.25);
  EXPECT_EQ(h.quantile(1.0), 0.25);
  EXPECT_EQ(h.count(), x.size() + 1);
  h.clear();
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.max(), 0.0);
  EXPECT_EQ(h.quantile(0.99), 0.0);
  // Three hand values in 10 us bins: 3 us, 15 us, 27 us -> median bin [10, 20) us, upper edge 20 us.
  LatencyHistogram g(1e-5, 1e-4);
  for (double v : {3e-6, 15e-6, 27e-6}) g.add(v);
  EXPECT_NEAR(g.quantile(0.5), 2e-5, 1e-18);
  EXPECT_NEAR(g.quantile(0.1), 1e-5, 1e-18);
  EXPECT_EQ(g.quantile(1.0), 27e-6);  // capped at the max, not the bin edge 30 us
  EXPECT_NEAR(g.mean(), 15e-6, 1e-18);
  EXPECT_THROW(LatencyHistogram(0.0, 1e-3), InvalidArgument);
  EXPECT_THROW(LatencyHistogram(1e-3, 1e-3), InvalidArgument);
  EXPECT_THROW(LatencyHistogram(std::nan(""), 1e-3), InvalidArgument);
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
