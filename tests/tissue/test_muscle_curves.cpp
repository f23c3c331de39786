// The Thelen (2003) curves against closed forms and against the paper's own (inverse) force-velocity
// equation, evaluated independently here.
#include <gtest/gtest.h>

#include <cmath>

#include "robossis/tissue/muscle_curves.hpp"

namespace robossis {
namespace {

const MuscleCurveParameters kThelen;  // the paper's young-adult constants

TEST(ActiveForceLength, PeaksAtOneAtTheOptimalLength) {
  EXPECT_DOUBLE_EQ(active_force_length(kThelen, 1.0), 1.0);
  const double h = 1e-5;
  const double slope = (active_force_length(kThelen, 1.0 + h) - active_force_length(kThelen, 1.0 - h)) / (2 * h);
  EXPECT_NEAR(slope, 0.0, 1e-9);
  EXPECT_LT(active_force_length(kThelen, 0.9), 1.0);
  EXPECT_LT(active_force_length(kThelen, 1.1), 1.0);
}

TEST(ActiveForceLength, HalfWidthIsSqrtOfGammaLnTwo) {
  const double half = std::sqrt(kThelen.active_shape * std::log(2.0));
  EXPECT_NEAR(active_force_length(kThelen, 1.0 + half), 0.5, 1e-14);
  EXPECT_NEAR(active_force_length(kThelen, 1.0 - half), 0.5, 1e-14);
}

TEST(PassiveForceLength, ZeroUpToTheOptimalLengthAndOneAtTheReferenceStrain) {
  EXPECT_EQ(passive_force_length(kThelen, 0.5), 0.0);
  EXPECT_EQ(passive_force_length(kThelen, 1.0), 0.0);
  EXPECT_NEAR(passive_force_length(kThelen, 1.0 + kThelen.passive_strain_at_one), 1.0, 1e-14);
  const double mid = (std::exp(kThelen.passive_shape / 2) - 1) / (std::exp(kThelen.passive_shape) - 1);
  EXPECT_NEAR(passive_force_length(kThelen, 1.0 + kThelen.passive_strain_at_one / 2), mid, 1e-14);
  EXPECT_EQ(passive_force_length(kThelen, std::nan("")), 0.0);
}

// Thelen eq. 6 as printed: the fibre velocity (in units of (0.25 + 0.75 a) v_max) for a force F of an
// element with isometric force c = a f_L.
double thelen_velocity_from_force(double c, double F, const MuscleCurveParameters& p) {
  const double b =
      F <= c ? c + F / p.force_velocity_shape
             : (2 + 2 / p.force_velocity_shape) * (c * p.max_lengthening_force - F) / (p.max_lengthening_force - 1);
  return (F - c) / b;
}

TEST(ActiveForceVelocity, InvertsThePapersEquationOnBothBranches) {
  const double c = 0.7;
  for (double F = 0.01; F < c * kThelen.max_lengthening_force - 1e-3; F += 0.01) {
    const double v = thelen_velocity_from_force(c, F, kThelen);
    EXPECT_NEAR(active_force_velocity(kThelen, c, v), F, 1e-12) << "F = " << F << ", v = " << v;
  }
}

TEST(ActiveForceVelocity, IsometricAtZeroZeroAtMaxShorteningAndBoundedLengthening) {
  EXPECT_DOUBLE_EQ(active_force_velocity(kThelen, 0.8, 0.0), 0.8);
  EXPECT_DOUBLE_EQ(active_force_velocity(kThelen, 0.8, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(active_force_velocity(kThelen, 0.8, -3.0), 0.0);
  EXPECT_NEAR(active_force_velocity(kThelen, 0.8, 1e9), 0.8 * kThelen.max_lengthening_force, 1e-6);
  // The slopes at v = 0: c (1 + 1/A_f) shortening, twice that lengthening (finite differences).
  const double h = 1e-7, c = 0.8;
  const double shortening = (active_force_velocity(kThelen, c, 0.0) - active_force_velocity(kThelen, c, -h)) / h;
  const double lengthening = (active_force_velocity(kThelen, c, h) - active_force_velocity(kThelen, c, 0.0)) / h;
  EXPECT_NEAR(shortening, c * (1 + 1 / kThelen.force_velocity_shape), 1e-4);  // one-sided: O(h) error
  EXPECT_NEAR(lengthening, 2 * c * (1 + 1 / kThelen.force_velocity_shape), 1e-4);
}

TEST(TendonForceStrain, ToeAndLinearRegionsMeetAndReachF0NearTheReferenceStrain) {
  const double toe = 0.609 * kThelen.tendon_strain_at_one;
  EXPECT_NEAR(tendon_force_strain(kThelen, toe), 0.33, 1e-14);
  EXPECT_NEAR(tendon_force_strain(kThelen, toe * (1 + 1e-12)), 0.33, 1e-9);
  // Thelen's constants give 0.33 + 1.712 (1 - 0.609) = 0.999392 at eps_0.
  EXPECT_NEAR(tendon_force_strain(kThelen, kThelen.tendon_strain_at_one), 0.33 + 1.712 * (1 - 0.609), 1e-12);
  EXPECT_EQ(tendon_force_strain(kThelen, 0.0), 0.0);
  EXPECT_EQ(tendon_force_strain(kThelen, -0.01), 0.0);
}

TEST(MuscleCurveParameters, RefusesEachBadConstantByName) {
  MuscleCurveParameters p;
  EXPECT_NO_THROW(p.validate());
  p.max_lengthening_force = 1.0;  // F_len = 1 divides by zero in eq. 6
  try {
    p.validate();
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("max_lengthening_force"), std::string::npos) << e.what();
  }
  p = MuscleCurveParameters{};
  p.active_shape = std::nan("");
  EXPECT_THROW(p.validate(), InvalidArgument);
  p = MuscleCurveParameters{};
  p.deactivation_time_constant = -1;
  EXPECT_THROW(p.validate(), InvalidArgument);
}

}  // namespace
}  // namespace robossis
