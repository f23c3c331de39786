// Zero heap allocations per haptic tick (in contact, with the guard bisecting, faults, the recorder and
// the runner's snapshot cell): a counting global operator new (tests/support/allocation_counter.hpp).
#include <gtest/gtest.h>

#include "loop_fixture.hpp"
#include "robossis/sim/loop_runner.hpp"
#include "robossis/sim/session_recorder.hpp"
#include "support/allocation_counter.hpp"

namespace {

using namespace robossis;
using robossis::test::count_allocations;

TEST(TeleopNoAlloc, HapticTickInContactDoesNotAllocate) {
  TeleopMapper m(0.02, 0.3, 0.5);
  m.set_registration(robossis::test::test_registration());
  const RobossisModel robot = make_robossis_model<double>();
  m.set_workspace_guard(robot, WorkspaceGuardMode::kBoundary);
  robossis::test::LoopSetup L(robossis::test::push_script(0.03), m);  // dynamic drives, hand model
  L.run(1500);
  ASSERT_GT(L.loop->snapshot().contact_count, 0);
  SessionRecorder rec(5000);
  SeqlockCell<HapticSnapshot> cell;
  HapticSnapshot copy;
  const long n = count_allocations([&] {
    for (int k = 0; k < 2000; ++k) {
      const HapticSnapshot& s = L.loop->tick(1e-3);
      rec.record(s);
      cell.publish(s);
      (void)cell.read(copy);
    }
    L.device->inject_fault(SimulatedFault::kFreeze);
    for (int k = 0; k < 10; ++k) L.loop->tick(1e-3);
    L.device->inject_fault(SimulatedFault::kNonFinite);
    for (int k = 0; k < 10; ++k) L.loop->tick(1e-3);
    L.device->clear_fault();
    for (int k = 0; k < 10; ++k) L.loop->tick(1e-3);
  });
  EXPECT_EQ(n, 0);
  EXPECT_GT(copy.contact_count, 0);
  EXPECT_GT(copy.tick, 1500u);
}

TEST(TeleopNoAlloc, GuardAtTheBoundaryDoesNotAllocate) {
  const RobossisModel robot = make_robossis_model<double>();
  TeleopMapper m(10.0, 10.0, 1.0);
  m.set_workspace_guard(robot, WorkspaceGuardMode::kBoundary);
  m.reset(Vector3d::Zero(), Matrix3d::Identity(), robot.home_position, robot.home_rotation);
  int guarded = 0;
  const long n = count_allocations([&] {
    for (int k = 1; k <= 500; ++k) guarded += m.step(Vector3d(0.0, 0.0, 0.001 * k), Matrix3d::Identity(), 1e-3).guarded();
  });
  EXPECT_EQ(n, 0);
  EXPECT_GT(guarded, 0);
}

}  // namespace
