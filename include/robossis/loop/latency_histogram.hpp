/// @file
/// Fixed-bin latency histogram (allocated once; add() is noexcept, heap-free and safe to call from one
/// thread while others read percentiles). Bins of `bin_width` seconds up to `range`; larger values go to
/// an overflow bin (counted by overflow(); a quantile that falls there is reported as max(), the upper
/// edge of that bin, never as the range) and still count in max() and mean().
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "robossis/core/check.hpp"

namespace robossis {

/// Default bin width [s]: 25 ns resolves a 1 us tick to 4 %.
inline constexpr double kLatencyBinWidth = 25e-9;  // structure: not-a-tolerance (a resolution)
/// Default range [s]: five periods at 1 kHz; longer latencies are counted as overflows.
inline constexpr double kLatencyRange = 5e-3;  // structure: not-a-tolerance (a range)

class LatencyHistogram {
 public:
  explicit LatencyHistogram(double bin_width = kLatencyBinWidth, double range = kLatencyRange) : width_(bin_width) {
    ROBOSSIS_THROW_UNLESS(std::isfinite(bin_width) && bin_width > 0, "bin_width = " << bin_width << " s; expected > 0");
    ROBOSSIS_THROW_UNLESS(std::isfinite(range) && range > bin_width, "range = " << range << " s; expected > bin_width");
    n_ = static_cast<std::size_t>(std::ceil(range / bin_width)) + 1;  // last = overflow
    range_ = static_cast<double>(n_ - 1) * width_;
    bins_ = std::make_unique<std::atomic<std::uint64_t>[]>(n_);
    clear();
  }
  void clear() noexcept {
    for (std::size_t i = 0; i < n_; ++i) bins_[i].store(0, std::memory_order_relaxed);
    count_.store(0, std::memory_order_relaxed);
    max_.store(0.0, std::memory_order_relaxed);
    sum_.store(0.0, std::memory_order_relaxed);
  }
  /// Record one latency [s] (negative or non-finite values are ignored). Single writer.
  void add(double seconds) noexcept {
    if (!(seconds >= 0.0) || !std::isfinite(seconds)) return;
    const double b = seconds / width_;
    const std::size_t i = b >= static_cast<double>(n_ - 1) ? n_ - 1 : static_cast<std::size_t>(b);
    bins_[i].fetch_add(1, std::memory_order_relaxed);
    count_.store(count_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    sum_.store(sum_.load(std::memory_order_relaxed) + seconds, std::memory_order_relaxed);
    if (seconds > max_.load(std::memory_order_relaxed)) max_.store(seconds, std::memory_order_relaxed);
  }
  [[nodiscard]] std::uint64_t count() const noexcept { return count_.load(std::memory_order_relaxed); }
  [[nodiscard]] double max() const noexcept { return max_.load(std::memory_order_relaxed); }
  [[nodiscard]] double mean() const noexcept {
    const std::uint64_t c = count();
    return c ? sum_.load(std::memory_order_relaxed) / static_cast<double>(c) : 0.0;
  }
  /// Values recorded at or beyond range() (the overflow bin).
  [[nodiscard]] std::uint64_t overflow() const noexcept { return bins_[n_ - 1].load(std::memory_order_relaxed); }
  /// q-quantile (q in [0, 1]) as the upper edge of its bin [s] (capped at max()); max() when it falls in the
  /// overflow bin; 0 when empty.
  [[nodiscard]] double quantile(double q) const noexcept {
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < n_; ++i) total += bins_[i].load(std::memory_order_relaxed);
    if (total == 0) return 0.0;
    q = std::clamp(q, 0.0, 1.0);
    const std::uint64_t rank =
        std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(total))));
    std::uint64_t acc = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      acc += bins_[i].load(std::memory_order_relaxed);
      // The overflow bin has no upper edge: the largest sample is the only bound it has.
      if (acc >= rank) return i + 1 == n_ ? max() : std::min(static_cast<double>(i + 1) * width_, max());
    }
    return max();
  }
  [[nodiscard]] double bin_width() const noexcept { return width_; }
  /// [s] where the bins end: the requested range rounded up to a whole bin.
  [[nodiscard]] double range() const noexcept { return range_; }

 private:
  double width_;
  double range_ = 0.0;
  std::size_t n_ = 0;
  std::unique_ptr<std::atomic<std::uint64_t>[]> bins_;
  std::atomic<std::uint64_t> count_{0};
  std::atomic<double> max_{0.0}, sum_{0.0};
};

}  // namespace robossis
