/// The haptic-rate functions (IK, batch IK into preallocated outputs, FK, Jacobian, statics,
/// conditioning, assembly modes) never allocate: a counting global operator new replaces the default
/// in this executable only.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "robossis/robot/load_robossis.hpp"
#include "robossis/robot/robot.hpp"
#include "robossis_test_util.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

using namespace robossis;

TEST(RobossisNoAlloc, CounterSeesAnAllocation) {
  // The counter works: a std::vector allocates.
  const long before = g_allocations.load();
  auto* v = new std::vector<int>(100);
  EXPECT_GT(g_allocations.load(), before);
  delete v;
}

TEST(RobossisNoAlloc, HotPathDoesNotAllocate) {
  const RobossisModel m = load_robossis();  // may allocate
  robossis::test::Rng rng(40);
  const auto poses = robossis::test::reachable_poses(rng, m, 64);
  const int n = static_cast<int>(poses.size());
  MatrixX3Rd P(n, 3), L(n, 3), A(n, 3), Ps(n, 3);
  MatrixX9R<double> R(n, 9);
  VectorXb ok(n);
  for (int k = 0; k < n; ++k) {
    P.row(k) = poses[static_cast<std::size_t>(k)].position.transpose();
    for (int a = 0; a < 9; ++a) R(k, a) = poses[static_cast<std::size_t>(k)].rotation(a / 3, a % 3);
  }
  IkResult r;
  FkResult f;
  AssemblyModes modes;
  double sink = 0;

  const long before = g_allocations.load();
  for (const Pose& X : poses) {
    ik(m, X.position, X.rotation, r);
    fk(m, r.lengths, r.angles, r.passive_angles, f);
    const Matrix6d J = jacobian(r);
    const Conditioning c = conditioning(m, r);
    const EffortsResult e = efforts_from_wrench(J, Vector6d::Ones());
    sink += f.position.sum() + c.condition + e.efforts.sum() + homogeneous_jacobian(m, r).sum();
  }
  assembly_modes(m, r.lengths, r.angles, modes, &r.passive_angles);
  (void)ik_batch(m, P, R, ok, L, A, Ps);
  const long after = g_allocations.load();

  EXPECT_EQ(after - before, 0) << "allocations on the hot path";
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_GE(modes.count, 1);
  EXPECT_TRUE(ok.all());
}

}  // namespace
