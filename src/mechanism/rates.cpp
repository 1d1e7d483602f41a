// Velocity and acceleration closure (rates.hpp). Per limb i, with xi_i its current freedom
// twists and V the platform twist:
//   xi_i u_i = V,                                   V = A rho   (rho: pose-coordinate rates)
//   xi_i u_dot_i + sum_f xi_dot_f u_f = V_dot,      V_dot = A rho_ddot + c(rho_dot)
// In the scaled coordinates of the rank tests (twists about p, translations per machine length,
// translation freedoms in machine lengths) each limb's twists W_i span a space of the home rank
// r_i, with the orthogonal projector Pi_i onto it. A platform twist is admissible when
// (1 - Pi_i) D V = 0 for every limb (D the scaling): that fixes the free pose coordinates' rates by
// least squares over all limbs (consistent at a closed pose), with Q_i = D^T (1 - Pi_i) D, and then
// u_i = W_i^+ D V, the minimum-norm rates of the limb. Independent twists (r_i = freedoms <= 6, the
// usual case) take a Cholesky factor of W_i^T W_i; otherwise the eigenvectors of W_i W_i^T.
#include "pkm/mechanism/rates.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "pkm/core/error.hpp"
#include "work.hpp"

namespace pkm {

struct mechanism::Rates::Work {
  double L = 1;
  int n_free = 0;
  std::array<int, 6> free_index{};
  std::vector<int> task_pose;  ///< per task coordinate: its pose index, or -1 (head joint)
  using LimbPinv = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, mechanism::kMaxLimbFreedoms, 6>;
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6>;
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  std::vector<LimbPinv> P;  ///< per limb: u_i = P_i V (freedom rates from a twist about O)
  std::vector<Mat6> Q;      ///< per limb: V^T Q_i V = 0 for an admissible twist V about O
  Mat6 Qsum = Mat6::Zero(); ///< sum of the Q_i
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> A_free;  ///< the columns of A of the free coordinates
  std::vector<int> offset, nfree, rank;  ///< per limb: first freedom, freedoms, home rank
  std::vector<double> colscale;          ///< per freedom: L (translation) or 1 (rotation)
  Mat6 A = Mat6::Zero();                 ///< pose-coordinate rates -> platform twist
  std::array<Vec3, 3> n;                 ///< world axes of the three angle rates
  Small N;
  Eigen::LDLT<Small> ldlt;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> b, rho_free;
  Eigen::Matrix<double, 6, Eigen::Dynamic> beta;  ///< per limb: sum_f xi_dot_f u_f (6 x limbs)
  std::vector<Vec6> carrier;                      ///< per freedom: twist of the link carrying it
};

namespace mechanism {

namespace {

/// Scaled form (rank-test coordinates) of a twist about O: [(v + w x c) / L; w].
Vec6 scaled(const Vec6& t, const Vec3& c, double L) { return scaled_twist(t, c, L); }

/// The linear map V -> scaled(V) as a matrix.
Mat6 scaling(const Vec3& c, double L) {
  Mat6 D = Mat6::Zero();
  for (int k = 0; k < 6; ++k) D.col(k) = scaled(Vec6::Unit(k), c, L);
  return D;
}

bool sized_for(const Machine& m, const Rates& r) {
  return r.work && r.k == static_cast<int>(m.task.size()) && r.work->P.size() == m.limbs.size() &&
         r.xi.cols() == r.n_theta && r.head_xi.cols() == static_cast<Eigen::Index>(m.head.joints.size());
}

}  // namespace

void reset_rates(const Machine& m, const PoseData& d, Rates& r) {
  require(d.work && d.q.size() == m.limbs.size(), "reset_rates: the PoseData is not sized for this machine");
  auto w = std::make_shared<Rates::Work>();
  const PoseData::Work& pw = *d.work;
  w->L = pw.L;
  w->n_free = pw.n_free;
  w->free_index = pw.free_index;
  for (const auto& t : m.task) w->task_pose.push_back(t.pose_index);
  const std::size_t nl = m.limbs.size();
  w->P.resize(nl);
  w->Q.assign(nl, Mat6::Zero());
  w->A_free.setZero(6, pw.n_free);
  for (std::size_t i = 0; i < nl; ++i) {
    const LimbLayout& lay = pw.limbs[i];
    w->offset.push_back(lay.offset);
    w->nfree.push_back(lay.freedoms);
    w->rank.push_back(lay.rank_all);
    w->P[i].setZero(lay.freedoms, 6);
  }
  r.k = static_cast<int>(m.task.size());
  r.n_theta = pw.n_theta;
  w->colscale.assign(static_cast<std::size_t>(r.n_theta), 1.0);
  r.joint_start.clear();
  r.freedom_start.clear();
  int nj = 0;
  for (std::size_t i = 0; i < nl; ++i) {
    r.joint_start.push_back(nj);
    int f = pw.limbs[i].offset;
    for (const Joint& J : m.limbs[i].joints) {
      r.freedom_start.push_back(f);
      if (J.type == JointType::P) w->colscale[static_cast<std::size_t>(f)] = w->L;
      if (J.type == JointType::C) w->colscale[static_cast<std::size_t>(f + 1)] = w->L;
      f += freedoms(J.type);
      ++nj;
    }
  }
  const auto nh = static_cast<Eigen::Index>(m.head.joints.size());
  r.xi.setZero(6, r.n_theta);
  r.U.setZero(r.n_theta, r.k);
  r.pose_rate.setZero(6, r.k);
  r.platform.setZero(6, r.k);
  r.head_xi.setZero(6, nh);
  r.head_task.assign(m.head.joints.size(), -1);
  for (std::size_t t = 0; t < m.task.size(); ++t)
    if (m.task[t].head_joint >= 0) r.head_task[static_cast<std::size_t>(m.task[t].head_joint)] = static_cast<int>(t);
  r.after_joint.assign(static_cast<std::size_t>(nj), Placement{});
  r.after_head.assign(m.head.joints.size(), Placement{});
  r.x_dot.setZero(r.k);
  r.u.setZero(r.n_theta);
  r.xi_dot.setZero(6, r.n_theta);
  r.head_xi_dot.setZero(6, nh);
  r.u_dot_bias.setZero(r.n_theta);
  w->N.setZero(w->n_free, w->n_free);
  w->b.setZero(w->n_free);
  w->rho_free.setZero(w->n_free);
  w->beta.setZero(6, static_cast<Eigen::Index>(nl));
  w->carrier.assign(static_cast<std::size_t>(r.n_theta), Vec6::Zero());
  r.work = std::move(w);
}

// long-function: runs per trajectory point without allocating: the platform twist, the limbs'
// twists and the least-squares solve share the preallocated workspace in one pass.
void velocity_map(const Machine& m, const PoseData& d, Rates& r) {
  // messages built only on failure: this runs per trajectory point and must not allocate
  if (d.status != PoseStatus::ok) throw InvalidInput("velocity_map: the pose is not ok (" + d.message + ")");
  if (!(sized_for(m, r) && d.work && d.work->n_theta == r.n_theta)) throw InvalidInput("velocity_map: Rates not sized for this machine");
  Rates::Work& w = *r.work;
  const double L = w.L;
  const Mat6 D = scaling(d.p, L);

  // pose-coordinate rates -> platform twist about O
  Mat3 Racc = Mat3::Identity();
  for (int k = 0; k < 3; ++k) {
    const Vec3 a = Vec3::Unit(m.rotation_axes[static_cast<std::size_t>(k)]);
    w.n[static_cast<std::size_t>(k)] = Racc * a;
    Racc = Racc * Eigen::AngleAxisd(d.pose(3 + k), a).toRotationMatrix();
  }
  w.A.setZero();
  for (int k = 0; k < 3; ++k) {
    w.A(k, k) = 1.0;
    const Vec3& nk = w.n[static_cast<std::size_t>(k)];
    w.A.block<3, 1>(0, 3 + k) = d.p.cross(nk);
    w.A.block<3, 1>(3, 3 + k) = nk;
  }

  // per limb: twists, placements, the range and complement of the scaled twists
  std::size_t jflat = 0;
  Eigen::SelfAdjointEigenSolver<Mat6> es;
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const Limb& Lb = m.limbs[i];
    const int off = w.offset[i], nf = w.nfree[i], rk = w.rank[i];
    const double* v = d.q[i].data();
    Motion G;
    int c = off;
    for (const Joint& J : Lb.joints) {
      const JointFrame f = frame_of(J, G, v);
      joint_twists(J, G, f, r.xi.middleCols(c, freedoms(J.type)));
      G = G * joint_motion(J, v);
      r.after_joint[jflat++] = Placement{G.R, G.t};
      v += freedoms(J.type);
      c += freedoms(J.type);
    }
    Rates::Work::LimbPinv Ws(nf, 6);  // W_i^T (freedoms x 6), fixed capacity: no allocation
    for (int k = 0; k < nf; ++k)
      Ws.row(k) = (w.colscale[static_cast<std::size_t>(off + k)] * (D * r.xi.col(off + k))).transpose();
    Mat6 proj;  // Pi_i
    bool done = false;
    if (rk == nf && nf <= 6) {  // independent twists: Pi = W (W^T W)^-1 W^T, W^+ = (W^T W)^-1 W^T
      using Gram = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
      const Gram Gm = Ws * Ws.transpose();
      const Eigen::LLT<Gram> llt(Gm);
      if (llt.info() == Eigen::Success) {
        const Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6> X = llt.solve(Ws);  // (W^T W)^-1 W^T
        proj.noalias() = Ws.transpose() * X;
        w.P[i].noalias() = X * D;
        done = true;
      }
    }
    if (!done) {  // dependent twists (an idle freedom): the range of the rk largest eigenvalues
      es.compute(Ws.transpose() * Ws);
      const Vec6& lam = es.eigenvalues();  // ascending
      const Mat6& E = es.eigenvectors();
      Mat6 Ginv = Mat6::Zero();  // (W W^T)^+ on the range
      proj.setZero();
      for (int k = 6 - rk; k < 6; ++k) {
        Ginv.noalias() += E.col(k) * E.col(k).transpose() / lam(k);
        proj.noalias() += E.col(k) * E.col(k).transpose();
      }
      w.P[i].noalias() = Ws * (Ginv * D);
    }
    for (int k = 0; k < nf; ++k) w.P[i].row(k) *= w.colscale[static_cast<std::size_t>(off + k)];
    w.Q[i].noalias() = D.transpose() * (Mat6::Identity() - proj) * D;
  }
  r.platform_placement.R = d.R * platform_rotation(m, m.home.tail<3>()).transpose();
  r.platform_placement.t = d.p - r.platform_placement.R * m.home.head<3>();

