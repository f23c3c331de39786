/// @file
/// Seeded random draws shared by tests and benchmarks (uniform rotations, vectors in a box).
#pragma once

#include <cmath>
#include <random>

#include <Eigen/Geometry>

namespace robossis::test {

using Rng = std::mt19937_64;

inline double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

inline Eigen::Vector3d uniform_vector(Rng& rng, double lo, double hi) {
  return {uniform(rng, lo, hi), uniform(rng, lo, hi), uniform(rng, lo, hi)};
}

inline Eigen::Vector3d unit_vector(Rng& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v;
  do {
    v = {n(rng), n(rng), n(rng)};
  } while (v.norm() < 1e-9);
  return v.normalized();
}

/// Uniformly distributed rotation (normalised Gaussian quaternion).
inline Eigen::Matrix3d uniform_rotation(Rng& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  // One draw per statement: the order in which function arguments are evaluated is unspecified (GCC goes
  // right to left, clang left to right), and a test seeded with the same number must see the same rotation
  // under both. z first keeps the rotations the GCC builds have always drawn.
  const double z = n(rng), y = n(rng), x = n(rng), w = n(rng);
  return Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
}

}  // namespace robossis::test
