// The mobility check of the format: 6 - rank of all limbs' constraint wrenches at home.
#include "pkm/mechanism/mobility.hpp"

#include <Eigen/SVD>

#include "wrench_system.hpp"

namespace pkm::mechanism {

Mobility mobility(const Machine& m) {
  const double L = machine_length(m);
  const Vec3 c = m.home.head<3>();
  // constraint wrenches of every limb at home, in scaled form about c ([L f; m_c])
  Eigen::MatrixXd A(6, 6 * static_cast<Eigen::Index>(m.limbs.size()));
  Eigen::Index n = 0;
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    int nf = 0;
    for (const auto& J : m.limbs[i].joints) nf += freedoms(J.type);
    const std::vector<double> zero(static_cast<std::size_t>(nf), 0.0);
    LimbState s;
    limb_state(m, static_cast<int>(i), zero.data(), c, L, s);
    for (Eigen::Index k = s.n_act; k < s.W_O.cols(); ++k) {
      const Vec6 W = s.W_O.col(k);
      A.col(n) << L * W.head<3>(), W.tail<3>() - c.cross(W.head<3>());
      A.col(n).normalize();
      ++n;
    }
  }
  Mobility r;
  if (n > 0) {
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A.leftCols(n));
    const auto& sv = svd.singularValues();
    for (Eigen::Index i = 0; i < sv.size(); ++i)
      if (sv(i) > kRankTol * sv(0)) ++r.constraint_rank;
  }
  r.mobility = 6 - r.constraint_rank;
  r.task = m.parallel_task_count();
  r.actuators = m.actuator_count();
  return r;
}

}  // namespace pkm::mechanism
