// Haptic loop benchmarks. Target: BM_HapticTick (full tick, default model from the bundled URDF,
// in contact, simulated sigma.7 with its hand model) <= 2 us median, i.e. 0.2 % of a 1 ms period.
// BM_HapticTickLoopOnly replaces the simulated device by a playback of one in-contact reading (the loop's
// own cost: mapper, IK, drives, FK, contact, saturation). BM_HapticTickLatency times 1e6 single ticks and
// reports p50/p99/max as counters (us).
#include <chrono>
#include <memory>

#include <benchmark/benchmark.h>

#include "robossis/device/simulated_sigma7.hpp"
#include "robossis/scene/load_robossis_scene.hpp"
#include "robossis/sigma7/load_sigma7.hpp"
#include "robossis/loop/haptic_loop.hpp"
#include "robossis/loop/latency_histogram.hpp"

namespace {

using namespace robossis;

// Playback device: the same reading every time, a fresh sequence number and 1 ms clock step.
class PlaybackDevice final : public HapticDevice {
 public:
  explicit PlaybackDevice(const DeviceReading& r) : r_(r) {}
  [[nodiscard]] DeviceCapabilities capabilities() const override { return {}; }
  DeviceResult open() override { return DeviceResult::kOk; }
  void close() override {}
  DeviceResult enable_forces(bool) override { return DeviceResult::kOk; }
  DeviceResult read(DeviceReading& out) noexcept override {
    ++r_.sequence;
    r_.time += 1e-3;
    out = r_;
    return DeviceResult::kOk;
  }
  DeviceResult write(const DeviceCommand& c) noexcept override {
    last_ = c;
    return DeviceResult::kOk;
  }
  [[nodiscard]] DeviceState state() const noexcept override { return DeviceState::kEnabled; }
  [[nodiscard]] FaultReason fault_reason() const noexcept override { return FaultReason::kNone; }

 private:
  DeviceReading r_;
  DeviceCommand last_{};
};

struct Session {
  Scene scene = load_robossis_scene();
  const RobossisModel& robot = scene.robot;
  Sigma7Model sigma7 = load_sigma7();
  std::unique_ptr<SimulatedSigma7> device;
  std::unique_ptr<HapticLoop> loop;
  Session() {
    // Push 20 mm of hand motion down the femur axis (scale 0.5): 5 mm gap, then into contact, then hold.
    auto push = std::make_shared<LineScript>(Pose{}, Pose{Vector3d(0.0, 0.0, -0.02), Matrix3d::Identity()}, 0.5);
    device = std::make_unique<SimulatedSigma7>(sigma7, push);
    TeleopMapper mapper(0.05, 0.5, 0.5);
    mapper.set_workspace_guard(robot, WorkspaceGuardMode::kBoundary);
    HapticLoopConfig config;
    config.drive = JointDriveParameters::for_model(robot);
    loop = std::make_unique<HapticLoop>(scene, *device, mapper, config);
    loop->start();
    for (int k = 0; k < 3000; ++k) loop->tick(1e-3);
  }
};

void BM_HapticTick(benchmark::State& state) {
  Session s;
  if (s.loop->snapshot().contact_count == 0) state.SkipWithError("not in contact");
  for (auto _ : state) {
    const HapticSnapshot& snap = s.loop->tick(1e-3);
    benchmark::DoNotOptimize(&snap);
  }
  state.counters["contacts"] = s.loop->snapshot().contact_count;
  state.counters["force_N"] = s.loop->snapshot().command.force_D.norm();
}
BENCHMARK(BM_HapticTick)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_HapticTickLoopOnly(benchmark::State& state) {
  Session s;
  PlaybackDevice dev(s.loop->snapshot().reading);
  TeleopMapper mapper(0.05, 0.5, 0.5);
  mapper.set_workspace_guard(s.robot, WorkspaceGuardMode::kBoundary);
  HapticLoopConfig config;
  config.start_pose_is_home = false;
  config.start_pose = s.loop->snapshot().X_FM_command;
  HapticLoop loop(s.scene, dev, mapper, config);
  loop.start();
  for (int k = 0; k < 100; ++k) loop.tick(1e-3);
  if (loop.snapshot().contact_count == 0) state.SkipWithError("not in contact");
  for (auto _ : state) {
    const HapticSnapshot& snap = loop.tick(1e-3);
    benchmark::DoNotOptimize(&snap);
  }
}
BENCHMARK(BM_HapticTickLoopOnly)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_HapticTickLatency(benchmark::State& state) {
  Session s;
  LatencyHistogram h(10e-9, 2e-3);
  const int n = 1000000;
  using Clock = std::chrono::steady_clock;
  for (auto _ : state) {
    for (int k = 0; k < n; ++k) {
      const auto t0 = Clock::now();
      const HapticSnapshot& snap = s.loop->tick(1e-3);
      const auto t1 = Clock::now();
      benchmark::DoNotOptimize(&snap);
      h.add(std::chrono::duration<double>(t1 - t0).count());
    }
  }
  state.counters["ticks"] = static_cast<double>(h.count());
  state.counters["p50_us"] = 1e6 * h.quantile(0.5);
  state.counters["p99_us"] = 1e6 * h.quantile(0.99);
  state.counters["max_us"] = 1e6 * h.max();
  state.counters["in_contact"] = s.loop->snapshot().contact_count > 0 ? 1 : 0;
}
BENCHMARK(BM_HapticTickLatency)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
