// The browser's hand setpoint, handed from the network thread to the haptic loop's thread without a lock:
// the network thread is the single writer, the device script (loop thread) and the state streamer read.
// Each setpoint carries the wall time it arrived; once it is older than the timeout the hand counts as
// released (it lets go of the handle: the robot holds through the clutch and no force reaches the hand).
#pragma once

#include <chrono>
#include <cstdint>

#include "robossis/core/pose.hpp"
#include "robossis/session/loop_runner.hpp"

namespace robossis::viewer {

/// Seconds on the steady clock: the mailbox's default time source.
inline double steady_seconds() noexcept {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Where the browser wants the handle, in the device frame {D}.
struct Setpoint {
  Vector3d position_D = Vector3d::Zero();      ///< [m]
  Matrix3d rotation_D = Matrix3d::Identity();  ///< handle axes in {D}
  double gripper = 0.0;                        ///< [rad]
  bool clutch = false;                         ///< the browser holds the clutch button
  bool released = false;                       ///< the controller let go (closed, handed over)
  double received = 0.0;                       ///< [s] time source's clock when it arrived
  std::uint64_t sequence = 0;                  ///< the browser's message counter
};

class SetpointMailbox {
 public:
  using TimeSource = double (*)() noexcept;
  static constexpr double kDefaultTimeout = 0.25;  ///< [s] 15 browser frames at 60 Hz

  explicit SetpointMailbox(double timeout = kDefaultTimeout, TimeSource now = &steady_seconds) noexcept
      : timeout_(timeout), now_(now) {}

  /// Network thread only (single writer). Stamps the setpoint with the current time.
  void post(Setpoint s) noexcept {
    s.received = now_();
    cell_.publish(s);
  }
  /// Any thread. False before the first post.
  bool latest(Setpoint& out) const noexcept { return cell_.read(out); }
  /// True when there is no setpoint, the last one says released, or it is older than the timeout.
  [[nodiscard]] bool released(const Setpoint& s, bool have) const noexcept {
    return !have || s.released || !(now_() - s.received <= timeout_);
  }
  [[nodiscard]] bool released() const noexcept {
    Setpoint s;
    const bool have = latest(s);
    return released(s, have);
  }
  [[nodiscard]] double timeout() const noexcept { return timeout_; }
  [[nodiscard]] double now() const noexcept { return now_(); }

 private:
  double timeout_;
  TimeSource now_;
  SeqlockCell<Setpoint> cell_;
};

}  // namespace robossis::viewer
