// The haptic-rate sigma.7 functions never touch the heap: the global operator new of this executable counts
// allocations, and the count must not change across FK, IK, Jacobian, torques, wrist, grasp and state calls.
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "robossis/sigma7/sigma7.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

using robossis::Matrix3d;
using robossis::Vector3d;

TEST(Sigma7NoHeap, HotPathDoesNotAllocate) {
  const robossis::Sigma7Model m;   // setup may allocate
  const Vector3d p(0.01, -0.02, 0.03), F(1.0, 2.0, -3.0);
  const Vector3d qw(0.2, -0.3, 0.4);
  robossis::Sigma7Joints j;
  j << 0.3, 0.4, 0.5, 0.1, 0.2, 0.3, 0.2;
  double sink = 0.0;
  const long before = g_allocations.load();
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
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  // The counter works: an allocation is seen.
  auto* probe = new int(3);
  EXPECT_EQ(g_allocations.load() - after, 1);
  delete probe;
}

}  // namespace
