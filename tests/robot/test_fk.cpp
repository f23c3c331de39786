/// Robossis FK (docs/robossis_kinematics.md): IK -> FK round trip, warm start, limits, and the cold-start
/// enumeration of assembly modes.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "robossis/robot/assembly_modes.hpp"
#include "robossis/robot/fk.hpp"
#include "robossis/robot/load_robossis.hpp"
#include "support/robossis_test_util.hpp"
#include "support/eigen_matchers.hpp"

namespace {

using namespace robossis;
using robossis::test::Rng;

double rotation_error(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return so3_log(Eigen::Matrix3d(A.transpose() * B)).norm();
}

TEST(RobossisFk, RoundTripOnTenThousandReachablePoses) {
  const RobossisModel m = load_robossis();
  Rng rng(20251214);
  const auto poses = robossis::test::reachable_poses(rng, m, 10000);
  double worst_p = 0, worst_r = 0;
  int worst_it = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Pose& X = poses[k];
    const IkResult q = ik(m, X);
    ASSERT_TRUE(q.ok());
    // Warm start: the true passive angles perturbed as by one control period of motion (+-0.05 rad).
    const Eigen::Vector3d seed = q.passive_angles + robossis::test::uniform_vector(rng, -0.05, 0.05);
    const FkResult f = fk(m, q.lengths, q.angles, seed);
    ASSERT_TRUE(f.ok()) << "pose " << k << ": " << to_string(f.status) << ", residual " << f.residual;
    const double ep = (f.position - X.position).norm(), er = rotation_error(f.rotation, X.rotation);
    ASSERT_LE(ep, 1e-9) << "pose " << k;
    ASSERT_LE(er, 1e-9) << "pose " << k;
    EXPECT_EIGEN_NEAR(f.passive_angles, q.passive_angles, 1e-9) << "pose " << k;
    EXPECT_LE(f.residual, 1e-12);
    EXPECT_NEAR(f.seed_distance, (q.passive_angles - seed).cwiseAbs().maxCoeff(), 1e-9);
    worst_p = std::max(worst_p, ep);
    worst_r = std::max(worst_r, er);
    worst_it = std::max(worst_it, f.iterations);
  }
  EXPECT_LE(worst_it, 12);
  RecordProperty("worst_position_error_m", std::to_string(worst_p));
  RecordProperty("worst_rotation_error_rad", std::to_string(worst_r));
}

TEST(RobossisFk, ColdStartFromZeroConvergesNearHome) {
  // From psi = 0, Newton converges for poses within +-20 mm / +-30 mm / 17 deg / 11 deg.
  const RobossisModel m = load_robossis();
  Rng rng(21);
  for (int k = 0; k < 2000; ++k) {
    const Pose X = robossis::test::random_pose_near_home(rng, m, 0.02, 0.03, 0.15);
    const IkResult q = ik(m, X);
    ASSERT_TRUE(q.ok());
    const FkResult f = fk(m, q.lengths, q.angles);
    ASSERT_TRUE(f.ok()) << k << ": " << to_string(f.status);
    EXPECT_LE((f.position - X.position).norm(), 1e-9);
    EXPECT_LE(rotation_error(f.rotation, X.rotation), 1e-9);
    EXPECT_LE(f.iterations, 8);
  }
}

TEST(RobossisFk, HomeFromHomeNeedsNoIteration) {
  const RobossisModel m = load_robossis();
  const FkResult f = fk(m, Eigen::Vector3d::Constant(0.25), Eigen::Vector3d::Zero());
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f.iterations, 0);
  EXPECT_EIGEN_NEAR(f.position, m.home_position, 1e-15);
  EXPECT_EIGEN_NEAR(f.rotation, m.home_rotation, 1e-15);
}

