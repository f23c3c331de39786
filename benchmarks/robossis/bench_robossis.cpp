/// Robossis kinematics timings: IK, batch IK (per pose), warm-started FK, Jacobian.
/// Targets on the CI machine: IK <= 200 ns, FK warm start <= 1 us (a 4 kHz haptic tick is 250 us).
#include <vector>

#include <benchmark/benchmark.h>

#include "robossis/robot/load_robossis.hpp"
#include "robossis/robot.hpp"
#include "support/random.hpp"

namespace {

using namespace robossis;

constexpr std::size_t kPool = 1024;  // pre-built poses, cycled (power of two)

struct Pool {
  RobossisModel model = load_robossis();
  std::vector<Pose> poses;
  std::vector<IkResult> iks;
  std::vector<Eigen::Vector3d> seeds;
  Pool() {
    robossis::test::Rng rng(1234);
    while (poses.size() < kPool) {
      const Eigen::Vector3d dp(robossis::test::uniform(rng, -0.12, 0.12), robossis::test::uniform(rng, -0.12, 0.12),
                               robossis::test::uniform(rng, -0.06, 0.06));
      const Pose X{model.home_position + dp, so3_exp(robossis::test::uniform_vector(rng, -0.45, 0.45))};
      const IkResult r = ik(model, X);
      if (!r.ok()) continue;
      poses.push_back(X);
      iks.push_back(r);
      // Warm start: the previous tick's passive angles, i.e. the true ones perturbed by ~0.01 rad.
      seeds.push_back(r.passive_angles + robossis::test::uniform_vector(rng, -0.01, 0.01));
    }
  }
};

const Pool& pool() {
  static const Pool p;
  return p;
}

void BM_RobossisIK(benchmark::State& state) {
  const Pool& p = pool();
  IkResult r;
  std::size_t k = 0;
  for (auto _ : state) {
    const Pose& X = p.poses[k++ & (kPool - 1)];
    ik(p.model, X.position, X.rotation, r);
    benchmark::DoNotOptimize(r);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_RobossisIK);

void BM_RobossisIKBatch(benchmark::State& state) {
  const Pool& p = pool();
  const Eigen::Index n = static_cast<Eigen::Index>(kPool);
  MatrixX3Rd P(n, 3), L(n, 3), A(n, 3), Ps(n, 3);
  MatrixX9R<double> R(n, 9);
  VectorXb ok(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    P.row(k) = p.poses[static_cast<std::size_t>(k)].position.transpose();
    for (int a = 0; a < 9; ++a) R(k, a) = p.poses[static_cast<std::size_t>(k)].rotation(a / 3, a % 3);
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(ik_batch(p.model, P, R, ok, L, A, Ps));
    benchmark::DoNotOptimize(L.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * n);
}
BENCHMARK(BM_RobossisIKBatch);

void BM_RobossisFKWarm(benchmark::State& state) {
  const Pool& p = pool();
  FkResult f;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & (kPool - 1);
    fk(p.model, p.iks[i].lengths, p.iks[i].angles, p.seeds[i], f);
    benchmark::DoNotOptimize(f);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_RobossisFKWarm);

void BM_RobossisJacobian(benchmark::State& state) {
  // From the pose: IK plus the 6x6 Jacobian (what a haptic tick needs).
  const Pool& p = pool();
  IkResult r;
  std::size_t k = 0;
  for (auto _ : state) {
    const Pose& X = p.poses[k++ & (kPool - 1)];
    ik(p.model, X.position, X.rotation, r);
    Matrix6d J = jacobian(r);
    benchmark::DoNotOptimize(J);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_RobossisJacobian);

void BM_RobossisJacobianFromIk(benchmark::State& state) {
  // The Jacobian alone, from an existing IK result.
  const Pool& p = pool();
  std::size_t k = 0;
  for (auto _ : state) {
    Matrix6d J = jacobian(p.iks[k++ & (kPool - 1)]);
    benchmark::DoNotOptimize(J);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_RobossisJacobianFromIk);

void BM_RobossisConditioning(benchmark::State& state) {
  const Pool& p = pool();
  std::size_t k = 0;
  for (auto _ : state) {
    const Conditioning c = conditioning(p.model, p.iks[k++ & (kPool - 1)]);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_RobossisConditioning);

}  // namespace

BENCHMARK_MAIN();