  // the free pose coordinates: least squares over every limb's admissibility conditions
  if (w.n_free > 0) {
    w.Qsum.setZero();
    for (std::size_t i = 0; i < m.limbs.size(); ++i) w.Qsum += w.Q[i];
    for (int f = 0; f < w.n_free; ++f) w.A_free.col(f) = w.A.col(w.free_index[static_cast<std::size_t>(f)]);
    w.N.noalias() = w.A_free.transpose() * w.Qsum * w.A_free;
    w.ldlt.compute(w.N);
  }
  for (int j = 0; j < r.k; ++j) {
    Vec6 rho = Vec6::Zero();
    const int pi = w.task_pose[static_cast<std::size_t>(j)];
    if (pi >= 0) {
      rho(pi) = 1.0;
      if (w.n_free > 0) {
        w.b.noalias() = w.A_free.transpose() * (w.Qsum * w.A.col(pi));
        w.rho_free = w.ldlt.solve(-w.b);
        for (int f = 0; f < w.n_free; ++f) rho(w.free_index[static_cast<std::size_t>(f)]) = w.rho_free(f);
      }
    }
    r.pose_rate.col(j) = rho;
    const Vec6 V = w.A * rho;
    r.platform.col(j) = V;
    for (std::size_t i = 0; i < m.limbs.size(); ++i) r.U.col(j).segment(w.offset[i], w.nfree[i]).noalias() = w.P[i] * V;
  }

