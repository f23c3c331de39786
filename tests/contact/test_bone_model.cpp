// Bone model and the penalty wrench of eq. 6-7.
#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "robossis/contact/penalty_force.hpp"
#include "support/allocation_counter.hpp"
#include "support/eigen_matchers.hpp"
#include "support/random.hpp"

namespace {
using robossis::BoneContactData;
using robossis::BoneContactStatus;
using robossis::BoneModel;
using robossis::Matrix3d;
using robossis::Obb;
using robossis::PenaltyParameters;
using robossis::Pose;
using robossis::Twist;
using robossis::Vector3d;

const Pose kHome{Vector3d(0, 0, 0.250), Matrix3d::Identity()};

TEST(BoneModel, DefaultFemurIsSeparatedByTheFractureGapAtHome) {
  const BoneModel model = BoneModel::default_femur();
  ASSERT_EQ(model.proximal_F.size(), 2u);
  ASSERT_EQ(model.distal_M.size(), 2u);
  BoneContactData data(model);
  const Twist moving{Vector3d(0.01, -0.02, 0.03), Vector3d(0.1, 0.2, 0.3)};
  EXPECT_EQ(robossis::compute_bone_contact(model, PenaltyParameters{}, kHome, moving, data), BoneContactStatus::kOk);
  EXPECT_EQ(data.contact_count, 0u);
  // No contact: no spring force and no damping either (damping acts only in contact).
  EXPECT_EIGEN_NEAR(data.wrench_F.vector(), robossis::Vector6d::Zero(), 0.0);
  // The smallest gap is the 5 mm fracture gap between the two shaft boxes.
  double min_gap = INFINITY;
  for (const auto& pair : data.pairs) min_gap = std::min(min_gap, pair.contact.separation);
  EXPECT_NEAR(min_gap, 0.005, 1e-12);
}

TEST(BoneModel, AxialPushGivesStiffnessTimesDepthAlongTheFemurAxis) {
  const BoneModel model = BoneModel::default_femur();
  const PenaltyParameters params = PenaltyParameters::checked(1000.0, 10.0);
  BoneContactData data(model);
  for (double depth : {1e-4, 1e-3, 4e-3}) {
    Pose X = kHome;
    X.position.z() -= 0.005 + depth;
    const Twist V{Vector3d(0, 0, -0.02), Vector3d::Zero()};
    ASSERT_EQ(robossis::compute_bone_contact(model, params, X, V, data), BoneContactStatus::kOk);
    EXPECT_EQ(data.contact_count, 1u);
    EXPECT_NEAR(data.max_depth, depth, 1e-15);
    // Eq. 6: k d n with n from the proximal toward the distal fragment (+z); eq. 7: minus c v.
    EXPECT_EIGEN_NEAR(data.spring_F.force, Vector3d(0, 0, 1000.0 * depth), 1e-12);
    EXPECT_EIGEN_NEAR(data.wrench_F.force, Vector3d(0, 0, 1000.0 * depth + 10.0 * 0.02), 1e-12);
    EXPECT_EIGEN_NEAR(data.wrench_F.torque, Vector3d::Zero(), 1e-15);  // contact on the axis
  }
}

TEST(BoneModel, OffsetContactTorqueAboutTheRingCentreMatchesClosedForm) {
  const BoneModel model = BoneModel::default_femur();
  BoneContactData data(model);
  const double depth = 2e-3, dx = 0.01, k = 1000.0;
  Pose X = kHome;
  X.position += Vector3d(dx, 0, -(0.005 + depth));
  ASSERT_EQ(robossis::compute_bone_contact(model, PenaltyParameters{}, X, Twist{}, data), BoneContactStatus::kOk);
  ASSERT_EQ(data.contact_count, 1u);
  // Patch x in [dx - 0.014, 0.014] -> centre dx / 2, on the midplane z = 0.150 - depth / 2.
  const Vector3d p(dx / 2, 0, 0.150 - depth / 2);
  const Vector3d f(0, 0, k * depth);
  EXPECT_EIGEN_NEAR(data.pairs[0].contact.point, p, 1e-15);
  EXPECT_EIGEN_NEAR(data.wrench_F.torque, Vector3d((p - X.position).cross(f)), 1e-15);
  EXPECT_NEAR(data.wrench_F.torque.y(), k * depth * dx / 2, 1e-15);
}

TEST(BoneModel, WrenchIsTheSumOverEveryPairInContact) {
  // A custom model where both distal boxes hit both proximal boxes; compare with per-pair SAT results.
  const Matrix3d I = Matrix3d::Identity();
  const BoneModel model = BoneModel::checked({Obb{Vector3d(0, 0, 0), I, Vector3d(0.05, 0.05, 0.05)},
                                              Obb{Vector3d(0.08, 0, 0), I, Vector3d(0.03, 0.03, 0.03)}},
                                             {Obb{Vector3d(0.02, 0, -0.01), I, Vector3d(0.04, 0.02, 0.02)},
                                              Obb{Vector3d(0.06, 0.01, 0), I, Vector3d(0.03, 0.02, 0.02)}});
  robossis::test::Rng rng(21);
  BoneContactData data(model);
  const PenaltyParameters params = PenaltyParameters::checked(800.0, 5.0, 0.2);
  for (int trial = 0; trial < 200; ++trial) {
    const Pose X{Vector3d(0, 0, 0.06) + robossis::test::uniform_vector(rng, -0.01, 0.01),
                 Eigen::AngleAxisd(robossis::test::uniform(rng, -0.3, 0.3), robossis::test::unit_vector(rng))
                     .toRotationMatrix()};
    const Twist V{robossis::test::uniform_vector(rng, -0.05, 0.05), robossis::test::uniform_vector(rng, -0.5, 0.5)};
    ASSERT_EQ(robossis::compute_bone_contact(model, params, X, V, data), BoneContactStatus::kOk);
    Vector3d force = Vector3d::Zero(), torque = Vector3d::Zero();
    std::size_t n = 0;
    for (const Obb& p : model.proximal_F) {
      for (const Obb& d : model.distal_M) {
        const robossis::Contact c = robossis::sat_contact(p, d.transformed(X));
        if (!c.colliding) continue;
        ++n;
        force += 800.0 * c.depth * c.normal;
        torque += (c.point - X.position).cross(800.0 * c.depth * c.normal);
      }
    }
    ASSERT_EQ(data.contact_count, n);
    if (n > 0) {
      force -= 5.0 * V.linear;
      torque -= 0.2 * V.angular;
    }
    EXPECT_EIGEN_NEAR(data.wrench_F.force, force, 1e-12);
    EXPECT_EIGEN_NEAR(data.wrench_F.torque, torque, 1e-12);
  }
}

TEST(BoneModel, NonFiniteInputAndSizeMismatchGiveZeroWrenchAndAStatus) {
  const BoneModel model = BoneModel::default_femur();
  BoneContactData data(model);
  Pose X = kHome;
  X.position.z() -= 0.01;  // in contact
  ASSERT_EQ(robossis::compute_bone_contact(model, PenaltyParameters{}, X, Twist{}, data), BoneContactStatus::kOk);
  ASSERT_GT(data.wrench_F.force.norm(), 0.0);
  Pose bad = X;
  bad.rotation(0, 1) = NAN;
  EXPECT_EQ(robossis::compute_bone_contact(model, PenaltyParameters{}, bad, Twist{}, data),
            BoneContactStatus::kNonFiniteInput);
  EXPECT_EIGEN_NEAR(data.wrench_F.vector(), robossis::Vector6d::Zero(), 0.0);
  EXPECT_EQ(data.contact_count, 0u);
  const Twist bad_twist{Vector3d(INFINITY, 0, 0), Vector3d::Zero()};
  EXPECT_EQ(robossis::compute_bone_contact(model, PenaltyParameters{}, X, bad_twist, data),
            BoneContactStatus::kNonFiniteInput);
  EXPECT_TRUE(data.wrench_F.is_finite());

  BoneContactData other;  // made for no model
  EXPECT_EQ(robossis::compute_bone_contact(model, PenaltyParameters{}, X, Twist{}, other),
            BoneContactStatus::kSizeMismatch);
  EXPECT_EIGEN_NEAR(other.wrench_F.vector(), robossis::Vector6d::Zero(), 0.0);
}

TEST(BoneModel, UpdateDoesNotAllocate) {
  const BoneModel model = BoneModel::default_femur();
  BoneContactData data(model);
  Pose X = kHome;
  X.position.z() -= 0.008;
  const long n = robossis::test::count_allocations([&] {
    for (int i = 0; i < 100; ++i) {
      X.position.x() = 1e-4 * i;
      (void)robossis::compute_bone_contact(model, PenaltyParameters{}, X, Twist{}, data);
    }
  });
  EXPECT_EQ(n, 0);
  EXPECT_EQ(data.contact_count, 1u);
  // The counter sees Eigen's dynamic storage (malloc, not operator new).
  const robossis::test::HeapCalls control = robossis::test::count_heap_calls([] {
    Eigen::VectorXd v(100);
    robossis::test::escape(v.data());
  });
  EXPECT_EQ(control.allocations, 1);
  EXPECT_EQ(control.releases, 1);
}

TEST(BoneModel, CheckedConstructionRejectsBadModelsAndParameters) {
  const Matrix3d I = Matrix3d::Identity();
  const Obb good{Vector3d::Zero(), I, Vector3d(0.01, 0.01, 0.01)};
  EXPECT_THROW((void)BoneModel::checked({}, {good}), robossis::InvalidArgument);
  EXPECT_THROW((void)BoneModel::checked({good}, {}), robossis::InvalidArgument);
  try {
    (void)BoneModel::checked({good}, {good, Obb{Vector3d::Zero(), I, Vector3d(0.01, -1, 0.01)}});
    FAIL() << "expected InvalidArgument";
  } catch (const robossis::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("distal box 1.half_extents"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)PenaltyParameters::checked(0.0, 10.0), robossis::InvalidArgument);
  EXPECT_THROW((void)PenaltyParameters::checked(1000.0, -1.0), robossis::InvalidArgument);
  EXPECT_THROW((void)PenaltyParameters::checked(NAN, 10.0), robossis::InvalidArgument);
  EXPECT_THROW((void)PenaltyParameters::checked(1000.0, 10.0, INFINITY), robossis::InvalidArgument);
  try {
    (void)PenaltyParameters::checked(-5.0, 10.0);
    FAIL() << "expected InvalidArgument";
  } catch (const robossis::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("stiffness = -5 N/m"), std::string::npos) << e.what();
  }
}
}  // namespace
