// The sample gate on its own: fresh, stale and recovered samples, the stale latch, and reset().
#include <cstdint>

#include <gtest/gtest.h>

#include "robossis/loop/sample_gate.hpp"

namespace {

using namespace robossis;

/// Hands out `next` on every read.
class ScriptedDevice final : public HapticDevice {
 public:
  DeviceReading next{};
  [[nodiscard]] DeviceCapabilities capabilities() const override { return {}; }
  DeviceResult open() override { return DeviceResult::kOk; }
  void close() override {}
  DeviceResult enable_forces(bool) override { return DeviceResult::kOk; }
  DeviceResult read(DeviceReading& out) noexcept override {
    out = next;
    return DeviceResult::kOk;
  }
  DeviceResult write(const DeviceCommand&) noexcept override { return DeviceResult::kOk; }
  [[nodiscard]] DeviceState state() const noexcept override { return DeviceState::kEnabled; }
  [[nodiscard]] FaultReason fault_reason() const noexcept override { return FaultReason::kNone; }
};

DeviceReading sample(std::uint64_t sequence, double time) {
  DeviceReading r;
  r.sequence = sequence;
  r.time = time;
  r.state = DeviceState::kEnabled;
  return r;
}

TEST(SampleGate, AFreshSampleAfterAStaleOneIsARecovery) {
  ScriptedDevice dev;
  SampleGate gate(HapticLoopConfig{});
  SampleGateResult out;
  gate.reset(sample(1, 0.0), DeviceResult::kOk, out);
  dev.next = sample(2, 0.001);
  EXPECT_TRUE(gate.tick(dev, 1e-3, out).sample_accepted);
  EXPECT_FALSE(out.sample_recovered);
  EXPECT_DOUBLE_EQ(out.device_dt, 0.001);
  EXPECT_TRUE(gate.tick(dev, 1e-3, out).sample_status == LoopStatus::kStaleData);
  EXPECT_FALSE(out.sample_accepted);
  EXPECT_DOUBLE_EQ(out.stale_time, 1e-3);
  dev.next = sample(3, 0.003);
  EXPECT_TRUE(gate.tick(dev, 1e-3, out).sample_accepted);
  EXPECT_TRUE(out.sample_recovered);
  EXPECT_DOUBLE_EQ(out.device_dt, 0.002);
  EXPECT_EQ(gate.last_sequence(), 3u);
}

TEST(SampleGate, AFreezeLongerThanTheTimeoutLatchesUntilReset) {
  ScriptedDevice dev;
  HapticLoopConfig config;
  config.stale_timeout = 0.005;
  SampleGate gate(config);
  SampleGateResult out;
  gate.reset(sample(1, 0.0), DeviceResult::kOk, out);
  dev.next = sample(1, 0.0);
  int latched_at = 0;
  for (int k = 1; k <= 10 && latched_at == 0; ++k)
    if (gate.tick(dev, 1e-3, out).fault_latched_now) latched_at = k;
  EXPECT_EQ(latched_at, 6);
  EXPECT_EQ(out.latched_fault, LoopFault::kStale);
  dev.next = sample(2, 0.001);
  EXPECT_FALSE(gate.tick(dev, 1e-3, out).sample_accepted);  // latched: fresh data is not enough
  EXPECT_TRUE(gate.latched());
  EXPECT_EQ(gate.last_sequence(), 2u);  // but it is followed
  gate.reset(sample(3, 0.002), DeviceResult::kOk, out);
  EXPECT_FALSE(out.fault_latched);
  dev.next = sample(4, 0.003);
  EXPECT_TRUE(gate.tick(dev, 1e-3, out).sample_accepted);
  EXPECT_FALSE(out.sample_recovered);
}

}  // namespace
