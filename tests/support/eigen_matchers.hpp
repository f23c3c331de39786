/// @file
/// GoogleTest helpers for Eigen values: EXPECT_EIGEN_NEAR(a, b, tol) compares element-wise with an
/// absolute tolerance and prints both matrices on failure.
#pragma once

#include <sstream>

#include <Eigen/Core>
#include <gtest/gtest.h>

namespace robossis::test {

template <class A, class B>
::testing::AssertionResult eigen_near(const char* a_expr, const char* b_expr, const char*,
                                      const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b, double tol) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure() << a_expr << " is " << a.rows() << "x" << a.cols() << " but " << b_expr
                                         << " is " << b.rows() << "x" << b.cols();
  }
  const double err = (a - b).cwiseAbs().maxCoeff();
  if (err <= tol) return ::testing::AssertionSuccess();
  const Eigen::IOFormat fmt(Eigen::FullPrecision, 0, ", ", "\n", "[", "]");
  return ::testing::AssertionFailure() << "max |" << a_expr << " - " << b_expr << "| = " << err << " > " << tol << "\n"
                                       << a_expr << " =\n"
                                       << a.format(fmt) << "\n"
                                       << b_expr << " =\n"
                                       << b.format(fmt);
}

}  // namespace robossis::test

#define EXPECT_EIGEN_NEAR(a, b, tol) EXPECT_PRED_FORMAT3(::robossis::test::eigen_near, a, b, tol)
#define ASSERT_EIGEN_NEAR(a, b, tol) ASSERT_PRED_FORMAT3(::robossis::test::eigen_near, a, b, tol)
