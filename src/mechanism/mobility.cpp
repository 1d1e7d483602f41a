// The mobility check of the format: 6 - rank of all limbs' constraint wrenches at home; and the
// check that the task coordinates parametrise the motion the limbs allow there.
#include "pkm/mechanism/mobility.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <Eigen/LU>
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

void check_task_coordinates(const Machine& m, const PoseData& d, const std::vector<stiffness::Limb>& limbs,
                            const std::string& what) {
  // in the scaled coordinates of the rank tests, about the platform origin p with the machine's
  // length L: wrenches [L f; m_p], twists [v_p / L; w] (reciprocal: the same work), each wrench
  // of unit size, so that the test reads a machine scaled by s as the same machine (about O and
  // unscaled, the moments of a 1 km machine's forces drowned the forces themselves)
  const double L = machine_size(m);
  Eigen::Matrix<double, 6, Eigen::Dynamic> Cw(6, 0);
  for (std::size_t i = 0; i < limbs.size() && i < m.limbs.size(); ++i) {
    const Eigen::Index first = m.limbs[i].actuated >= 0 ? 1 : 0;  // the actuation wrench comes first
    for (Eigen::Index c = first; c < limbs[i].W_O.cols(); ++c) {
      const Vec6 W = limbs[i].W_O.col(c);
      Vec6 Ws;
      Ws << L * W.head<3>(), W.tail<3>() - d.p.cross(W.head<3>());
      Cw.conservativeResize(6, Cw.cols() + 1);
      Cw.col(Cw.cols() - 1) = Ws.normalized();
    }
  }
  const auto free_twists = spatial::reciprocal_wrenches(Cw);  // scaled twists [v_p / L; w] doing no work on them
  std::vector<int> rows;
  for (const auto& t : m.task)
    if (t.pose_index >= 0) rows.push_back(t.pose_index);
  if (rows.empty() || free_twists.cols() != static_cast<Eigen::Index>(rows.size())) return;
  // rate of each pose coordinate per scaled platform twist: x, y, z of p from v_p (L times the
  // first three); the angles from w = A(angles) angle rates, A's columns the rotation axes in B
  Mat3 A;
  Mat3 Rk = Mat3::Identity();
  for (int k = 0; k < 3; ++k) {
    A.col(k) = Rk * Vec3::Unit(m.rotation_axes[static_cast<std::size_t>(k)]);
    Rk = Rk * Eigen::AngleAxisd(d.pose(3 + k), Vec3::Unit(m.rotation_axes[static_cast<std::size_t>(k)])).toRotationMatrix();
  }
  if (std::abs(A.determinant()) < 1e-6) return;  // the angles are degenerate at home: no test
  const Mat3 Ainv = A.inverse();
  Eigen::MatrixXd M(static_cast<Eigen::Index>(rows.size()), free_twists.cols());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    Vec6 g = Vec6::Zero();
    const int k = rows[i];
    if (k < 3) {
      g.head<3>() = Vec3::Unit(k);
    } else {
      g.tail<3>() = Ainv.row(k - 3).transpose();
    }
    g.normalize();
    M.row(static_cast<Eigen::Index>(i)) = g.transpose() * free_twists;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M);
  const auto& sv = svd.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv(i) > 1e-8 * std::max(1.0, sv(0))) ++rank;
  if (rank == static_cast<int>(rows.size())) return;
  std::vector<std::string> names;
  for (const auto& t : m.task)
    if (t.pose_index >= 0) names.push_back(t.name);
  throw InvalidInput(fmt::format(
      "{}: the task coordinates {} cannot all be set: at home the limbs allow {} independent platform motions, "
      "but these move only {} independent combinations of the task coordinates (at least one of them is fixed "
      "by the limbs, or follows from the others: make it parasitic and pick another)",
      what, fmt::join(names, ", "), free_twists.cols(), rank));
}

}  // namespace pkm::mechanism
