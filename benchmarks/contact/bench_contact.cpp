// Contact benchmarks. Every SAT and FCL benchmark runs over the same pool of pre-built overlapping pairs
// (the SHALLOW family: just past first contact, the regime of a contact solver), so the ratios printed by
// scripts/bench compare like with like:
//   BM_FclCollideBox / BM_SatContact >= 20, BM_SatOverlap <= BM_FclObbOverlap,
//   BM_BoneModelForce below one BM_FclCollideBox.
#include <vector>

#include <benchmark/benchmark.h>
#include <fcl/narrowphase/collision.h>

#include "robossis/contact/detail/sat_test_hooks.hpp"
#include "robossis/contact/penalty_force.hpp"
#include "robossis/contact/sat.hpp"
#include "robossis/contact/sat_batch.hpp"
#include "support/box_families.hpp"

namespace {
using robossis::test::BoxPair;
using robossis::test::Family;

constexpr std::size_t kPool = 4096;  // power of two: index with a mask

const std::vector<BoxPair>& pool(Family family) {
  static const std::vector<BoxPair> shallow = robossis::test::make_pairs(Family::kShallow, kPool, 7);
  static const std::vector<BoxPair> mixed = robossis::test::make_pairs(Family::kMixed, kPool, 8);
  return family == Family::kShallow ? shallow : mixed;
}

/// Depth + normal (+ axis and flag), the quantities fcl::collide is compared on.
void BM_SatContact(benchmark::State& state) {
  const auto& pairs = pool(Family::kShallow);
  std::size_t k = 0;
  for (auto _ : state) {
    const BoxPair& p = pairs[k++ & (kPool - 1)];
    robossis::Contact c = robossis::sat_contact(p.a, p.b, robossis::SatOutput::kDepthNormal);
    benchmark::DoNotOptimize(c);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SatContact);

/// The same call on each implementation (same bits; see sat.hpp): what the run-time AVX2 choice buys.
void BM_SatContactPath(benchmark::State& state) {
  const auto path = static_cast<robossis::detail::SatPath>(state.range(0));
  if (!robossis::detail::sat_path_available(path)) {
    state.SkipWithError("path not available on this CPU");
    return;
  }
  const auto& pairs = pool(Family::kShallow);
  std::size_t k = 0;
  for (auto _ : state) {
    const BoxPair& p = pairs[k++ & (kPool - 1)];
    robossis::Contact c = robossis::detail::sat_contact_on(path, p.a, p.b, robossis::SatOutput::kDepthNormal);
    benchmark::DoNotOptimize(c);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(path == robossis::detail::SatPath::kScalar ? "scalar"
                 : path == robossis::detail::SatPath::kSse2 ? "sse2"
                 : path == robossis::detail::SatPath::kAvx2 ? "avx2"
                                                            : "avx512");
}
BENCHMARK(BM_SatContactPath)->DenseRange(0, 3);

/// The default call: depth, normal and the contact point estimate (used for torques).
void BM_SatContactWithPoint(benchmark::State& state) {
  const auto& pairs = pool(Family::kShallow);
  std::size_t k = 0;
  for (auto _ : state) {
    const BoxPair& p = pairs[k++ & (kPool - 1)];
    robossis::Contact c = robossis::sat_contact(p.a, p.b);
    benchmark::DoNotOptimize(c);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SatContactWithPoint);

void BM_SatOverlap(benchmark::State& state) {
  const auto& pairs = pool(Family::kShallow);
  std::size_t k = 0;
  for (auto _ : state) {
    const BoxPair& p = pairs[k++ & (kPool - 1)];
    bool hit = robossis::sat_overlap(p.a, p.b);
    benchmark::DoNotOptimize(hit);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SatOverlap);

/// sat_contact_batch over the whole pool. One iteration is the pool; items are pairs, so
/// 1 / items_per_second is the time per pair (benchmarks/report.py compares it with BM_FclCollideBox).
/// Argument: 0 = depth + normal (as BM_SatContact), 1 = with the contact point.
void BM_SatContactBatch(benchmark::State& state) {
  const auto output = state.range(0) == 0 ? robossis::SatOutput::kDepthNormal : robossis::SatOutput::kWithPoint;
  const auto& pairs = pool(Family::kShallow);
  std::vector<robossis::Obb> a, b;
  for (const auto& p : pairs) {
    a.push_back(p.a);
    b.push_back(p.b);
  }
  std::vector<robossis::Contact> out(kPool);
  for (auto _ : state) {
    robossis::sat_contact_batch(a.data(), b.data(), kPool, out.data(), output);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kPool);
  state.SetLabel(output == robossis::SatOutput::kDepthNormal ? "depth+normal" : "with point");
}
BENCHMARK(BM_SatContactBatch)->Arg(0)->Arg(1);

/// FCL's objects for the same pool, built once.
struct FclPool {
  std::vector<fcl::Boxd> a, b;
  std::vector<fcl::Transform3d> ta, tb;
  std::vector<fcl::OBBd> oa, ob;
  explicit FclPool(const std::vector<BoxPair>& pairs) {
    for (const auto& p : pairs) {
      a.emplace_back(2.0 * p.a.half_extents);
      b.emplace_back(2.0 * p.b.half_extents);
      for (const auto* box : {&p.a, &p.b}) {
        fcl::Transform3d X = fcl::Transform3d::Identity();
        X.linear() = box->rotation;
        X.translation() = box->center;
        (box == &p.a ? ta : tb).push_back(X);
        fcl::OBBd o;
        o.axis = box->rotation;
        o.To = box->center;
        o.extent = box->half_extents;
        (box == &p.a ? oa : ob).push_back(o);
      }
    }
  }
};

void BM_FclCollideBox(benchmark::State& state) {
  const FclPool fp(pool(Family::kShallow));
  const fcl::CollisionRequestd request(1, true);
  fcl::CollisionResultd result;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & (kPool - 1);
    result.clear();
    fcl::collide(&fp.a[i], fp.ta[i], &fp.b[i], fp.tb[i], request, result);
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FclCollideBox);

void BM_FclObbOverlap(benchmark::State& state) {
  const FclPool fp(pool(Family::kShallow));
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & (kPool - 1);
    bool hit = fp.oa[i].overlap(fp.ob[i]);
    benchmark::DoNotOptimize(hit);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FclObbOverlap);

// Separated-heavy traffic (MIXED: about 20% overlapping), where the early exits matter.
void BM_SatOverlapMixed(benchmark::State& state) {
  const auto& pairs = pool(Family::kMixed);
  std::size_t k = 0;
  for (auto _ : state) {
    const BoxPair& p = pairs[k++ & (kPool - 1)];
    bool hit = robossis::sat_overlap(p.a, p.b);
    benchmark::DoNotOptimize(hit);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SatOverlapMixed);

/// sat_contact on the same separated-heavy traffic: the separating axis and gap instead of the contact.
void BM_SatContactMixed(benchmark::State& state) {
  const auto& pairs = pool(Family::kMixed);
  std::size_t k = 0;
  for (auto _ : state) {
    const BoxPair& p = pairs[k++ & (kPool - 1)];
    robossis::Contact c = robossis::sat_contact(p.a, p.b, robossis::SatOutput::kDepthNormal);
    benchmark::DoNotOptimize(c);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SatContactMixed);

void BM_FclObbOverlapMixed(benchmark::State& state) {
  const FclPool fp(pool(Family::kMixed));
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & (kPool - 1);
    bool hit = fp.oa[i].overlap(fp.ob[i]);
    benchmark::DoNotOptimize(hit);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FclObbOverlapMixed);

/// All 2 x 2 pairs of the default bone model plus the wrench of eq. 6-7, the fragments in contact
/// (poses pushed 0.5-4 mm into the fracture with small lateral offsets and tilts).
void BM_BoneModelForce(benchmark::State& state) {
  const robossis::BoneModel model = robossis::BoneModel::default_femur();
  const robossis::PenaltyParameters params;
  robossis::BoneContactData data(model);
  robossis::test::Rng rng(9);
  std::vector<robossis::Pose> poses;
  for (std::size_t k = 0; k < kPool; ++k) {
    robossis::Pose X{Eigen::Vector3d(0, 0, 0.250 - 0.005 - robossis::test::uniform(rng, 0.0005, 0.004)),
                     Eigen::AngleAxisd(robossis::test::uniform(rng, -0.05, 0.05), robossis::test::unit_vector(rng))
                         .toRotationMatrix()};
    X.position.head<2>() +=
        Eigen::Vector2d(robossis::test::uniform(rng, -0.005, 0.005), robossis::test::uniform(rng, -0.005, 0.005));
    poses.push_back(X);
  }
  const robossis::Twist V{Eigen::Vector3d(0, 0, -0.01), Eigen::Vector3d::Zero()};
  std::size_t k = 0, in_contact = 0;
  for (auto _ : state) {
    robossis::compute_bone_contact(model, params, poses[k++ & (kPool - 1)], V, data);
    in_contact += data.contact_count > 0;
    benchmark::DoNotOptimize(data.wrench_F);
  }
  state.counters["contact_fraction"] = static_cast<double>(in_contact) / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BoneModelForce);
}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("sat_simd_path", robossis::sat_simd_path());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