TEST(RobossisFk, OutOfRangeInputsAndBranchesAreFlagged) {
  const RobossisModel m = load_robossis();
  // d outside the stroke: the pose exists (pure z translation) but the result says which leg/joint.
  const FkResult f = fk(m, Eigen::Vector3d(0.34, 0.34, 0.34), Eigen::Vector3d::Zero());
  EXPECT_EQ(f.status, FkStatus::kJointLimit);
  EXPECT_EQ(f.legs[0].joint, LegJoint::kLength);
  EXPECT_NEAR(f.legs[2].excess, 0.01, 1e-12);
  EXPECT_NEAR(f.position.z(), 0.34, 1e-12);
  // Seeded on the far branch (psi near pi: legs folded through the base), FK stays there and reports it.
  const FkResult far = fk(m, Eigen::Vector3d::Constant(0.25), Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(3.1));
  EXPECT_EQ(far.status, FkStatus::kJointLimit);
  EXPECT_TRUE(far.legs[0].violates(LegJoint::kPassive));
  EXPECT_NEAR(far.position.z(), -0.25, 1e-9);
  EXPECT_NEAR(far.seed_distance, M_PI - 3.1, 1e-9);
  EXPECT_EQ(fk(m, Eigen::Vector3d(0.25, NAN, 0.25), Eigen::Vector3d::Zero()).status, FkStatus::kInvalidInput);
  EXPECT_EQ(fk(m, Eigen::Vector3d(0.25, 0, 0.25), Eigen::Vector3d::Zero()).status, FkStatus::kInvalidInput);
}

TEST(RobossisFk, UnassemblableInputDoesNotConverge) {
  // Ring anchors 8x further out (|b_1 - b_3| = 2.4 m) than the legs can reach (|A_1 - A_3| + d_1 + d_3 =
  // 0.66 m): no assembly exists, FK must fail with a large residual and the enumeration must be empty.
  RobossisModel m = load_robossis();
  for (auto& leg : m.legs) leg.platform_anchor *= 8.0;
  const Eigen::Vector3d d = Eigen::Vector3d::Constant(0.18), th = Eigen::Vector3d::Zero();
  const FkResult f = fk(m, d, th);
  EXPECT_FALSE(f.ok());
  EXPECT_TRUE(f.status == FkStatus::kSingular || f.status == FkStatus::kMaxIterations) << to_string(f.status);
  EXPECT_GT(f.residual, 0.1);
  EXPECT_EQ(assembly_modes(m, d, th).count, 0);
}

TEST(RobossisAssemblyModes, ColdStartEnumerationContainsTheTruePose) {
  const RobossisModel m = load_robossis();
  Rng rng(22);
  const auto poses = robossis::test::reachable_poses(rng, m, 300);
  int max_count = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const IkResult q = ik(m, poses[k]);
    const AssemblyModes modes = assembly_modes(m, q.lengths, q.angles, &q.passive_angles);
    ASSERT_GE(modes.count, 1) << k;
    ASSERT_LE(modes.count, 16) << k;
    EXPECT_FALSE(modes.truncated);
    max_count = std::max(max_count, modes.count);
    bool found = false;
    int within = 0;
    for (int i = 0; i < modes.count; ++i) {
      const AssemblyMode& a = modes.modes[static_cast<std::size_t>(i)];
      // Every mode is a genuine assembly: each B_i = P + R b_i lies at d_i from A_i in leg i's swing plane
      // (normal Q_i Rx(theta_i) e_y), checked here without the FK code.
      for (int l = 0; l < 3; ++l) {
        const Leg& leg = m.legs[static_cast<std::size_t>(l)];
        const Eigen::Vector3d B = a.position + a.rotation * leg.platform_anchor;
        const Eigen::Vector3d normal =
            leg.frame * Eigen::AngleAxisd(q.angles[l], Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitY();
        EXPECT_NEAR((B - leg.base_anchor).norm(), q.lengths[l], 1e-9) << k << " mode " << i;
        EXPECT_NEAR((B - leg.base_anchor).dot(normal), 0.0, 1e-9) << k << " mode " << i;
      }
      EXPECT_TRUE(is_rotation(a.rotation, 1e-9));
      within += a.within_limits;
      if ((a.position - poses[k].position).norm() < 1e-9 && rotation_error(a.rotation, poses[k].rotation) < 1e-9) {
        found = true;
        EXPECT_EQ(modes.current, i) << k;
        EXPECT_TRUE(a.within_limits);
      }
    }
    EXPECT_TRUE(found) << "pose " << k << ": true pose not among " << modes.count << " modes";
    EXPECT_GE(within, 1);
    // Modes are distinct.
    for (int i = 0; i < modes.count; ++i)
      for (int j = i + 1; j < modes.count; ++j)
        EXPECT_GT((modes.modes[static_cast<std::size_t>(i)].passive_angles -
                   modes.modes[static_cast<std::size_t>(j)].passive_angles)
                      .cwiseAbs()
                      .maxCoeff(),
                  1e-7);
  }
  EXPECT_GE(max_count, 4);  // several branches exist; the within-limits one is the IK branch
}

