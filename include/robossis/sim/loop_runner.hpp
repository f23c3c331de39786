/// @file
/// Fixed-rate runner: HapticLoop::tick on its own thread (1 kHz default, up to 4 kHz), absolute deadlines
/// (sleep_until the next period; a late tick is an overrun and the schedule skips the missed periods
/// instead of bursting), statistics (achieved rate, tick latency p50/p99/max, overruns), and the latest
/// snapshot for any number of reader threads through a seqlock: the writer never waits, a reader retries
/// while a copy was torn. The seqlock stores the snapshot's bytes in relaxed atomic words, so there is no
/// data race; HapticSnapshot holds only fixed-size values, so its bytes are a complete copy.
#pragma once

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <thread>
#include <type_traits>

#include "robossis/core/check.hpp"
#include "robossis/sim/haptic_loop.hpp"
#include "robossis/sim/latency_histogram.hpp"

namespace robossis {

/// Single-writer, multi-reader latest-value cell. publish() never blocks; read() returns false only when
/// nothing was published yet.
template <class T>
class SeqlockCell {
 public:
  void publish(const T& value) noexcept {
    std::uint64_t words[kWords] = {};
    std::memcpy(words, static_cast<const void*>(&value), sizeof(T));
    const std::uint64_t s = seq_.load(std::memory_order_relaxed);
    seq_.store(s + 1, std::memory_order_relaxed);  // odd: writing
    std::atomic_thread_fence(std::memory_order_release);
    for (std::size_t i = 0; i < kWords; ++i) data_[i].store(words[i], std::memory_order_relaxed);
    seq_.store(s + 2, std::memory_order_release);
  }
  bool read(T& out) const noexcept {
    std::uint64_t words[kWords];
    for (;;) {
      const std::uint64_t s0 = seq_.load(std::memory_order_acquire);
      if (s0 == 0) return false;
      if (s0 & 1u) {
        std::this_thread::yield();
        continue;
      }
      for (std::size_t i = 0; i < kWords; ++i) words[i] = data_[i].load(std::memory_order_relaxed);
      std::atomic_thread_fence(std::memory_order_acquire);
      if (seq_.load(std::memory_order_relaxed) == s0) break;
    }
    std::memcpy(static_cast<void*>(&out), words, sizeof(T));
    return true;
  }
  [[nodiscard]] std::uint64_t version() const noexcept { return seq_.load(std::memory_order_acquire) / 2; }

 private:
  static constexpr std::size_t kWords = (sizeof(T) + 7) / 8;
  std::atomic<std::uint64_t> seq_{0};
  std::atomic<std::uint64_t> data_[kWords] = {};
};

struct RunnerStatistics {
  std::uint64_t ticks = 0;
  double elapsed = 0.0;         ///< [s] wall time since start
  double achieved_rate = 0.0;   ///< [Hz] ticks / elapsed
  double latency_p50 = 0.0, latency_p99 = 0.0, latency_max = 0.0, latency_mean = 0.0;  ///< tick() duration [s]
  std::uint64_t overruns = 0;   ///< ticks that ended after the next deadline
  double period = 0.0;          ///< [s] nominal
};

class LoopRunner {
 public:
  /// The loop must be started (HapticLoop::start) and outlive the runner. rate in (0, 4000] Hz.
  explicit LoopRunner(HapticLoop& loop, double rate_hz = 1000.0) : loop_(loop), hist_(25e-9, 5e-3) {
    ROBOSSIS_THROW_UNLESS(std::isfinite(rate_hz) && rate_hz > 0 && rate_hz <= 4000.0,
                          "rate = " << rate_hz << " Hz; expected in (0, 4000]");
    period_ = 1.0 / rate_hz;
    auto cell = std::make_unique<SeqlockCell<HapticSnapshot>>();
    cell_ = std::move(cell);
  }
  LoopRunner(const LoopRunner&) = delete;
  LoopRunner& operator=(const LoopRunner&) = delete;
  ~LoopRunner() { stop(); }

  /// Start the thread (no-op if running). Throws InvalidArgument if the loop was not started.
  void start() {
    if (thread_.joinable()) return;
    ROBOSSIS_THROW_UNLESS(loop_.started(), "LoopRunner::start: HapticLoop::start() was not called");
    running_.store(true);
    hist_.clear();
    overruns_.store(0);
    ticks_.store(0);
    start_time_ = Clock::now();
    thread_ = std::thread([this] { run(); });
  }
  /// Stop and join (no-op if not running).
  void stop() {
    running_.store(false);
    if (thread_.joinable()) thread_.join();
    stop_time_ = Clock::now();
  }
  [[nodiscard]] bool running() const noexcept { return running_.load(); }

  /// Latest snapshot, from any thread, without blocking the loop. False before the first tick.
  bool latest(HapticSnapshot& out) const noexcept { return cell_->read(out); }

  [[nodiscard]] RunnerStatistics statistics() const {
    RunnerStatistics s;
    s.ticks = ticks_.load();
    const auto end = thread_.joinable() ? Clock::now() : stop_time_;
    s.elapsed = std::chrono::duration<double>(end - start_time_).count();
    s.achieved_rate = s.elapsed > 0 ? static_cast<double>(s.ticks) / s.elapsed : 0.0;
    s.latency_p50 = hist_.quantile(0.5);
    s.latency_p99 = hist_.quantile(0.99);
    s.latency_max = hist_.max();
    s.latency_mean = hist_.mean();
    s.overruns = overruns_.load();
    s.period = period_;
    return s;
  }
  [[nodiscard]] double period() const noexcept { return period_; }

 private:
  using Clock = std::chrono::steady_clock;
  void run() {
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_));
    auto deadline = Clock::now() + period;
    while (running_.load(std::memory_order_relaxed)) {
      const auto t0 = Clock::now();
      const HapticSnapshot& s = loop_.tick(period_);
      const auto t1 = Clock::now();
      hist_.add(std::chrono::duration<double>(t1 - t0).count());
      cell_->publish(s);
      ticks_.fetch_add(1, std::memory_order_relaxed);
      const auto now = Clock::now();
      if (now > deadline) {
        overruns_.fetch_add(1, std::memory_order_relaxed);
        const auto missed = (now - deadline) / period;  // skip the missed periods
        deadline += period * (missed + 1);
      }
      std::this_thread::sleep_until(deadline);
      deadline += period;
    }
  }

  HapticLoop& loop_;
  LatencyHistogram hist_;
  double period_ = 1e-3;
  std::unique_ptr<SeqlockCell<HapticSnapshot>> cell_;
  std::atomic<bool> running_{false};
  std::atomic<std::uint64_t> overruns_{0}, ticks_{0};
  Clock::time_point start_time_{}, stop_time_{};
  std::thread thread_;
};

}  // namespace robossis
