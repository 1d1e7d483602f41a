#include "wrench_system.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <utility>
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

/// Constraint wrench from a unit scaled null vector: unit force, or unit couple when the force
/// is a small part of it (in the scaled metric, where the column has unit norm): a threshold of
/// 1e-3 bounds the blow-up of a nearly pure couple scaled as a force (a 1e-8 threshold made the
/// limb compliance ill-conditioned, falsely singular, at isolated poses of the Exechon).
Vec6 constraint_wrench(const Vec6& n, const Vec3& c, double L) {
  Vec6 W = unscaled_wrench(n, c, L);
  W *= 1.0 / (n.head<3>().norm() > 1e-3 ? W.head<3>().norm() : W.tail<3>().norm());  // (one division)
  return W;
}

/// The general path: two SVD null spaces (any number of twists, any rank).
void wrench_basis_svd(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& T, int actuated_col,
                      const Vec3& c, double L, WrenchBasis& s) {
  const auto n = static_cast<int>(T.cols());
  ScaledT A(n, 6), P(n > 0 && actuated_col >= 0 ? n - 1 : n, 6);
  double k_act = 1;  // rank_column()'s factor on the actuated twist
  for (int q = 0, r = 0; q < n; ++q) {
    double k;
    A.row(q) = rank_column(T.col(q), c, L, k).transpose();
    if (q != actuated_col) P.row(r++) = A.row(q);
    else k_act = k;
  }
  spatial::ScrewSet Nc, Np;
  s.rank_all = null_space(A, Nc);
  s.n_act = actuated_col >= 0 ? 1 : 0;
  s.W_O.resize(6, s.n_act + Nc.cols());
  s.actuation_ok = true;
  if (s.n_act) {
    s.rank_passive = null_space(P, Np);
    // the part of the reciprocal system of the passive twists that works on the actuated one,
    // scaled to unit work (on the column k_act t: times k_act for unit work on t)
    const Vec6 t = A.row(actuated_col).transpose();
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> cw = Np.transpose() * t;
    s.actuation_ok = s.rank_passive == s.rank_all - 1 && cw.squaredNorm() > 0;
    s.W_O.col(0) = s.actuation_ok ? unscaled_wrench(Np * cw / (cw.squaredNorm() / k_act), c, L) : Vec6::Zero();
  } else {
    s.rank_passive = s.rank_all;
  }
  for (Eigen::Index q = 0; q < Nc.cols(); ++q) s.W_O.col(s.n_act + q) = constraint_wrench(Nc.col(q), c, L);
}

/// Reflection k0 of wrench_basis_qr()'s Householder QR of M (6 x n, reflected in place): its
/// vector into V.col(k0), its factor into beta[k0]; false on a zero column.
template <int n, int k0>
bool householder_step(Eigen::Matrix<double, 6, n>& M, Eigen::Matrix<double, 6, n>& V, double* beta) {
  Vec6 v = M.col(k0);
  if constexpr (k0 > 0) v.template head<k0>().setZero();
  const double x2 = v.squaredNorm();
  if (!(x2 > 0)) return false;
  const double x0 = v(k0), alpha = x0 >= 0 ? -std::sqrt(x2) : std::sqrt(x2);
  v(k0) = x0 - alpha;
  beta[k0] = 2.0 / (x2 - x0 * x0 + v(k0) * v(k0));
  V.col(k0) = v;
  M.col(k0).template tail<6 - k0>().setZero();
  M(k0, k0) = alpha;
  for (int j = k0 + 1; j < n; ++j) M.col(j) -= (beta[k0] * v.dot(M.col(j))) * v;
  return true;
}
/// Every reflection in order, stopping at a zero column.
template <int n, int... k0>
bool householder(Eigen::Matrix<double, 6, n>& M, Eigen::Matrix<double, 6, n>& V, double* beta,
                 std::integer_sequence<int, k0...>) {
  return (householder_step<n, k0>(M, V, beta) && ...);
}

