// sigma.7 kinematics benchmarks: delta FK, IK, Jacobian and wrist FK on pre-built input pools of
// seeded workspace samples (no PauseTiming; results kept with DoNotOptimize). Target: each <= 150 ns.
#include <vector>

#include <benchmark/benchmark.h>

#include "robossis/sigma7.hpp"
#include "support/random.hpp"

namespace {

constexpr std::size_t kPool = 1024;  // power of two: index with a mask

struct Pools {
  robossis::Sigma7Model model;
  std::vector<robossis::Vector3d> positions;  // device frame, inside a 70 mm ball
  std::vector<robossis::Vector3d> delta_angles;
  std::vector<robossis::Vector3d> wrist_angles;
  Pools() {
    robossis::test::Rng rng(42);
    while (positions.size() < kPool) {
      const robossis::Vector3d p = robossis::test::uniform_vector(rng, -0.07, 0.07);
      if (p.norm() > 0.07) continue;
      positions.push_back(p);
      delta_angles.push_back(model.delta_ik(p).angles);
      wrist_angles.push_back(robossis::Vector3d(robossis::test::uniform(rng, -2.0, 2.0),
                                                robossis::test::uniform(rng, -1.2, 1.2),
                                                robossis::test::uniform(rng, -1.7, 1.7)));
    }
  }
};

const Pools& pools() {
  static const Pools p;
  return p;
}

void BM_DeltaFK(benchmark::State& st) {
  const Pools& P = pools();
  std::size_t i = 0;
  for (auto _ : st) {
    const auto r = P.model.delta_fk(P.delta_angles[i++ & (kPool - 1)]);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_DeltaFK);

void BM_DeltaIK(benchmark::State& st) {
  const Pools& P = pools();
  std::size_t i = 0;
  for (auto _ : st) {
    const auto r = P.model.delta_ik(P.positions[i++ & (kPool - 1)]);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_DeltaIK);

// From joint angles alone (includes the FK needed for the forearm vectors), as model.delta_jacobian(q).
void BM_DeltaJacobian(benchmark::State& st) {
  const Pools& P = pools();
  std::size_t i = 0;
  for (auto _ : st) {
    const robossis::Matrix3d J = P.model.delta_jacobian(P.delta_angles[i++ & (kPool - 1)]);
    benchmark::DoNotOptimize(J);
  }
}
BENCHMARK(BM_DeltaJacobian);

void BM_WristFK(benchmark::State& st) {
  const Pools& P = pools();
  std::size_t i = 0;
  for (auto _ : st) {
    const robossis::Matrix3d R = P.model.wrist_fk(P.wrist_angles[i++ & (kPool - 1)]);
    benchmark::DoNotOptimize(R);
  }
}
BENCHMARK(BM_WristFK);

}  // namespace

BENCHMARK_MAIN();
