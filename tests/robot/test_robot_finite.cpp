/// Finite input never gives a non-finite output with a success status: FK with lengths far beyond the
/// robot (limits off, so only the solver can refuse them) and statics with efforts whose wrench overflows.
/// References: the IK -> FK round trip at home, and J^T tau evaluated in long double.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "robossis/robot/fk.hpp"
#include "robossis/robot/ik.hpp"
#include "robossis/robot/jacobian.hpp"
#include "robossis/robot/model.hpp"
#include "robossis/robot/statics.hpp"

namespace {

using namespace robossis;

void expect_finite(const FkResult& r, const char* what) {
  EXPECT_TRUE(r.position.allFinite()) << what;
  EXPECT_TRUE(r.rotation.allFinite()) << what;
  EXPECT_TRUE(r.passive_angles.allFinite()) << what;
  EXPECT_TRUE(std::isfinite(r.residual)) << what;
  EXPECT_TRUE(std::isfinite(r.seed_distance)) << what;
  for (const auto& B : r.spherical_centers) EXPECT_TRUE(B.allFinite()) << what;
}

TEST(RobossisFkFinite, HugeLengthsNeverConvergeToANonFinitePose) {
  const RobossisModel m = make_robossis_model<double>();
  FkOptions opt;
  opt.check_limits = false;
  const IkResult home = ik(m, m.home_position, m.home_rotation);
  ASSERT_TRUE(home.ok());
  const auto ring_distance = [&](int i, int j) {
    return (m.legs[static_cast<std::size_t>(i)].platform_anchor - m.legs[static_cast<std::size_t>(j)].platform_anchor)
        .norm();
  };
  for (const double d : {1e20, 1e100, 1e154, 3e200, 1e300, 5e307, 1e308, std::numeric_limits<double>::max()}) {
    // Three equal lengths along the legs' home directions close the loop exactly (the ring far away), until
    // the centroid (B_1 + B_2 + B_3) / 3 overflows: that pose is not representable, a failure status.
    const FkResult eq = fk(m, Vector3d::Constant(d), home.angles, home.passive_angles, opt);
    expect_finite(eq, "equal huge lengths");
    if (d > std::numeric_limits<double>::max() / 3) {
      EXPECT_EQ(eq.status, FkStatus::kInvalidInput) << "lengths " << d;
    } else if (eq.ok()) {
      const auto& B = eq.spherical_centers;
      EXPECT_NEAR((B[0] - B[1]).norm(), ring_distance(0, 1), 1e-12) << "lengths " << d;
      EXPECT_NEAR((B[1] - B[2]).norm(), ring_distance(1, 2), 1e-12) << "lengths " << d;
      EXPECT_NEAR((B[0] - B[2]).norm(), ring_distance(0, 2), 1e-12) << "lengths " << d;
    }
    // One huge leg and two at home: no assembly exists; never converged, never a non-finite number.
    const FkResult one = fk(m, Vector3d(d, home.lengths[1], home.lengths[2]), home.angles, home.passive_angles, opt);
    EXPECT_NE(one.status, FkStatus::kConverged) << "lengths " << d;
    expect_finite(one, "one huge length");
  }
  // The same solver still converges to the reference pose at home (limits off).
  const FkResult r = fk(m, home.lengths, home.angles, home.passive_angles, opt);
  ASSERT_TRUE(r.ok()) << to_string(r.status);
  EXPECT_LT((r.position - m.home_position).norm(), 1e-9);
}

TEST(RobossisFkFinite, HugeAnglesAndSeedsStayFinite) {
  const RobossisModel m = make_robossis_model<double>();
  const IkResult home = ik(m, m.home_position, m.home_rotation);
  ASSERT_TRUE(home.ok());
  FkOptions opt;
  opt.check_limits = false;
  const FkResult r = fk(m, home.lengths, Vector3d::Constant(1e308), Vector3d::Constant(-1e308), opt);
  expect_finite(r, "huge angles");
  if (r.ok()) {
    // A converged answer must close the loop (the angles are finite, so the circles are too).
    EXPECT_LT(r.residual, 1e-9);
  }
}

TEST(RobossisStaticsFinite, OverflowingWrenchIsAStatus) {
  const RobossisModel m = make_robossis_model<double>();
  const Matrix6d J = jacobian(m, m.home_position, m.home_rotation);
  ASSERT_TRUE(J.allFinite());
  const Vector6d huge = Vector6d::Constant(1.7e308);
  const WrenchResult r = wrench_from_efforts_checked(J, huge);
  // Reference: J^T tau in long double (which does not overflow here) has an entry beyond DBL_MAX.
  bool overflows = false;
  for (int i = 0; i < 6; ++i) {
    long double s = 0;
    for (int k = 0; k < 6; ++k) s += static_cast<long double>(J(k, i)) * static_cast<long double>(huge[k]);
    overflows = overflows || std::fabs(s) > static_cast<long double>(std::numeric_limits<double>::max());
  }
  ASSERT_TRUE(overflows) << "the test efforts must overflow the wrench";
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.wrench, Vector6d::Zero());
  // NaN / Inf efforts too.
  Vector6d bad = Vector6d::Ones();
  bad[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(wrench_from_efforts_checked(J, bad).ok);
  // Ordinary efforts: ok, and the wrench equals J^T tau summed in long double.
  Vector6d tau;
  tau << 10, -2, 30, 0.5, -7, 1.25;
  const WrenchResult g = wrench_from_efforts_checked(J, tau);
  ASSERT_TRUE(g.ok);
  for (int i = 0; i < 6; ++i) {
    long double s = 0;
    for (int k = 0; k < 6; ++k) s += static_cast<long double>(J(k, i)) * static_cast<long double>(tau[k]);
    EXPECT_NEAR(g.wrench[i], static_cast<double>(s), 1e-12 * (1 + std::fabs(static_cast<double>(s))));
  }
}

TEST(RobossisStaticsFinite, EffortsFromAHugeWrenchAreAStatus) {
  const RobossisModel m = make_robossis_model<double>();
  const Matrix6d J = jacobian(m, m.home_position, m.home_rotation);
  const EffortsResult r = efforts_from_wrench(J, Vector6d::Constant(1e308));
  if (r.ok) {
    EXPECT_TRUE(r.efforts.allFinite());
  } else {
    EXPECT_EQ(r.efforts, Vector6d::Zero());
  }
}

}  // namespace
