// Muscle paths: length against a closed form, its rate against finite differences, and the wrench on the
// distal fragment against the virtual work of the tension (power = -T dL/dt for every twist).
#include <gtest/gtest.h>

#include <vector>

#include "robossis/tissue/muscle_path.hpp"
#include "support/random.hpp"

namespace robossis {
namespace {

using test::Rng;

Pose displaced(const Pose& X, const Twist& V, double h) {
  Pose out = X;
  out.position += h * V.linear;
  const double angle = h * V.angular.norm();
  if (angle != 0) out.rotation = Eigen::AngleAxisd(angle, V.angular.normalized()).toRotationMatrix() * X.rotation;
  return out;
}

double length_at(const std::vector<PathPoint>& path, const Pose& X) {
  return path_length(path.data(), path.size(), X, Twist{}).length;
}

std::vector<PathPoint> random_path(Rng& rng, int n) {
  std::vector<PathPoint> path;
  for (int i = 0; i < n; ++i) {
    const MuscleBody body = i == 0 ? MuscleBody::kProximal
                            : i == n - 1
                                ? MuscleBody::kDistal
                                : (test::uniform(rng, 0, 1) < 0.5 ? MuscleBody::kProximal : MuscleBody::kDistal);
    path.push_back({body, test::uniform_vector(rng, -0.2, 0.2)});
  }
  return path;
}

TEST(PathLength, SumsTheSegmentsOfAKnownPath) {
  // (0,0,0) in {F} -> (3,0,0) in {F} -> (0,4,0) in {M} placed at (3,0,0): segments 3 and 4.
  const std::vector<PathPoint> path{{MuscleBody::kProximal, {0, 0, 0}},
                                    {MuscleBody::kProximal, {3, 0, 0}},
                                    {MuscleBody::kDistal, {0, 4, 0}}};
  const Pose X{Vector3d(3, 0, 0), Matrix3d::Identity()};
  EXPECT_DOUBLE_EQ(length_at(path, X), 7.0);
  // Turning {M} by 90 deg about z moves the last point to (3 - 4, 0, 0): segments 3 and 4 again, along x.
  const Pose turned{Vector3d(3, 0, 0), Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()).toRotationMatrix()};
  EXPECT_NEAR(length_at(path, turned), 7.0, 1e-15);
  EXPECT_NEAR(path_length(path.data(), path.size(), X, Twist{Vector3d(0, 1, 0), Vector3d::Zero()}).velocity, 1.0,
              1e-15);
}

TEST(PathLength, RateMatchesFiniteDifferencesOfTheLength) {
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<PathPoint> path = random_path(rng, 2 + trial % 5);
    const Pose X{test::uniform_vector(rng, -0.3, 0.3), test::uniform_rotation(rng)};
    const Twist V{test::uniform_vector(rng, -1, 1), test::uniform_vector(rng, -2, 2)};
    const double h = 1e-6;
    const double fd = (length_at(path, displaced(X, V, h)) - length_at(path, displaced(X, V, -h))) / (2 * h);
    EXPECT_NEAR(path_length(path.data(), path.size(), X, V).velocity, fd, 1e-6) << "trial " << trial;
  }
}

TEST(PathWrench, ItsPowerIsMinusTensionTimesTheLengtheningRate) {
  Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<PathPoint> path = random_path(rng, 2 + trial % 5);
    const Pose X{test::uniform_vector(rng, -0.3, 0.3), test::uniform_rotation(rng)};
    const double T = test::uniform(rng, 1, 500);
    Wrench W;
    add_path_wrench(path.data(), path.size(), X, T, W);
    // Each basis twist in turn: the wrench's components are -T dL/dq (the moment arms times -T).
    for (int k = 0; k < 6; ++k) {
      Vector6d e = Vector6d::Zero();
      e[k] = 1;
      const Twist V = Twist::from_vector(e);
      const double h = 1e-6;
      const double dL = (length_at(path, displaced(X, V, h)) - length_at(path, displaced(X, V, -h))) / (2 * h);
      EXPECT_NEAR(W.power(V), -T * dL, 1e-6 * T) << "trial " << trial << " axis " << k;
    }
  }
}

TEST(PathWrench, APathOnTheDistalFragmentAlonePutsNoNetLoadOnIt) {
  Rng rng(3);
  std::vector<PathPoint> path;
  for (int i = 0; i < 5; ++i) path.push_back({MuscleBody::kDistal, test::uniform_vector(rng, -0.1, 0.1)});
  const Pose X{Vector3d(0.1, -0.2, 0.3), test::uniform_rotation(rng)};
  Wrench W;
  add_path_wrench(path.data(), path.size(), X, 300.0, W);
  EXPECT_NEAR(W.force.norm(), 0.0, 1e-12);
  EXPECT_NEAR(W.torque.norm(), 0.0, 1e-12);
}

TEST(PathWrench, AStraightUnitPullsAlongItsLine) {
  const std::vector<PathPoint> path{{MuscleBody::kProximal, {0, 0, -1}}, {MuscleBody::kDistal, {0.1, 0, 0}}};
  const Pose X{Vector3d(0, 0, 0.5), Matrix3d::Identity()};
  Wrench W;
  add_path_wrench(path.data(), path.size(), X, 100.0, W);
  const Vector3d u = (Vector3d(0, 0, -1) - Vector3d(0.1, 0, 0.5)).normalized();
  EXPECT_NEAR((W.force - 100.0 * u).norm(), 0.0, 1e-12);
  EXPECT_NEAR((W.torque - Vector3d(0.1, 0, 0).cross(100.0 * u)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace robossis
