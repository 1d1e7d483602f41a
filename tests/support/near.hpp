#pragma once
// One place for tolerances and matrix comparisons in tests (MuJoCo MjNear, Drake
// CompareMatrices): failures print both values and the worst entry.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace pkm::test {

/// Relative error |a - b| / |b| (absolute when b == 0).
inline double rel_err(double a, double b) { return b == 0 ? std::abs(a) : std::abs(a - b) / std::abs(b); }

/// Every entry of `actual` within `rel_tol` of `expected` (relative to the entry), or within
/// `abs_floor` absolutely (for entries that are zero).
template <typename A, typename B>
::testing::AssertionResult near_rel(const Eigen::MatrixBase<A>& actual, const Eigen::MatrixBase<B>& expected,
                                    double rel_tol, double abs_floor = 0.0) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols())
    return ::testing::AssertionFailure() << "size mismatch";
  double worst = 0;
  Eigen::Index wi = 0, wj = 0;
  bool ok = true;
  for (Eigen::Index i = 0; i < actual.rows(); ++i)
    for (Eigen::Index j = 0; j < actual.cols(); ++j) {
      const double a = actual(i, j), e = expected(i, j);
      const double d = std::abs(a - e);
      if (d <= abs_floor) continue;
      const double r = e == 0 ? INFINITY : d / std::abs(e);
      if (r > worst) {
        worst = r;
        wi = i;
        wj = j;
      }
      if (r > rel_tol) ok = false;
    }
  if (ok) return ::testing::AssertionSuccess();
  Eigen::IOFormat f(6, 0, ", ", "\n", "  [", "]");
  std::ostringstream s;
  s << "worst relative error " << worst << " at (" << wi << "," << wj << "): actual " << actual(wi, wj)
    << " expected " << expected(wi, wj) << " (tolerance " << rel_tol << ")\nactual:\n"
    << actual.format(f) << "\nexpected:\n"
    << expected.format(f);
  return ::testing::AssertionFailure() << s.str();
}

/// Worst |A_ij - B_ij| / sqrt(|B_ii B_jj|): the entries of a compliance (or stiffness) matrix
/// against a reference, each scaled by its row and column (unit-free; the compliance score of
/// the format's conformance script tests/data/conformance.py).
template <typename A, typename B>
double scaled_error(const Eigen::MatrixBase<A>& actual, const Eigen::MatrixBase<B>& reference) {
  double e = 0;
  for (Eigen::Index i = 0; i < actual.rows(); ++i)
    for (Eigen::Index j = 0; j < actual.cols(); ++j)
      e = std::max(e, std::abs(actual(i, j) - reference(i, j)) /
                          std::sqrt(std::abs(reference(i, i) * reference(j, j))));
  return e;
}

/// Tolerances shared by the suite.
struct Tol {
  /// the same quantity through different arithmetic: round-off, 100 eps relative (1e-9 before it
  /// was written as a multiple of eps); used for MuJoCo's two inverse-dynamics routes (measured
  /// 3.7e-16, 1.7 eps)
  static constexpr double roundoff = 100 * std::numeric_limits<double>::epsilon();
};

}  // namespace pkm::test
