// No heap allocation on the tissue calls the haptic tick makes: the muscle set's wrench and the soft
// tissue's. Its own executable: it replaces operator new and the malloc family to count heap calls.
#include <gtest/gtest.h>

#include <vector>

#include "robossis/tissue/load_muscles.hpp"
#include "robossis/tissue/soft_tissue.hpp"
#include "support/allocation_counter.hpp"

namespace robossis {
namespace {

const Pose kHome{Vector3d(0, 0, 0.25), Matrix3d::Identity()};

TEST(MuscleWrench, DoesNotTouchTheHeap) {
  const MuscleSet set = load_muscle_set(ROBOSSIS_URDF_DIR "/thigh_muscles.json");
  std::vector<MuscleTendonState> states(set.muscles.size());
  MuscleWrenchResult r;
  const long calls = test::count_allocations([&] {
    r = muscle_wrench(set, kHome, Twist{Vector3d(0, 0, 0.02), Vector3d::Zero()}, nullptr, states.data());
  });
  test::escape(&r);
  EXPECT_EQ(calls, 0);
}

TEST(SoftTissue, DoesNotTouchTheHeap) {
  SoftTissueParameters p;
  p.linear_stiffness = Vector3d(1000, 1000, 3000);
  SoftTissueWrench w;
  const long calls = test::count_allocations([&] { w = soft_tissue_wrench(p, kHome, Twist{}); });
  test::escape(&w);
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace robossis
