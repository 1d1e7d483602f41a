#include "wrench_system.hpp"

#include <Eigen/SVD>
#include <fmt/format.h>

#include "pkm/core/error.hpp"

namespace pkm::mechanism {

namespace {
using ScaledT = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxLimbFreedoms, 6>;  // twists as rows

/// Rank of the rows of A and an orthonormal basis of the vectors orthogonal to them (last
/// columns of V), 6 x (6 - rank).
int null_space(const ScaledT& A, spatial::ScrewSet& N) {
  if (A.rows() == 0) {
    N = Mat6::Identity();
    return 0;
  }
  const Eigen::JacobiSVD<ScaledT> svd(A, Eigen::ComputeFullV);
  const auto& sv = svd.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv(i) > kRankTol * sv(0)) ++rank;
  N = svd.matrixV().rightCols(6 - rank);
  return rank;
}
}  // namespace

void limb_state(const Machine& m, int i, const double* v, const Vec3& c, double L, LimbState& s) {
  const Limb& limb = m.limbs[static_cast<std::size_t>(i)];
  int n = 0;
  for (const auto& J : limb.joints) n += freedoms(J.type);
  // every buffer below holds at most kMaxLimbFreedoms entries (joints <= freedoms): checked
  // before anything is written, for machines built in code (the loader checks files first)
  if (n > kMaxLimbFreedoms)
    throw InvalidInput(fmt::format("limb {}: {} joint freedoms in {} joints; pkm supports at most {} freedoms a limb",
                                   limb.name, n, limb.joints.size(), kMaxLimbFreedoms));
  s.T.resize(6, n);
  s.actuated_col = -1;
  int k = 0;
  const Motion last = walk_limb(limb, v, [&](int j, const Joint& J, const Motion& G, const JointFrame& f, const double*) {
    if (j > 0) s.link_R[static_cast<std::size_t>(j - 1)] = G.R;  // the link between joints j - 1 and j
    if (j == limb.actuated) s.actuated_col = k;
    s.frames[static_cast<std::size_t>(j)] = f;
    s.col[static_cast<std::size_t>(j)] = k;
    joint_twists(J, G, f, s.T.middleCols(k, freedoms(J.type)));
    k += freedoms(J.type);
  });
  if (!limb.joints.empty()) s.link_R[limb.joints.size() - 1] = last.R;
  ScaledT A(n, 6), P(n > 0 && s.actuated_col >= 0 ? n - 1 : n, 6);
  for (int q = 0, r = 0; q < n; ++q) {
    A.row(q) = scaled_twist(s.T.col(q), c, L).transpose();
    if (q != s.actuated_col) P.row(r++) = A.row(q);
  }
  spatial::ScrewSet Nc, Np;
  s.rank_all = null_space(A, Nc);
  s.n_act = s.actuated_col >= 0 ? 1 : 0;
  s.W_O.resize(6, s.n_act + Nc.cols());
  s.actuation_ok = true;
  if (s.n_act) {
    s.rank_passive = null_space(P, Np);
    // the part of the reciprocal system of the passive twists that works on the actuated one,
    // scaled to unit work
    const Vec6 t = A.row(s.actuated_col).transpose();
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> cw = Np.transpose() * t;
    s.actuation_ok = s.rank_passive == s.rank_all - 1 && cw.squaredNorm() > 0;
    s.W_O.col(0) = s.actuation_ok ? unscaled_wrench(Np * cw / cw.squaredNorm(), c, L) : Vec6::Zero();
  } else {
    s.rank_passive = s.rank_all;
  }
  for (Eigen::Index q = 0; q < Nc.cols(); ++q) {
    Vec6 W = unscaled_wrench(Nc.col(q), c, L);
    // unit force, or unit couple when the force is a small part of it (in the scaled metric, where
    // the column has unit norm): a threshold of 1e-3 bounds the blow-up of a nearly pure couple
    // scaled as a force (a 1e-8 threshold made the limb compliance ill-conditioned, falsely
    // singular, at isolated poses of the Exechon)
    W /= Nc.col(q).head<3>().norm() > 1e-3 ? W.head<3>().norm() : W.tail<3>().norm();
    s.W_O.col(s.n_act + q) = W;
  }
}

}  // namespace pkm::mechanism