/// The usual path: at most six twists, certainly independent. One Householder QR of the scaled
/// twists, the actuated one last: M = Q R. Then Q's columns n.. are an orthonormal basis of the
/// wrenches reciprocal to all twists (the constraint system) and with column n - 1 of the
/// passive ones; the actuation wrench (the part of the reciprocal system of the passive twists
/// that works on the actuated twist t, scaled to unit work: P t / |P t|^2 with P the projector
/// on that system, as the general path computes it) is q_{n-1} / R(n-1, n-1), since
/// P t = q_{n-1} q_{n-1}^T t = q_{n-1} R(n-1, n-1).
/// Independence is certain when sigma_min(M) > 1e-6 sigma_max(M), 1000 times the rank
/// tolerance, tested by sigma_min >= 1 / |R^-1|_F and sigma_max <= |R|_F; false (nothing
/// written) when inconclusive: the general path decides.
template <int n>
bool wrench_basis_qr(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& T, int actuated_col,
                     const Vec3& c, double L, WrenchBasis& s) {
  // (n fixed: the loops unroll; the slide factor of rank_column() once a limb)
  using Cols = Eigen::Matrix<double, 6, n>;
  Cols M;
  const double slide = slide_factor(L);
  double k_act = 1;  // rank_column()'s factor on the actuated twist
  const auto column = [&](int q, double& k) { return rank_column(T.col(q), c, L, slide, k); };
  double k;
  for (int q = 0, r = 0; q < n; ++q)
    if (q != actuated_col) M.col(r++) = column(q, k);
  if (actuated_col >= 0) M.col(n - 1) = column(actuated_col, k_act);
  // Householder reflections H_k = I - beta_k v_k v_k^T (v_k zero above row k), on whole
  // columns (the zeros above row k leave those rows exact): fixed-size vector operations, the
  // reflection index a template argument too (a run-time one made every head/tail a memset)
  Cols V;
  double beta[n];
  if (!householder<n>(M, V, beta, std::make_integer_sequence<int, n>{})) return false;
  // the independence bound from R (n x n, upper): |R|_F^2 |R^-1|_F^2 < 1e12
  double r2 = 0, ri2 = 0;
  Eigen::Matrix<double, n, n> Ri;
  double inv[n];
  for (int j = 0; j < n; ++j) inv[j] = 1.0 / M(j, j);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i <= j; ++i) r2 += M(i, j) * M(i, j);
    // column j of R^-1 by back substitution
    Ri(j, j) = inv[j];
    for (int i = j - 1; i >= 0; --i) {
      double acc = 0;
      for (int k1 = i + 1; k1 <= j; ++k1) acc += M(i, k1) * Ri(k1, j);
      Ri(i, j) = -acc * inv[i];
    }
    for (int i = 0; i <= j; ++i) ri2 += Ri(i, j) * Ri(i, j);
  }
  if (!(1.0 > 1e-12 * r2 * ri2)) return false;
  // Q = H_0 ... H_{n-1} (whole: a fixed-size rank-one update a reflection); only its columns
  // n - 1.. (n.. without an actuated joint) are used
  Mat6 Q = Mat6::Identity();
  for (int k0 = n - 1; k0 >= 0; --k0) {
    const Vec6 v = V.col(k0);
    const Eigen::Matrix<double, 1, 6> d = beta[k0] * (v.transpose() * Q);
    Q.noalias() -= v * d;
  }
  s.rank_all = n;
  s.n_act = actuated_col >= 0 ? 1 : 0;
  s.rank_passive = n - s.n_act;
  s.actuation_ok = true;
  s.W_O.resize(6, s.n_act + 6 - n);
  // (k_act is a power of two: the same factor as without the column's scaling, to the last bit)
  if (s.n_act) s.W_O.col(0) = unscaled_wrench(Q.col(n - 1) * (k_act / M(n - 1, n - 1)), c, L);
  for (int q = n; q < 6; ++q) s.W_O.col(s.n_act + q - n) = constraint_wrench(Q.col(q), c, L);
  return true;
}
}  // namespace

void wrench_basis(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& T, int actuated_col,
                  const Vec3& c, double L, WrenchBasis& s) {
  // none, or more than six: the general path
  const bool done = with_size(static_cast<int>(T.cols()), [&](auto size) {
    constexpr int n = decltype(size)::value;
    if constexpr (n == Eigen::Dynamic) return false;
    else return wrench_basis_qr<n>(T, actuated_col, c, L, s);
  });
  if (!done) wrench_basis_svd(T, actuated_col, c, L, s);
}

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
  wrench_basis(s.T, s.actuated_col, c, L, s);
}

}  // namespace pkm::mechanism