  // head: serial on the platform
  Motion Gh{r.platform_placement.R, r.platform_placement.t};
  for (std::size_t j = 0; j < m.head.joints.size(); ++j) {
    const Joint& J = m.head.joints[j];
    const double* v = &d.head[j];
    const JointFrame f = frame_of(J, Gh, v);
    if (J.type == JointType::P)
      r.head_xi.col(static_cast<Eigen::Index>(j)) << f.axis, Vec3::Zero();
    else
      r.head_xi.col(static_cast<Eigen::Index>(j)) << f.point.cross(f.axis), f.axis;
    Gh = Gh * joint_motion(J, v);
    r.after_head[j] = Placement{Gh.R, Gh.t};
  }
}

void acceleration_bias(const Machine& m, const PoseData& d, const double* x_dot, Rates& r) {
  if (!sized_for(m, r)) throw InvalidInput("acceleration_bias: Rates not sized for this machine");
  Rates::Work& w = *r.work;
  for (int j = 0; j < r.k; ++j) r.x_dot(j) = x_dot[j];
  r.u.noalias() = r.U * r.x_dot;
  const Vec6 rho = r.pose_rate * r.x_dot;
  const Vec6 V = r.platform * r.x_dot;

  // platform: V_dot = A rho_ddot + c, with the rates of A's columns at rho_dot
  const Vec3 n0 = w.n[0], n1 = w.n[1], n2 = w.n[2];
  const Vec3 w0 = n0 * rho(3), w01 = w0 + n1 * rho(4);
  const Vec3 omega_b = w0.cross(n1) * rho(4) + w01.cross(n2) * rho(5);  // sum n_dot_k rho_k
  const Vec3 omega = V.tail<3>();
  Vec6 c_bias;
  c_bias << rho.head<3>().cross(omega) + d.p.cross(omega_b), omega_b;

  // per limb: the rates of the freedom twists and their sum beta_i = sum xi_dot_f u_f
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    Vec6 Vlink = Vec6::Zero();  // the base
    Vec6 beta = Vec6::Zero();
    int f = w.offset[i];
    for (const Joint& J : m.limbs[i].joints) {
      const int nf = freedoms(J.type);
      for (int k = 0; k < nf; ++k) {
        // U: the second axis is carried by the cross, which turns with the first
        Vec6 carrier = Vlink;
        if (J.type == JointType::U && k == 1) carrier += r.xi.col(f) * r.u(f);
        w.carrier[static_cast<std::size_t>(f + k)] = carrier;
        r.xi_dot.col(f + k) = bracket(carrier, r.xi.col(f + k));
        beta += r.xi_dot.col(f + k) * r.u(f + k);
      }
      for (int k = 0; k < nf; ++k) Vlink += r.xi.col(f + k) * r.u(f + k);
      f += nf;
    }
    w.beta.col(static_cast<Eigen::Index>(i)) = beta;
  }
  Vec6 pose_acc = Vec6::Zero();
  if (w.n_free > 0) {
    Vec6 q = w.Qsum * c_bias;
    for (std::size_t i = 0; i < m.limbs.size(); ++i) q.noalias() -= w.Q[i] * w.beta.col(static_cast<Eigen::Index>(i));
    w.b.noalias() = w.A_free.transpose() * q;
    w.rho_free = w.ldlt.solve(-w.b);
    for (int f = 0; f < w.n_free; ++f) pose_acc(w.free_index[static_cast<std::size_t>(f)]) = w.rho_free(f);
  }
  r.pose_acc_bias = pose_acc;
  r.platform_acc_bias = w.A * pose_acc + c_bias;
  for (std::size_t i = 0; i < m.limbs.size(); ++i)
    r.u_dot_bias.segment(w.offset[i], w.nfree[i]).noalias() =
        w.P[i] * (r.platform_acc_bias - w.beta.col(static_cast<Eigen::Index>(i)));

  // head joints: carried by the platform and the head links before them
  Vec6 Vh = V;
  for (std::size_t j = 0; j < m.head.joints.size(); ++j) {
    const auto c = static_cast<Eigen::Index>(j);
    r.head_xi_dot.col(c) = bracket(Vh, r.head_xi.col(c));
    const int t = r.head_task[j];
    Vh += r.head_xi.col(c) * (t >= 0 ? r.x_dot(t) : 0.0);
  }
}

}  // namespace mechanism
}  // namespace pkm
