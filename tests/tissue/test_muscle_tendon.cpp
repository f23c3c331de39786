// One muscle-tendon unit: pennation geometry, the isometric point, slack and invalid input, the fibre
// velocity against finite differences, the elastic-tendon balance and the activation dynamics against a
// fine Runge-Kutta integration of Thelen's eq. 1.
#include <gtest/gtest.h>

#include <cmath>

#include "robossis/tissue/muscle_tendon.hpp"

namespace robossis {
namespace {

const MuscleCurveParameters kCurves;

MuscleParameters pennate() {
  MuscleParameters p;
  p.name = "test";
  p.max_isometric_force = 1000.0;
  p.optimal_fiber_length = 0.1;
  p.tendon_slack_length = 0.2;
  p.pennation_angle = 0.3;
  return p;
}

TEST(RigidTendon, AtTheOptimalLengthGivesF0CosAlpha0WhenFullyActive) {
  const MuscleParameters p = pennate();
  const double L = p.tendon_slack_length + p.optimal_fiber_length * std::cos(p.pennation_angle);
  const MuscleTendonState s = rigid_tendon_state(p, kCurves, L, 0.0, 1.0);
  EXPECT_EQ(s.status, MuscleStatus::kOk);
  EXPECT_NEAR(s.normalized_fiber_length, 1.0, 1e-14);
  EXPECT_NEAR(s.cos_pennation, std::cos(p.pennation_angle), 1e-14);
  EXPECT_NEAR(s.active_force, p.max_isometric_force, 1e-9);
  EXPECT_EQ(s.passive_force, 0.0);
  EXPECT_NEAR(s.tendon_force, p.max_isometric_force * std::cos(p.pennation_angle), 1e-9);
}

TEST(RigidTendon, KeepsTheFibreThicknessConstant) {
  const MuscleParameters p = pennate();
  for (double L = 0.21; L < 0.45; L += 0.01) {
    const MuscleTendonState s = rigid_tendon_state(p, kCurves, L, 0.0, 0.5);
    const double sin_alpha = std::sqrt(1 - s.cos_pennation * s.cos_pennation);
    EXPECT_NEAR(s.fiber_length * sin_alpha, p.optimal_fiber_length * std::sin(p.pennation_angle), 1e-14);
    EXPECT_NEAR(s.fiber_length * s.cos_pennation, L - p.tendon_slack_length, 1e-14);
  }
}

TEST(RigidTendon, FibreVelocityIsTheDerivativeOfTheFibreLength) {
  const MuscleParameters p = pennate();
  const double L = 0.29, h = 1e-7;
  const double dl = (rigid_tendon_state(p, kCurves, L + h, 0.0, 0.0).fiber_length -
                     rigid_tendon_state(p, kCurves, L - h, 0.0, 0.0).fiber_length) /
                    (2 * h);
  const MuscleTendonState s = rigid_tendon_state(p, kCurves, L, 0.3, 0.0);
  EXPECT_NEAR(s.fiber_velocity, 0.3 * dl, 1e-8);
}

TEST(RigidTendon, AtZeroVelocityTheForceIsIsometric) {
  const MuscleParameters p = pennate();
  const double L = 0.31;
  const MuscleTendonState s = rigid_tendon_state(p, kCurves, L, 0.0, 0.4);
  EXPECT_NEAR(s.active_force, p.max_isometric_force * 0.4 * active_force_length(kCurves, s.normalized_fiber_length),
              1e-9);
  EXPECT_GT(rigid_tendon_state(p, kCurves, L, 0.05, 0.4).active_force, s.active_force);   // lengthening: stronger
  EXPECT_LT(rigid_tendon_state(p, kCurves, L, -0.05, 0.4).active_force, s.active_force);  // shortening: weaker
}

TEST(RigidTendon, ShorterThanTheSlackLengthIsSlackWithNoForce) {
  const MuscleParameters p = pennate();
  const MuscleTendonState s = rigid_tendon_state(p, kCurves, 0.19, 0.0, 1.0);
  EXPECT_EQ(s.status, MuscleStatus::kSlack);
  EXPECT_EQ(s.tendon_force, 0.0);
}

TEST(RigidTendon, InvalidInputGivesAStatusAndNoForce) {
  const MuscleParameters p = pennate();
  const double nan = std::nan(""), inf = INFINITY;
  for (const auto& [L, v, a] : {std::tuple{nan, 0.0, 0.5}, std::tuple{0.3, inf, 0.5}, std::tuple{0.3, 0.0, nan},
                                std::tuple{0.3, 0.0, 1.5}, std::tuple{0.3, 0.0, -0.1}, std::tuple{inf, 0.0, 0.5}}) {
    const MuscleTendonState s = rigid_tendon_state(p, kCurves, L, v, a);
    EXPECT_EQ(s.status, MuscleStatus::kInvalidInput) << L << " " << v << " " << a;
    EXPECT_EQ(s.tendon_force, 0.0);
  }
}

TEST(ElasticTendon, BalancesTendonAndFibreForceAndStretchesTheTendon) {
  MuscleParameters p = pennate();
  p.tendon_slack_length = 0.3;  // a long tendon: its stretch changes the answer
  for (double L : {0.40, 0.42, 0.45}) {
    for (double a : {0.0, 0.3, 1.0}) {
      const MuscleTendonState e = elastic_tendon_static_state(p, kCurves, L, a);
      const MuscleTendonState r = rigid_tendon_state(p, kCurves, L, 0.0, a);
      ASSERT_EQ(e.status, MuscleStatus::kOk);
      const double fiber_along = (e.active_force + e.passive_force) * e.cos_pennation;
      EXPECT_NEAR(fiber_along, e.tendon_force, 1e-6 * p.max_isometric_force) << "L " << L << " a " << a;
      // The tendon's length follows from the balance: l_T = L - l_M cos(alpha).
      const double strain = (L - e.fiber_length * e.cos_pennation - p.tendon_slack_length) / p.tendon_slack_length;
      EXPECT_NEAR(p.max_isometric_force * tendon_force_strain(kCurves, strain), e.tendon_force, 1e-6);
      EXPECT_LE(e.fiber_length, r.fiber_length + 1e-15);
    }
  }
}

TEST(ElasticTendon, SlackOrInvalidInputFallsBackToTheRigidAnswer) {
  const MuscleParameters p = pennate();
  EXPECT_EQ(elastic_tendon_static_state(p, kCurves, 0.1, 0.5).status, MuscleStatus::kSlack);
  EXPECT_EQ(elastic_tendon_static_state(p, kCurves, std::nan(""), 0.5).status, MuscleStatus::kInvalidInput);
  EXPECT_EQ(elastic_tendon_static_state(p, kCurves, 0.3, 2.0).status, MuscleStatus::kInvalidInput);
}

// Thelen eq. 1 integrated with classical RK4 at a step far below the time constants.
double rk4_activation(double a, double u, double duration) {
  const auto rate = [&](double x) {
    const double tau = u > x ? kCurves.activation_time_constant * (0.5 + 1.5 * x)
                             : kCurves.deactivation_time_constant / (0.5 + 1.5 * x);
    return (u - x) / tau;
  };
  const int n = 100000;
  const double h = duration / n;
  for (int i = 0; i < n; ++i) {
    const double k1 = rate(a), k2 = rate(a + h / 2 * k1), k3 = rate(a + h / 2 * k2), k4 = rate(a + h * k3);
    a += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return a;
}

TEST(ActivationStep, FollowsThelensEquationOneAtTheHapticRate) {
  for (const auto& [a0, u] : {std::pair{0.0, 1.0}, std::pair{1.0, 0.0}, std::pair{0.2, 0.6}}) {
    double a = a0;
    const double dt = 1e-3;
    for (int i = 0; i < 50; ++i) {
      const ActivationStep s = activation_step(kCurves, a, u, dt);
      ASSERT_TRUE(s.valid);
      EXPECT_TRUE(u > a0 ? s.activation >= a && s.activation <= u : s.activation <= a && s.activation >= u);
      a = s.activation;
    }
    // Holding tau over a 1 ms step is first order in dt: a few per cent of the swing after 50 ms.
    EXPECT_NEAR(a, rk4_activation(a0, u, 0.05), 0.03 * std::abs(u - a0)) << a0 << " -> " << u;
  }
}

TEST(ActivationStep, RefusesOutOfRangeInput) {
  EXPECT_FALSE(activation_step(kCurves, 0.5, 1.2, 1e-3).valid);
  EXPECT_FALSE(activation_step(kCurves, 0.5, std::nan(""), 1e-3).valid);
  EXPECT_FALSE(activation_step(kCurves, -0.1, 0.5, 1e-3).valid);
  EXPECT_FALSE(activation_step(kCurves, 0.5, 0.5, 0.0).valid);
  EXPECT_FALSE(activation_step(kCurves, 0.5, 0.5, INFINITY).valid);
  EXPECT_EQ(activation_step(kCurves, 0.5, 1.2, 1e-3).activation, 0.5);
}

TEST(MuscleParameters, RefusesEachBadFieldByName) {
  MuscleParameters p = pennate();
  EXPECT_NO_THROW(p.validate());
  const auto refuses = [](MuscleParameters q, const char* field) {
    try {
      q.validate();
      ADD_FAILURE() << "expected InvalidArgument for " << field;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("'test'"), std::string::npos) << e.what();
    }
  };
  MuscleParameters q = p;
  q.max_isometric_force = -1;
  refuses(q, "max_isometric_force");
  q = p;
  q.optimal_fiber_length = 0;
  refuses(q, "optimal_fiber_length");
  q = p;
  q.tendon_slack_length = 250.0;  // millimetres read as metres
  refuses(q, "tendon_slack_length");
  q = p;
  q.pennation_angle = std::nan("");
  refuses(q, "pennation_angle");
}

}  // namespace
}  // namespace robossis

