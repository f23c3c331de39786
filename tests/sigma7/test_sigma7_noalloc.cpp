// The haptic-rate sigma.7 functions never touch the heap: this executable counts operator new and the malloc
// family (tests/support/allocation_counter.hpp), and no call may happen across FK, IK, Jacobian, torques,
// wrist, grasp and state calls.
#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "robossis/sigma7.hpp"
#include "support/allocation_counter.hpp"

namespace {

using robossis::Matrix3d;
using robossis::Vector3d;

TEST(Sigma7NoHeap, HotPathDoesNotAllocate) {
  const robossis::Sigma7Model m;  // setup may allocate
  const Vector3d p(0.01, -0.02, 0.03), F(1.0, 2.0, -3.0);
  const Vector3d qw(0.2, -0.3, 0.4);
  robossis::Sigma7Joints j;
  j << 0.3, 0.4, 0.5, 0.1, 0.2, 0.3, 0.2;
  double sink = 0.0;
  const long n = robossis::test::count_allocations([&] {
    for (int k = 0; k < 100; ++k) {
      const auto ik = m.delta_ik(p);
      const auto fk = m.delta_fk(ik.angles);
      const Matrix3d J = m.delta_jacobian(ik.angles);
      const auto jd = m.delta_jacobian_detailed(ik.angles);
      const auto tau = m.delta_joint_torques(ik.angles, F);
      const Matrix3d R = m.wrist_fk(qw);
      const Vector3d qb = m.wrist_ik(R);
      const auto wd = m.wrist_ik_detailed(R);
      const Matrix3d Jw = m.wrist_jacobian(qw);
      const auto st = robossis::state_from_joints(m, j);
      const auto jb = robossis::joints_from_state(m, st.state);
      const auto aj = robossis::delta_arm_joints(m.delta, ik.angles, m.device_to_delta_point(p));
      const auto far = m.delta_ik(Vector3d(1.0, 1.0, 1.0));
      sink += fk.position.sum() + J.sum() + jd.direct_measure + tau.torques.sum() + qb.sum() + wd.angles.sum() +
              Jw.sum() + st.state.gripper_gap + jb.joints.sum() + aj.loop_error + far.angles.sum() + m.grasp_gap(0.2) +
              m.grasp_angle(0.01);
    }
  });
  EXPECT_EQ(n, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(Sigma7NoHeap, CounterSeesOperatorNewAndMalloc) {
  const robossis::test::HeapCalls by_new = robossis::test::count_heap_calls([] {
    int* p = new int(3);
    robossis::test::escape(p);
    delete p;
  });
  EXPECT_EQ(by_new.allocations, 1);
  EXPECT_EQ(by_new.releases, 1);
  // Eigen's dynamic storage goes through malloc, not operator new.
  const robossis::test::HeapCalls by_eigen = robossis::test::count_heap_calls([] {
    Eigen::VectorXd v(100);
    robossis::test::escape(v.data());
  });
  EXPECT_EQ(by_eigen.allocations, 1);
  EXPECT_EQ(by_eigen.releases, 1);
}

}  // namespace
