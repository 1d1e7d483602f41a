#include "pkm/spatial/screw.hpp"

#include <Eigen/SVD>
#include <fmt/format.h>

#include "pkm/core/error.hpp"

namespace pkm::spatial {

ScrewSet reciprocal_wrenches(const Eigen::Matrix<double, 6, Eigen::Dynamic>& twists, double rel_tol) {
  require(twists.allFinite(), "reciprocal_wrenches: a joint twist is not finite");
  if (twists.cols() == 0) return ScrewSet(Mat6::Identity());
  // W . T_j = 0 for every twist j: W is in the null space of T^T (n x 6).
  const Eigen::Matrix<double, Eigen::Dynamic, 6> A = twists.transpose();
  Eigen::JacobiSVD<Eigen::Matrix<double, Eigen::Dynamic, 6>> svd(A, Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  const double smax = s.size() > 0 ? s(0) : 0.0;
  Eigen::Index rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) > rel_tol * smax) ++rank;
  return svd.matrixV().rightCols(6 - rank);
}

Vec6 actuation_wrench(const Eigen::Matrix<double, 6, Eigen::Dynamic>& passive_twists,
                      const Vec6& actuated_twist, double rel_tol) {
  const ScrewSet R = reciprocal_wrenches(passive_twists, rel_tol);
  // The component of the reciprocal system that does work on the actuated joint: R * (R^T t),
  // then scaled to unit work.
  const Eigen::VectorXd c = R.transpose() * actuated_twist;
  const double work = c.squaredNorm();
  if (!(work > rel_tol * actuated_twist.squaredNorm()))
    throw PoseError(PoseStatus::singular,
                    "actuation wrench: the actuated joint moves in the span of the passive joints "
                    "(actuation singularity)");
  return R * c / work;
}

}  // namespace pkm::spatial