namespace robossis {
namespace {

TEST(RigidTendon, AbsurdPathsAreInvalidAndOverstretchIsFlaggedNeverInfinite) {
  const MuscleParameters p = pennate();
  // 2.5 optimal lengths of fibre: computed, flagged.
  const MuscleTendonState over = rigid_tendon_state(p, kCurves, p.tendon_slack_length + 0.25, 0.0, 0.0);
  EXPECT_EQ(over.status, MuscleStatus::kOverstretched);
  EXPECT_TRUE(std::isfinite(over.tendon_force));
  EXPECT_GT(over.tendon_force, p.max_isometric_force);
  // A finite but absurd path: the passive exponential would overflow.
  for (double L : {1e3, 1e150, 1e300}) {
    const MuscleTendonState s = rigid_tendon_state(p, kCurves, L, 0.0, 0.5);
    EXPECT_EQ(s.status, MuscleStatus::kInvalidInput) << L;
    EXPECT_EQ(s.tendon_force, 0.0) << L;
    const MuscleTendonState e = elastic_tendon_static_state(p, kCurves, L, 0.5);
    EXPECT_TRUE(std::isfinite(e.tendon_force)) << L;
    EXPECT_NE(e.status, MuscleStatus::kOk) << L;
  }
}

}  // namespace
}  // namespace robossis
