// The reduction session behind the viewer: a simulated sigma.7 whose hand follows the browser's setpoint
// (mailbox -> SetpointScript), the haptic loop on the fixed-rate runner, and what the server asks of it
// (state, scene numbers, fluoroscopy shots, re-enable). The network thread calls everything here; the loop
// thread only ticks, so nothing here blocks it: the hand-over both ways is lock-free (mailbox, seqlocks).
#pragma once

#include <memory>
#include <string>

#include "protocol.hpp"
#include "setpoint_mailbox.hpp"

namespace robossis::viewer {

struct SessionOptions {
  double rate = 1000.0;                                        ///< [Hz] loop rate
  double setpoint_timeout = SetpointMailbox::kDefaultTimeout;  ///< [s]
  double motion_scale = 0.5;                                   ///< fragment motion / hand motion
  std::string device = "simulated";                            ///< "simulated" or "force-dimension"
  bool fracture = true;  ///< start malrotated and offset, as the session demo (else at home)
};

class ViewerSession {
 public:
  /// Builds and starts the session. Throws InvalidArgument (naming the value) for a bad option.
  explicit ViewerSession(const SessionOptions& options);
  ~ViewerSession();
  ViewerSession(const ViewerSession&) = delete;
  ViewerSession& operator=(const ViewerSession&) = delete;

  void post_setpoint(const SetpointMessage& m);
  /// The controller let go (closed, handed over): the hand releases at once rather than at the timeout.
  void release();
  /// Clear the fault latch (pauses the runner for the call). Returns "" or why it was refused.
  std::string reenable();
  void fill_state(StateMessage& out) const;
  void fill_welcome(WelcomeMessage& out) const;
  /// Render one image at the achieved pose (on the calling thread, not the loop's).
  ShotFrame shot(const ShotMessage& m, double& render_seconds);
  [[nodiscard]] const SetpointMailbox& mailbox() const noexcept;
  /// The last setpoint taken (a newly controlling client starts from it).
  [[nodiscard]] Vector3d setpoint_D() const;

  struct Parts;  ///< the session's objects (viewer_session.cpp)

 private:
  std::unique_ptr<Parts> parts_;
  SessionOptions options_;
  std::uint64_t shots_ = 0;
  double client_time_ = 0.0;  // [ms] of the last setpoint (network thread only)
};

}  // namespace robossis::viewer
