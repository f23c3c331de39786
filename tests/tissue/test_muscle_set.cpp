// The muscle set's wrench: the sum of its units, invalid input as a status, and the rest-length adaptation.
#include <gtest/gtest.h>

#include <vector>

#include "robossis/tissue/load_muscles.hpp"

namespace robossis {
namespace {

const Pose kHome{Vector3d(0, 0, 0.25), Matrix3d::Identity()};

MuscleSet bundled() { return load_muscle_set(ROBOSSIS_URDF_DIR "/thigh_muscles.json"); }

TEST(MuscleWrench, IsTheSumOfTheUnitsPathWrenches) {
  const MuscleSet set = bundled();
  std::vector<double> activations(set.muscles.size(), 0.2);
  std::vector<MuscleTendonState> states(set.muscles.size());
  const Twist V{Vector3d(0, 0, 0.01), Vector3d(0, 0, 0.1)};
  const MuscleWrenchResult r = muscle_wrench(set, kHome, V, activations.data(), states.data());
  Wrench sum;
  double peak = 0;
  for (std::size_t i = 0; i < set.muscles.size(); ++i) {
    const Muscle& m = set.muscles[i];
    const PathLength L = path_length(m.path.data(), m.path.size(), kHome, V);
    const MuscleTendonState s = rigid_tendon_state(m.parameters, set.curves, L.length, L.velocity, 0.2);
    EXPECT_EQ(states[i].tendon_force, s.tendon_force) << m.parameters.name;
    add_path_wrench(m.path.data(), m.path.size(), kHome, s.tendon_force, sum);
    peak = std::max(peak, s.tendon_force);
  }
  EXPECT_NEAR((r.wrench_F.vector() - sum.vector()).norm(), 0.0, 1e-9);
  EXPECT_EQ(r.peak_tension, peak);
  EXPECT_EQ(r.status, MuscleStatus::kOk);
  // The muscles pull the distal fragment toward the hip (-z_F).
  EXPECT_LT(r.wrench_F.force.z(), 0.0);
}

TEST(MuscleWrench, InvalidInputIsAStatusWithAFiniteWrench) {
  const MuscleSet set = bundled();
  Pose bad = kHome;
  bad.position.x() = std::nan("");
  const MuscleWrenchResult r = muscle_wrench(set, bad, Twist{});
  EXPECT_EQ(r.status, MuscleStatus::kInvalidInput);
  EXPECT_TRUE(r.wrench_F.is_finite());
  EXPECT_EQ(r.wrench_F.force.norm(), 0.0);
  std::vector<double> activations(set.muscles.size(), 0.1);
  activations[3] = 7.0;
  const MuscleWrenchResult one_bad = muscle_wrench(set, kHome, Twist{}, activations.data());
  EXPECT_EQ(one_bad.status, MuscleStatus::kInvalidInput);
  EXPECT_TRUE(one_bad.wrench_F.is_finite());
  const MuscleWrenchResult twist_bad = muscle_wrench(set, kHome, Twist{Vector3d(INFINITY, 0, 0), Vector3d::Zero()});
  EXPECT_EQ(twist_bad.status, MuscleStatus::kInvalidInput);
}

TEST(AdaptedToPose, PutsEveryUnitAtItsAnatomicalStateAtTheAdaptedPose) {
  const MuscleSet set = bundled();
  Pose shortened = kHome;
  shortened.position.z() -= 0.02;
  const MuscleSet adapted = adapted_to_pose(set, kHome, shortened);
  std::vector<MuscleTendonState> at_home(set.muscles.size()), at_shortened(set.muscles.size());
  (void)muscle_wrench(set, kHome, Twist{}, nullptr, at_home.data());
  (void)muscle_wrench(adapted, shortened, Twist{}, nullptr, at_shortened.data());
  for (std::size_t i = 0; i < set.muscles.size(); ++i) {
    EXPECT_NEAR(at_shortened[i].normalized_fiber_length, at_home[i].normalized_fiber_length, 1e-12)
        << set.muscles[i].parameters.name;
    EXPECT_LT(adapted.muscles[i].parameters.optimal_fiber_length, set.muscles[i].parameters.optimal_fiber_length);
  }
  Pose nan_pose = kHome;
  nan_pose.rotation(1, 1) = std::nan("");
  EXPECT_THROW((void)adapted_to_pose(set, kHome, nan_pose), InvalidArgument);
}

TEST(MuscleSetValidate, RefusesEmptyPathsAndBadActivation) {
  MuscleSet set = bundled();
  set.resting_activation = -0.5;
  EXPECT_THROW(set.validate(), InvalidArgument);
  set = bundled();
  set.muscles[0].path.resize(1);
  try {
    set.validate();
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("at least 2"), std::string::npos) << e.what();
  }
  set = bundled();
  set.muscles[1].path[0].position.y() = INFINITY;
  EXPECT_THROW(set.validate(), InvalidArgument);
}

}  // namespace
}  // namespace robossis
