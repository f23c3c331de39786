// The bundled thigh muscle set's wrench on the distal fragment, as the haptic loop evaluates it once per
// tick: every unit's path length and rate, its rigid-tendon state and its path wrench.
#include <benchmark/benchmark.h>

#include <vector>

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

}  // namespace

BENCHMARK_MAIN();
