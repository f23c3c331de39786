/// @file
/// A device that spoils what it reports (capabilities, a NaN clock, a sequence going backwards, slow reads),
/// and a loop rig in front of it: the hardening tests of the loop and of its runner feed bad input through
/// the same device.
#pragma once

#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <thread>
#include <utility>
#include <vector>

#include "support/loop_fixture.hpp"

namespace robossis::test {

/// A device in front of a SimulatedSigma7 that can spoil what it reports: its capabilities, the sample
/// time (NaN), the sequence number (going backwards) and the time a read takes. Records every command.
class TamperedDevice final : public HapticDevice {
 public:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  explicit TamperedDevice(HapticDevice& inner) : caps(inner.capabilities()), inner_(inner) { written.reserve(1 << 14); }

  DeviceCapabilities caps;
  bool nan_time = false;
  bool rewind = false;  ///< each read reports a sequence number 1 below the previous one
  std::chrono::milliseconds read_delay{0};
  double last_good_time = kNaN;     ///< time of the last reading passed through unspoiled
  std::uint64_t last_sequence = 0;  ///< sequence number of the last reading reported
  std::vector<DeviceCommand> written;

  [[nodiscard]] DeviceCapabilities capabilities() const override { return caps; }
  DeviceResult open() override { return inner_.open(); }
  void close() override { inner_.close(); }
  DeviceResult enable_forces(bool on) override { return inner_.enable_forces(on); }
  DeviceResult read(DeviceReading& out) noexcept override {
    if (read_delay.count() > 0) std::this_thread::sleep_for(read_delay);
    const DeviceResult r = inner_.read(out);
    if (rewind) {
      out.sequence = last_sequence - 1;
    } else if (!nan_time) {
      last_good_time = out.time;
    }
    if (nan_time) out.time = kNaN;
    last_sequence = out.sequence;
    return r;
  }
  DeviceResult write(const DeviceCommand& c) noexcept override {
    if (written.size() < written.capacity()) written.push_back(c);
    return inner_.write(c);
  }
  [[nodiscard]] DeviceState state() const noexcept override { return inner_.state(); }
  [[nodiscard]] FaultReason fault_reason() const noexcept override { return inner_.fault_reason(); }

 private:
  HapticDevice& inner_;
};

/// A hand that holds still at the device origin.
inline std::shared_ptr<const DeviceScript> still_hand() { return std::make_shared<LineScript>(Pose{}, Pose{}, 1.0); }

/// The default scene and sigma.7 model, a simulated device behind a TamperedDevice, and a started loop.
struct Rig {
  Scene scene = default_scene();
  Sigma7Model sigma7{};
  SimulatedSigma7 sim;
  TamperedDevice dev;
  HapticLoop loop;
  explicit Rig(std::shared_ptr<const DeviceScript> script, HapticLoopConfig config = {}, SimulatedSigma7Options o = {})
      : sim(sigma7, std::move(script), o), dev(sim), loop(scene, dev, TeleopMapper(0.05, 0.5, 0.5), config) {
    loop.start();
  }
};

}  // namespace robossis::test
