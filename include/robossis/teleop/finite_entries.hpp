/// @file
/// all_entries_finite: the answer of Eigen's allFinite() for fixed-size vectors and matrices, in a form that
/// stays a few inline instructions. GCC compiles allFinite() as a chain of out-of-line calls (its
/// all_unroller) once a translation unit uses it in many places; the mapper's step and the force output
/// check several per sample at the haptic rate. Noexcept, no heap.
#pragma once

#include <Eigen/Core>

namespace robossis {

/// True when every entry is finite: x - x is +0 for a finite x and NaN for an infinite or NaN one, and a sum
/// with a NaN in it is NaN in any order.
template <int Rows, int Cols>
[[nodiscard]] inline bool all_entries_finite(const Eigen::Matrix<double, Rows, Cols>& m) noexcept {
  const double* x = m.data();
  double zero = 0.0;
  for (int i = 0; i < Rows * Cols; ++i) zero += x[i] - x[i];
  return zero == 0.0;
}

}  // namespace robossis
