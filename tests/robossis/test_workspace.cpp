/// Robossis workspace tool (docs/robossis_kinematics.md §8, §10): per-axis ranges against closed forms.
#include <cmath>

#include <gtest/gtest.h>

#include "robossis/robot/load_robossis.hpp"
#include "robossis/robot/workspace.hpp"

namespace {

using namespace robossis;
constexpr double kDeg = M_PI / 180.0;

TEST(RobossisWorkspace, PerAxisRangesMatchClosedForms) {
  const RobossisModel m = load_robossis();
  WorkspaceOptions opt;
  opt.samples = 5000;
  const WorkspaceReport w = workspace_report(m, opt);
  ASSERT_TRUE(w.home_reachable);
  // x and y: a leg tilts by atan(x / 0.25) up to 35 deg (d = 0.305 m < 0.33 m): x_max = 0.25 tan 35 deg.
  const double xy = 0.25 * std::tan(35.0 * kDeg);
  for (int k : {0, 1}) {
    EXPECT_NEAR(w.upper[static_cast<std::size_t>(k)], xy, 1e-6);
    EXPECT_NEAR(w.lower[static_cast<std::size_t>(k)], -xy, 1e-6);
  }
  // z: the stroke [0.18, 0.33] m around 0.25 m.
  EXPECT_NEAR(w.lower[2], -0.07, 1e-6);
  EXPECT_NEAR(w.upper[2], 0.08, 1e-6);
  // rz: the spherical cone, acos(0.25 / d) = 40 deg with d^2 = 2 R^2 (1 - cos a) + 0.25^2.
  const double d = 0.25 / std::cos(40.0 * kDeg);
  const double rz = std::acos(1.0 - (d * d - 0.0625) / (2 * 0.0225));
  EXPECT_NEAR(w.upper[5], rz, 1e-6);
  EXPECT_NEAR(w.lower[5], -rz, 1e-6);
  // rx, ry: the independent sweep of docs/robossis_kinematics.md §10 gives rx -28/+32 deg, ry +-28 deg.
  EXPECT_NEAR(w.lower[3] / kDeg, -28.0, 0.5);
  EXPECT_NEAR(w.upper[3] / kDeg, 32.0, 0.5);
  EXPECT_NEAR(w.lower[4] / kDeg, -28.0, 0.5);
  EXPECT_NEAR(w.upper[4] / kDeg, 28.0, 0.5);
  // Every range endpoint is reachable and just beyond it is not.
  for (int k = 0; k < 6; ++k) {
    for (int s : {-1, 1}) {
      const double v = s < 0 ? w.lower[static_cast<std::size_t>(k)] : w.upper[static_cast<std::size_t>(k)];
      Vector6d off = Vector6d::Zero();
      off[k] = v;
      EXPECT_TRUE(reachable(m, workspace_pose(m, off))) << to_string(static_cast<WorkspaceAxis>(k));
      off[k] = v + s * 1e-5;
      EXPECT_FALSE(reachable(m, workspace_pose(m, off))) << to_string(static_cast<WorkspaceAxis>(k));
    }
  }
  EXPECT_EQ(w.samples, 5000u);
  EXPECT_GT(w.reachable_fraction, 0.0);
  EXPECT_LT(w.reachable_fraction, 1.0);
  // Seeded: the same options give the same fraction.
  EXPECT_EQ(workspace_report(m, opt).reachable, w.reachable);
}

TEST(RobossisWorkspace, TighterStrokeShrinksTheZRange) {
  RobossisModel m = load_robossis();
  for (auto& l : m.legs) l.length.upper = 0.29;
  const WorkspaceReport w = workspace_report(m, WorkspaceOptions{});
  EXPECT_NEAR(w.upper[2], 0.04, 1e-6);
  m.home_position.z() = 0.40;  // home outside the stroke
  EXPECT_FALSE(workspace_report(m, WorkspaceOptions{}).home_reachable);
}

}  // namespace
