/// The haptic-rate functions (IK, batch IK into preallocated outputs, FK, Jacobian, statics,
/// conditioning, assembly modes) never touch the heap: this executable counts operator new and the malloc
/// family (tests/support/allocation_counter.hpp), which Eigen's dynamic matrices use.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "robossis/robot/load_robossis.hpp"
#include "robossis/robot.hpp"
#include "support/robossis_test_util.hpp"
#include "support/allocation_counter.hpp"

namespace {

using namespace robossis;

TEST(RobossisNoAlloc, CounterSeesAnAllocation) {
  // The counter works: operator new, and an Eigen dynamic vector (malloc, not operator new).
  EXPECT_EQ(robossis::test::count_heap_calls([] {
              auto* v = new std::vector<int>(100);
              robossis::test::escape(v->data());
              delete v;
            }).allocations,
            2);  // the vector object and its storage
  const robossis::test::HeapCalls eigen = robossis::test::count_heap_calls([] {
    Eigen::VectorXd v(100);
    robossis::test::escape(v.data());
  });
  EXPECT_EQ(eigen.allocations, 1);
  EXPECT_EQ(eigen.releases, 1);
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

  const long n_calls = robossis::test::count_allocations([&] {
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
  });

  EXPECT_EQ(n_calls, 0) << "heap calls on the hot path";
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_GE(modes.count, 1);
  EXPECT_TRUE(ok.all());
}

}  // namespace
