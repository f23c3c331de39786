// Muscle loads. BM_MuscleWrench: the bundled thigh muscle set's wrench on the distal fragment, as the
// haptic loop evaluates it once per tick (every unit's path length and rate, its rigid-tendon state and its
// path wrench); target <= 1 us. BM_HapticTickMuscles: BM_HapticTick's session (bench_teleop.cpp: the same
// push into contact, the same drives) with the bundled muscles carried by the drives and 1 % of their load
// felt; target <= 3 us, reported next to BM_HapticTick by benchmarks/report.py.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "robossis/device/simulated_sigma7.hpp"
#include "robossis/loop/haptic_loop.hpp"
#include "robossis/scene/load_robossis_scene.hpp"
#include "robossis/sigma7/load_sigma7.hpp"
#include "robossis/tissue/load_muscles.hpp"

namespace {

using namespace robossis;

// The pose moves a little every iteration (a slow distraction and twist) so nothing is computed once.
void BM_MuscleWrench(benchmark::State& state) {
  const MuscleSet set = load_muscle_set(ROBOSSIS_URDF_DIR "/thigh_muscles.json");
  std::vector<MuscleTendonState> states(set.muscles.size());
  Pose X{Vector3d(0, 0, 0.25), Matrix3d::Identity()};
  const Twist V{Vector3d(0, 0, 0.01), Vector3d(0, 0, 0.05)};
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    X.position.z() = 0.24 + 0.01 * (t - static_cast<double>(static_cast<long>(t)));
    const MuscleWrenchResult r = muscle_wrench(set, X, V, nullptr, states.data());
    benchmark::DoNotOptimize(r);
  }
  state.counters["muscles"] = static_cast<double>(set.muscles.size());
}
BENCHMARK(BM_MuscleWrench);

struct MuscleSession {
  Scene scene = load_robossis_scene();
  const RobossisModel& robot = scene.robot;
  Sigma7Model sigma7 = load_sigma7();
  MuscleSet muscles = load_default_muscle_set();
  std::unique_ptr<SimulatedSigma7> device;
  std::unique_ptr<HapticLoop> loop;
  MuscleSession() {
    auto push = std::make_shared<LineScript>(Pose{}, Pose{Vector3d(0.0, 0.0, -0.02), Matrix3d::Identity()}, 0.5);
    device = std::make_unique<SimulatedSigma7>(sigma7, push);
    TeleopMapper mapper(0.05, 0.5, 0.5);
    mapper.set_workspace_guard(robot, WorkspaceGuardMode::kBoundary);
    HapticLoopConfig config;
    config.drive = JointDriveParameters::for_model(robot);
    config.tissue.feedback_gain = 0.01;
    loop = std::make_unique<HapticLoop>(scene, *device, mapper, config, &muscles);
    loop->start();
    for (int k = 0; k < 3000; ++k) loop->tick(1e-3);
  }
};

void BM_HapticTickMuscles(benchmark::State& state) {
  MuscleSession s;
  if (s.loop->snapshot().contact_count == 0) state.SkipWithError("not in contact");
  for (auto _ : state) {
    const HapticSnapshot& snap = s.loop->tick(1e-3);
    benchmark::DoNotOptimize(&snap);
  }
  state.counters["contacts"] = s.loop->snapshot().contact_count;
  state.counters["muscle_peak_N"] = s.loop->snapshot().muscle_peak_tension;
}
BENCHMARK(BM_HapticTickMuscles)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