TEST(RobossisAssemblyModes, HomeHasItsMirrorBelowTheBase) {
  // At home every leg is vertical; the configuration with all psi = pi (ring at z = -0.25) is also an
  // assembly of the same actuated joints.
  const RobossisModel m = load_robossis();
  const AssemblyModes modes = assembly_modes(m, Eigen::Vector3d::Constant(0.25), Eigen::Vector3d::Zero());
  bool home = false, mirror = false;
  for (int i = 0; i < modes.count; ++i) {
    const auto& a = modes.modes[static_cast<std::size_t>(i)];
    home = home || (a.position - m.home_position).norm() < 1e-9;
    mirror = mirror || (a.position - Eigen::Vector3d(0, 0, -0.25)).norm() < 1e-9;
  }
  EXPECT_TRUE(home);
  EXPECT_TRUE(mirror);
  EXPECT_EQ(modes.current, -1);  // no reference given
}

TEST(RobossisAssemblyModes, FindsEveryModeThatMultiStartNewtonFinds) {
  // Independent oracle: plain FK from a 10 x 10 x 10 grid of seeds over [-pi, pi)^3. Every distinct
  // solution it converges to must be in the sweep's list.
  const RobossisModel m = load_robossis();
  Rng rng(23);
  FkOptions opt;
  opt.check_limits = false;
  opt.max_iterations = 60;
  const auto poses = robossis::test::reachable_poses(rng, m, 12);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const IkResult q = ik(m, poses[k]);
    const AssemblyModes modes = assembly_modes(m, q.lengths, q.angles);
    int oracle_distinct = 0;
    std::vector<Eigen::Vector3d> seen;
    for (int a = 0; a < 10; ++a)
      for (int b = 0; b < 10; ++b)
        for (int c = 0; c < 10; ++c) {
          const Eigen::Vector3d seed(-M_PI + 0.2 * M_PI * a, -M_PI + 0.2 * M_PI * b, -M_PI + 0.2 * M_PI * c);
          const FkResult f = fk(m, q.lengths, q.angles, seed, opt);
          if (f.status != FkStatus::kConverged) continue;
          bool known = false;
          for (const auto& s : seen)
            known = known ||
                    (Eigen::Vector3d(wrap_angle(s[0] - f.passive_angles[0]), wrap_angle(s[1] - f.passive_angles[1]),
                                     wrap_angle(s[2] - f.passive_angles[2]))
                         .cwiseAbs()
                         .maxCoeff() < 1e-6);
          if (known) continue;
          seen.push_back(f.passive_angles);
          ++oracle_distinct;
          bool listed = false;
          for (int i = 0; i < modes.count; ++i) {
            const auto& mode = modes.modes[static_cast<std::size_t>(i)];
            listed = listed || ((mode.position - f.position).norm() < 1e-8 &&
                                (mode.rotation - f.rotation).cwiseAbs().maxCoeff() < 1e-8);
          }
          EXPECT_TRUE(listed) << "pose " << k << ": multi-start mode psi = " << f.passive_angles.transpose()
                              << " missing from the " << modes.count << " enumerated modes";
        }
    EXPECT_GE(modes.count, oracle_distinct) << "pose " << k;
  }
}

}  // namespace
