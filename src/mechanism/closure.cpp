// Loop closure by continuation and a least-squares Newton (Gauss-Newton with column scaling and
// a tiny Levenberg damping, so redundant freedoms and over-determined but consistent systems
// both work). Unknowns: the free pose coordinates and every joint freedom of every limb.
// Equations, per limb i (product of exponentials, Lynch & Park ch. 4):
//   p_i - p = 0,  L log(R_i R^T) = 0,  with  (R_i, p_i) = G_i(theta) applied to the home pose,
// L the machine length (so the residual is in mm). Allocation-free once PoseData is sized.
#include "pkm/mechanism/closure.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>

#include "pkm/core/units.hpp"
#include "work.hpp"
#include "wrench_system.hpp"

namespace pkm::mechanism {

namespace {

using Work = PoseData::Work;

/// The platform's p and R at d.pose, and the spatial angular velocity of the platform per unit
/// rate of each angle (intrinsic order) in wa; R is platform_rotation() (the same operations).
void platform_pose(const Machine& m, PoseData& d, Work& w, Vec3 (&wa)[3]) {
  d.p = d.pose.head<3>();
  Mat3 Racc = Mat3::Identity();
  for (int k = 0; k < 3; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    wa[k] = Racc.col(m.rotation_axes[ku]);
    // (a task angle keeps its value through the Newton steps of a pose: its rotation once)
    if (!(w.angle[ku] == d.pose(3 + k))) {
      w.angle[ku] = d.pose(3 + k);
      w.angle_R[ku] = axis_rotation(m.rotation_axes[ku], d.pose(3 + k));
    }
    Racc = Racc * w.angle_R[ku];
  }
  d.R = Racc;
}

/// Residual and linearisation at the configuration (d.pose, w.theta); returns the largest
/// residual component (mm). Fills the free coordinates' block F, the current joint twists w.T,
/// the joint frames and link rotations, the limbs' ends (limb_p: jacobian_columns() turns the
/// twists into the limbs' Jacobian columns) and the per-limb residuals.
double linearise(const Machine& m, PoseData& d, Work& w) {
  ++d.walks;
  Vec3 wa[3];
  platform_pose(m, d, w, wa);
  const double L = w.L;
  // the free coordinates' block, the same in every limb's rows
  w.F.setZero();
  for (int f = 0; f < w.n_free; ++f) {
    const int idx = w.free_index[static_cast<std::size_t>(f)];
    if (idx < 3)
      w.F(idx, f) = -1.0;
    else
      w.F.block<3, 1>(3, f) = -L * wa[idx - 3];
  }
  double r_max = 0;
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const LimbLayout& lay = w.limbs[i];
    const Limb& limb = m.limbs[i];
    int c = lay.offset;
    const auto jo = static_cast<std::size_t>(lay.joint_offset);
    const Motion G = walk_limb(limb, w.theta.data() + lay.offset,
                               [&](int j, const Joint& J, const Motion& Gb, const JointFrame& f, const double*) {
                                 const int nf = freedoms(J.type);
                                 joint_twists(J, Gb, f, w.T.middleCols(c, nf));
                                 w.frames[jo + static_cast<std::size_t>(j)] = f;
                                 if (j > 0) w.link_R[jo + static_cast<std::size_t>(j) - 1] = Gb.R;
                                 c += nf;
                               });
    if (!limb.joints.empty()) w.link_R[jo + limb.joints.size() - 1] = G.R;
    const Vec3 pi = G(w.p_home);
    const Mat3 Ri = G.R * w.R_home;
    const auto r = static_cast<Eigen::Index>(6 * i);
    w.e.segment<3>(r) = pi - d.p;
    w.e.segment<3>(r + 3) = L * log_so3(Ri * d.R.transpose());
    const double ri = w.e.segment<6>(r).cwiseAbs().maxCoeff();
    w.limb_residual(static_cast<Eigen::Index>(i)) = ri;
    r_max = std::max(r_max, ri);
    w.limb_p[i] = pi;
  }
  return r_max;
}

/// The limbs' columns of the closure Jacobian (Jt) from the twists and limb ends of the last
/// linearise(): the velocity of the limb's platform point and L times the angular velocity.
/// Separate from linearise(), whose last call at a converged configuration needs none.
/// (Scalar arithmetic on the columns in place: copies of the twist into a Vec6 read back as
/// 3-vectors stalled on store forwarding.)
void jacobian_columns(Work& w) {
  const double L = w.L;
  for (std::size_t i = 0; i < w.limbs.size(); ++i) {
    const Vec3& pi = w.limb_p[i];
    for (int k = 0; k < w.limbs[i].freedoms; ++k) {
      const Eigen::Index col = w.limbs[i].offset + k;
      const double* t = &w.T(0, col);
      double* J = &w.Jt(0, col);
      J[0] = t[0] + (t[4] * pi.z() - t[5] * pi.y());
      J[1] = t[1] + (t[5] * pi.x() - t[3] * pi.z());
      J[2] = t[2] + (t[3] * pi.y() - t[4] * pi.x());
      J[3] = L * t[3];
      J[4] = L * t[4];
      J[5] = L * t[5];
    }
  }
}

/// In-place Cholesky of the lower triangle of an SPD matrix A = L L^T, with the reciprocals of
/// L's pivots on the diagonal (the substitutions below multiply: one division a pivot, not one
/// a pivot and right-hand side); false unless every pivot > 0.
template <typename Mat>
bool cholesky_lower(Mat& A) {
  const Eigen::Index n = A.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    double dj = A(j, j);
    for (Eigen::Index k = 0; k < j; ++k) dj -= A(j, k) * A(j, k);
    if (!(dj > 0)) return false;
    const double inv = 1.0 / std::sqrt(dj);
    A(j, j) = inv;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double s = A(i, j);
      for (Eigen::Index k = 0; k < j; ++k) s -= A(i, k) * A(j, k);
      A(i, j) = s * inv;
    }
  }
  return true;
}

/// x := L^-1 x (forward substitution on the factor of cholesky_lower()), x of size n at x[0].
template <typename Mat>
void forward(const Mat& L, double* x) {
  const Eigen::Index n = L.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    double s = x[i];
    for (Eigen::Index k = 0; k < i; ++k) s -= L(i, k) * x[k];
    x[i] = s * L(i, i);
  }
}
/// x := L^-T x (back substitution).
template <typename Mat>
void backward(const Mat& L, double* x) {
  const Eigen::Index n = L.rows();
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    double s = x[i];
    for (Eigen::Index k = i + 1; k < n; ++k) s -= L(k, i) * x[k];
    x[i] = s * L(i, i);
  }
}

/// Limb i's columns of the least-squares step below, with its freedom count K fixed at compile
/// time (1..6: the loops unroll on fixed-size blocks) or Eigen::Dynamic (any count): scales its
/// columns of Jt to unit norm, factors its diagonal block of the normal matrix (Lb[i]), writes
/// L^-1 of its gradient into g and of its coupling with the free coordinates into Xb[i], and
/// takes that coupling off the Schur complement S and its gradient.
template <int K>
bool eliminate_limb(Work& w, std::size_t i, double mu) {
  const Eigen::Index nf = w.n_free, c0 = w.limbs[i].offset, k = w.limbs[i].freedoms;
  auto J = w.Jt.middleCols<K>(c0, k);
  for (Eigen::Index a = 0; a < k; ++a) {
    const double c = J.col(a).norm();
    const double sc = c > 0 ? c : 1.0;
    w.colscale(nf + c0 + a) = sc;
    J.col(a) *= 1.0 / sc;
  }
  const Vec6 e = w.e.segment<6>(static_cast<Eigen::Index>(6 * i));
  Eigen::Map<Eigen::Matrix<double, K, K>> Lm(w.Lb[i].data(), k, k);
  double* z = w.g.data() + nf + c0;
  for (Eigen::Index b = 0; b < k; ++b) {
    const Vec6 Jb = J.col(b);
    for (Eigen::Index a = b; a < k; ++a) Lm(a, b) = J.col(a).dot(Jb);
    Lm(b, b) += mu;
    z[b] = -Jb.dot(e);
  }
  if (!cholesky_lower(Lm)) return false;
  forward(Lm, z);
  if (nf == 0) return true;
  Eigen::Map<Eigen::Matrix<double, K, Eigen::Dynamic>> X(w.Xb[i].data(), k, nf);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Vec6 Ff = w.F.col(f);
    for (Eigen::Index a = 0; a < k; ++a) X(a, f) = J.col(a).dot(Ff);
    forward(Lm, X.col(f).data());
  }
  for (Eigen::Index b = 0; b < nf; ++b) {
    for (Eigen::Index a = b; a < nf; ++a) w.S(a, b) -= X.col(a).dot(X.col(b));
    double s = 0;
    for (Eigen::Index a = 0; a < k; ++a) s += X(a, b) * z[a];
    w.g(b) -= s;
  }
  return true;
}

/// Limb i's back substitution once the free coordinates are solved (in g's head).
template <int K>
void back_limb(Work& w, std::size_t i) {
  const Eigen::Index nf = w.n_free, c0 = w.limbs[i].offset, k = w.limbs[i].freedoms;
  double* z = w.g.data() + nf + c0;
  if (nf > 0) {
    const Eigen::Map<const Eigen::Matrix<double, K, Eigen::Dynamic>> X(w.Xb[i].data(), k, nf);
    for (Eigen::Index a = 0; a < k; ++a) {
      double s = 0;
      for (Eigen::Index f = 0; f < nf; ++f) s += X(a, f) * w.g(f);
      z[a] -= s;
    }
  }
  const Eigen::Map<const Eigen::Matrix<double, K, K>> Lm(w.Lb[i].data(), k, k);
  backward(Lm, z);
}

/// Least-squares step J dx = -e: (Js^T Js + mu I) y = -Js^T e, Js = J D^-1, dx = D^-1 y.
/// J is block-sparse: the columns of limb i's freedoms are zero outside its six rows (Jt), so
/// the normal matrix is block diagonal but for the free coordinates, which every limb shares
/// (F): the limbs' blocks are factored one by one and the free coordinates solved on their Schur
/// complement (Cholesky of the whole matrix with the free coordinates last: no fill-in).
bool solve_step(Work& w) {
  jacobian_columns(w);
  const Eigen::Index nf = w.n_free;
  const auto nl = static_cast<double>(w.limbs.size());
  for (Eigen::Index k = 0; k < nf; ++k) {
    const double c = std::sqrt(nl * w.F.col(k).squaredNorm());
    w.colscale(k) = c > 0 ? c : 1.0;
  }
  for (Eigen::Index k = 0; k < nf; ++k) w.F.col(k) *= 1.0 / w.colscale(k);
  constexpr double mu = 1e-13;
  Vec6 e_sum = Vec6::Zero();
  for (std::size_t i = 0; i < w.limbs.size(); ++i) e_sum += w.e.segment<6>(static_cast<Eigen::Index>(6 * i));
  for (Eigen::Index b = 0; b < nf; ++b) {
    for (Eigen::Index a = b; a < nf; ++a) w.S(a, b) = nl * w.F.col(a).dot(w.F.col(b));
    w.S(b, b) += mu;
    w.g(b) = -w.F.col(b).dot(e_sum);
  }
  for (std::size_t i = 0; i < w.limbs.size(); ++i)
    if (!with_size(w.limbs[i].freedoms, [&](auto k) { return eliminate_limb<decltype(k)::value>(w, i, mu); })) return false;
  if (nf > 0) {
    if (!cholesky_lower(w.S)) return false;
    forward(w.S, w.g.data());
    backward(w.S, w.g.data());
  }
  for (std::size_t i = 0; i < w.limbs.size(); ++i)
    with_size(w.limbs[i].freedoms, [&](auto k) { back_limb<decltype(k)::value>(w, i); });
  for (Eigen::Index k = 0; k < w.n_unknown; ++k) w.dx(k) = w.g(k) / w.colscale(k);
  return w.dx.allFinite();
}

/// Applies the step: pose coordinates and joint values add, S rotations left-multiply.
void apply_step(const Machine& m, PoseData& d, Work& w) {
  for (int f = 0; f < w.n_free; ++f) d.pose(w.free_index[static_cast<std::size_t>(f)]) += w.dx(f);
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    int c = w.limbs[i].offset;
    for (const auto& J : m.limbs[i].joints) {
      if (J.type == JointType::S) {
        const Mat3 Rs = exp_so3(w.dx.segment<3>(w.n_free + c)) * exp_so3(w.theta.segment<3>(c));
        w.theta.segment<3>(c) = log_so3(Rs);
      } else {
        for (int k = 0; k < freedoms(J.type); ++k) w.theta(c + k) += w.dx(w.n_free + c + k);
      }
      c += freedoms(J.type);
    }
  }
}

/// True when the step just solved (w.dx, before apply_step()) certainly closes the loops, so
/// that the limbs need not be walked again at its end: per limb, its size s (mm: its freedoms'
/// and the free coordinates' components, angles times L, summed) is at most 1e-9 L, so that
/// update_linearisation() gives the linearisation there with an error below (s / L)^2 = 1e-18
/// relative (far below rounding), and the residual there is below the tolerance by the bound
/// |e + J dx| + 4 s^2 (D + L) / L^2: the residual of the linear model (solve_step()'s scaled
/// columns and step) and a bound of the second-order remainder of the product of exponentials
/// (and of the logarithm's and Gauss-Newton Jacobian's deviation at a residual of the step's
/// size), D the limb's reach from its end to its farthest joint point. Along a map row with the
/// degree-4 predictor, s is some 1e-8 to 1e-6 mm and the bound some 1e-15 mm.
bool step_closes(const Machine& m, const Work& w, double tol) {
  const double L = w.L, s_max = 1e-9 * L;
  const Eigen::Index nf = w.n_free;
  double s_free = 0;
  for (Eigen::Index f = 0; f < nf; ++f) s_free += std::abs(w.dx(f) * w.unit_scale(f));
  for (std::size_t i = 0; i < w.limbs.size(); ++i) {
    const LimbLayout& lay = w.limbs[i];
    double s = s_free;
    for (int k = 0; k < lay.freedoms; ++k) s += std::abs(w.dx(nf + lay.offset + k) * w.unit_scale(nf + lay.offset + k));
    if (!(s <= s_max)) return false;
    Vec6 el = w.e.segment<6>(static_cast<Eigen::Index>(6 * i));
    for (int k = 0; k < lay.freedoms; ++k) el += w.Jt.col(lay.offset + k) * w.g(nf + lay.offset + k);
    for (Eigen::Index f = 0; f < nf; ++f) el += w.F.col(f) * w.g(f);
    double D2 = 0;
    const auto jo = static_cast<std::size_t>(lay.joint_offset);
    for (std::size_t j = jo; j < jo + m.limbs[i].joints.size(); ++j)
      D2 = std::max(D2, (w.frames[j].point - w.limb_p[i]).squaredNorm());
    if (!(el.cwiseAbs().maxCoeff() + 4 * s * s * (std::sqrt(D2) + L) / (L * L) < tol)) return false;
  }
  return true;
}

/// x += w x x for a 3-vector at x (scalar arithmetic: no temporaries read back, see
/// jacobian_columns()).
inline void carry(const double* w, double* x) {
  const double x0 = x[0], x1 = x[1], x2 = x[2];
  x[0] = x0 + (w[1] * x2 - w[2] * x1);
  x[1] = x1 + (w[2] * x0 - w[0] * x2);
  x[2] = x2 + (w[0] * x1 - w[1] * x0);
}
/// A point p += v + w x p.
inline void carry_point(const double* z, double* p) {
  const double p0 = p[0], p1 = p[1], p2 = p[2];
  p[0] = p0 + z[0] + (z[4] * p2 - z[5] * p1);
  p[1] = p1 + z[1] + (z[5] * p0 - z[3] * p2);
  p[2] = p2 + z[2] + (z[3] * p1 - z[4] * p0);
}
/// A twist t ([v; w] about O) += [z, t] = [w_z x v - w x v_z; w_z x w].
inline void carry_twist(const double* z, double* t) {
  const double v0 = t[0], v1 = t[1], v2 = t[2], w0 = t[3], w1 = t[4], w2 = t[5];
  t[0] = v0 + (z[4] * v2 - z[5] * v1) - (w1 * z[2] - w2 * z[1]);
  t[1] = v1 + (z[5] * v0 - z[3] * v2) - (w2 * z[0] - w0 * z[2]);
  t[2] = v2 + (z[3] * v1 - z[4] * v0) - (w0 * z[1] - w1 * z[0]);
  t[3] = w0 + (z[4] * w2 - z[5] * w1);
  t[4] = w1 + (z[5] * w0 - z[3] * w2);
  t[5] = w2 + (z[3] * w1 - z[4] * w0);
}
/// A rotation R += [w] R, column by column.
inline void carry_rotation(const double* w, Mat3& R) {
  for (int c = 0; c < 3; ++c) carry(w, &R(0, c));
}

/// After apply_step() of a step that step_closes(): the linearisation of the last linearise()
/// carried to the new configuration to first order, as the walk there would give it. A limb's
/// motion at theta + dx is exp(sum_k dx_k xi_k) G(theta) to first order, xi_k the spatial twists
/// at theta (each joint's freedoms are products of exponentials, an S joint's step left-multiplies
/// its rotation): the joint frames and twists of joint j move with the twist z_j = sum over the
/// freedoms before it (a U joint's second axis also with its first), points by v + w x p,
/// directions by w x a, twists by the bracket [z_j, xi]; link rotations by [w] R; the platform
/// is set from its pose.
void update_linearisation(const Machine& m, PoseData& d, Work& w) {
  Vec3 wa[3];
  platform_pose(m, d, w, wa);
  const Eigen::Index nf = w.n_free;
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const LimbLayout& lay = w.limbs[i];
    const Limb& limb = m.limbs[i];
    const auto jo = static_cast<std::size_t>(lay.joint_offset);
    double z[6] = {0, 0, 0, 0, 0, 0};
    int c = lay.offset;
    for (std::size_t j = 0; j < limb.joints.size(); ++j) {
      const Joint& J = limb.joints[j];
      const int n = freedoms(J.type);
      if (j > 0) carry_rotation(z + 3, w.link_R[jo + j - 1]);
      JointFrame& f = w.frames[jo + j];
      carry_point(z, f.point.data());
      double t0[6];
      const double* tc = &w.T(0, c);
      for (int r = 0; r < 6; ++r) t0[r] = tc[r];
      const double d0 = w.dx(nf + c);
      double zu[6];  // a U joint's second axis and twist: carried by its first rotation too
      if (J.type == JointType::U)
        for (int r = 0; r < 6; ++r) zu[r] = z[r] + d0 * t0[r];
      carry(z + 3, f.axis.data());
      carry(J.type == JointType::U ? zu + 3 : z + 3, f.axis2.data());
      // the joint's own freedoms carry the links after it (and a U joint's second axis only)
      double dz[6] = {0, 0, 0, 0, 0, 0};
      for (int k = 0; k < n; ++k) {
        double* t = &w.T(0, c + k);
        const double dk = w.dx(nf + c + k);
        for (int r = 0; r < 6; ++r) dz[r] += dk * t[r];  // (the twists before the step: first order)
        carry_twist(J.type == JointType::U && k == 1 ? zu : z, t);
      }
      for (int r = 0; r < 6; ++r) z[r] += dz[r];
      c += n;
    }
    // (the limbs' ends need no carrying: only the next solve_step() reads them, after a walk)
    if (!limb.joints.empty()) carry_rotation(z + 3, w.link_R[jo + limb.joints.size() - 1]);
  }
}

/// Newton from the current configuration at the current task values (in d.pose).
bool newton(const Machine& m, PoseData& d, Work& w, const ClosureOptions& opt) {
  double r = linearise(m, d, w);
  const double r0 = std::max(r, opt.tolerance);
  double r_prev = r, best = r;
  int since_best = 0;  // iterations since the residual last fell below 0.9 of its best
  for (int it = 0; it < opt.max_iterations; ++it) {
    if (!std::isfinite(r)) return false;
    if (r < opt.tolerance) return true;
    if (!solve_step(w)) return false;
    // a step longer than half the machine (or half a radian) leaves the branch: shorten the
    // continuation step instead
    if ((w.dx.cwiseProduct(w.unit_scale)).cwiseAbs().maxCoeff() > 0.5 * w.L) return false;
    const bool closes = step_closes(m, w, opt.tolerance);
    apply_step(m, d, w);
    ++d.iterations;
    if (closes) {
      update_linearisation(m, d, w);
      return true;
    }
    r = linearise(m, d, w);
    if (!(r < 1e3 * r0)) return false;             // diverging
    if (it >= 8 && r > 0.9 * r_prev) return false;  // stalled: no solution nearby
    // wandering: three iterations without a residual below 0.9 of the best so far (a step
    // beyond the workspace's edge, where Gauss-Newton oscillates about the least-squares
    // residual; quadratic or even linear convergence at a rate below 0.9 never trips it)
    if (r < 0.9 * best) {
      best = r;
      since_best = 0;
    } else if (++since_best >= 3) {
      return false;
    }
    r_prev = r;
  }
  return r < opt.tolerance;
}

void load_theta(const Machine& m, const PoseData& d, Work& w) {
  for (std::size_t i = 0; i < m.limbs.size(); ++i)
    for (int k = 0; k < w.limbs[i].freedoms; ++k)
      w.theta(w.limbs[i].offset + k) = d.q[i][static_cast<std::size_t>(k)];
}
void store_theta(const Machine& m, PoseData& d, const Work& w) {
  for (std::size_t i = 0; i < m.limbs.size(); ++i)
    for (int k = 0; k < w.limbs[i].freedoms; ++k)
      d.q[i][static_cast<std::size_t>(k)] = w.theta(w.limbs[i].offset + k);
}

bool sized_for(const Machine& m, const PoseData& d) {
  if (!d.work || d.work->limbs.size() != m.limbs.size() || d.q.size() != m.limbs.size() ||
      d.head.size() != m.head.joints.size())
    return false;
  for (std::size_t i = 0; i < m.limbs.size(); ++i)
    if (d.q[i].size() != static_cast<std::size_t>(d.work->limbs[i].freedoms)) return false;
  return true;
}

std::string task_text(const Machine& m, const std::vector<double>& task) {
  std::string s;
  for (std::size_t i = 0; i < m.task.size(); ++i) {
    const auto& t = m.task[i];
    if (!s.empty()) s += ", ";
    s += t.angular ? fmt::format("{} = {:.6g} deg", t.name, task[i] / units::deg)
                   : fmt::format("{} = {:.6g} mm", t.name, task[i]);
  }
  return s;
}

/// Singular unless every limb keeps its home ranks (all twists, passive twists + 1 for the
/// actuated joint). Uses the twists of the last linearise().
/// Keeps each limb's wrench system (the rank test's QR gives it) for vsi().
bool check_ranks(const Machine& m, PoseData& d, Work& w, const std::vector<double>& task) {
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const LimbLayout& lay = w.limbs[i];
    WrenchBasis& wb = w.wrenches[i];
    wrench_basis(w.T.middleCols(lay.offset, lay.freedoms), lay.actuated_col, d.p, w.L, wb);
    const int ra = wb.rank_all, rp = wb.rank_passive;
    if (ra != lay.rank_all) {
      d.status = PoseStatus::singular;
      d.message = fmt::format(
          "pose {} is singular: the joint twists of limb {} have rank {} here and {} at home (its constraint "
          "wrench system changes)",
          task_text(m, task), m.limbs[i].name, ra, lay.rank_all);
      return false;
    }
    if (lay.actuated_col >= 0 && rp != ra - 1) {
      d.status = PoseStatus::singular;
      d.message = fmt::format(
          "pose {} is singular: the actuated joint {} of limb {} moves within the span of its passive joints "
          "(no actuation wrench)",
          task_text(m, task), m.limbs[i].joints[static_cast<std::size_t>(m.limbs[i].actuated)].name,
          m.limbs[i].name);
      return false;
    }
  }
  return true;
}

/// After the continuation failed: Newton from the last accepted configuration at the target,
/// without the stall test. A limb at full stretch or fold makes the closure Jacobian lose rank
/// at the solution, where Newton converges only linearly and stalls near round-off above the
/// tolerance (residual ~1e-11 mm): the loops close, the pose is a boundary singularity, not
/// unreachable. Returns true (status singular, message naming the limb) when the residual gets
/// below max(1e3 tolerance, 1e-10 L) and a limb's joint twists are within a relative singular
/// value of 1e-3 of losing rank there (measured: 4e-8 for the 3-RRR of tests/data at full stretch).
bool boundary_singular(const Machine& m, PoseData& d, Work& w, const std::vector<double>& task,
                       const ClosureOptions& opt) {
  w.theta = w.theta_acc;
  d.pose = w.pose_acc;
  for (std::size_t i = 0; i < task.size(); ++i)
    if (m.task[i].pose_index >= 0) d.pose(m.task[i].pose_index) = task[i];
  double r = linearise(m, d, w), best = r;
  // at a boundary the residual falls linearly (about halving per step); beyond it, it stalls at
  // the least-squares residual: stop after 4 steps without a 10 % gain
  for (int it = 0, stalled = 0; it < 3 * opt.max_iterations && std::isfinite(r) && r >= opt.tolerance && stalled < 4;
       ++it) {
    if (!solve_step(w)) break;
    if ((w.dx.cwiseProduct(w.unit_scale)).cwiseAbs().maxCoeff() > 0.5 * w.L) break;
    apply_step(m, d, w);
    r = linearise(m, d, w);
    if (!(r < 10 * best)) break;
    stalled = r < 0.9 * best ? 0 : stalled + 1;
    best = std::min(best, r);
  }
  const double tol = std::max(1e3 * opt.tolerance, 1e-10 * w.L);
  if (!(best < tol)) return false;
  // the limb whose twists are nearest to losing rank (smallest relative singular value)
  using Scaled = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxLimbFreedoms, 6>;
  double worst = INFINITY;
  std::size_t limb = 0;
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const LimbLayout& lay = w.limbs[i];
    if (lay.rank_all == 0) continue;
    Scaled A(lay.freedoms, 6);
    for (int k = 0; k < lay.freedoms; ++k) A.row(k) = rank_column(w.T.col(lay.offset + k), d.p, w.L).transpose();
    const Eigen::JacobiSVD<Scaled> svd(A);
    const auto& sv = svd.singularValues();
    const double ratio = sv(lay.rank_all - 1) / std::max(sv(0), 1e-300);
    if (ratio < worst) {
      worst = ratio;
      limb = i;
    }
  }
  // the loops close only where a limb's twists lose rank: a boundary. (A closure that only
  // converged slowly with every limb regular stays unreachable, as before.)
  if (!(worst < 1e-3)) return false;
  d.status = PoseStatus::singular;
  d.message = fmt::format("pose {} is singular: limb {} is at full stretch or fold (a boundary singularity of the "
                          "workspace: the loops close, residual {:.2g} mm, but its joint twists lose rank; relative "
                          "singular value {:.2g})",
                          task_text(m, task), m.limbs[limb].name, best, worst);
  return true;
}

/// The value text of one joint freedom in file units.
std::string value_text(double v, bool angular) {
  return angular ? fmt::format("{:.6g} deg", v / units::deg) : fmt::format("{:.6g} mm", v);
}
std::string interval_text(double lo, double hi, bool angular) {
  return angular ? fmt::format("[{:.6g}, {:.6g}] deg", lo / units::deg, hi / units::deg)
                 : fmt::format("[{:.6g}, {:.6g}] mm", lo, hi);
}

/// Joint J (values v, d.q layout) against its limits: -1 when inside, else the freedom (0, 1)
/// outside (S: 0), with its value in `value` (internal units; S: the cone angle).
int outside_limits(const Joint& J, const double* v, double& value) {
  const JointLimits& l = J.limits;
  if (!l.present) return -1;
  switch (J.type) {
    case JointType::R:
    case JointType::P:
      value = (J.actuated ? J.offset : 0.0) + v[0];
      return value < l.min[0] || value > l.max[0] ? 0 : -1;
    case JointType::U:
    case JointType::C:
      for (int k = 0; k < 2; ++k)
        if (v[k] < l.min[static_cast<std::size_t>(k)] || v[k] > l.max[static_cast<std::size_t>(k)]) {
          value = v[k];
          return k;
        }
      return -1;
    case JointType::S: {
      // the angle between the axis carried by the link before (G a) and after (G Rs a)
      const Vec3 a = exp_so3(Vec3(v[0], v[1], v[2])) * l.axis;
      value = std::atan2(l.axis.cross(a).norm(), l.axis.dot(a));
      return value > l.cone ? 0 : -1;
    }
  }
  return -1;
}

/// Status limit (and its message) unless every limb and head joint is inside its limits.
bool check_limits(const Machine& m, PoseData& d, const std::vector<double>& task) {
  auto report = [&](const Joint& J, const std::string& owner, int k, double value) {
    const JointLimits& l = J.limits;
    std::string what;
    switch (J.type) {
      case JointType::R: what = fmt::format("angle {}", value_text(value, true)); break;
      case JointType::P: what = fmt::format("{} {}", J.actuated ? "actuator value" : "slide", value_text(value, false)); break;
      case JointType::U: what = fmt::format("angle {} = {}", k + 1, value_text(value, true)); break;
      case JointType::C: what = k == 0 ? fmt::format("angle {}", value_text(value, true))
                                       : fmt::format("slide {}", value_text(value, false)); break;
      case JointType::S: what = fmt::format("cone angle {}", value_text(value, true)); break;
    }
    const auto ku = static_cast<std::size_t>(k);
    const std::string lim = J.type == JointType::S
                                ? fmt::format("at most {:.6g} deg", l.cone / units::deg)
                                : interval_text(l.min[ku], l.max[ku], J.type == JointType::R || J.type == JointType::U ||
                                                                          (J.type == JointType::C && k == 0));
    d.status = PoseStatus::limit;
    d.message = fmt::format("pose {} is outside the joint limits: joint {} ({}) of {} has {}, its limits {}{}",
                            task_text(m, task), J.name, to_string(J.type), owner, what, lim,
                            J.place.str().empty() ? "" : fmt::format(" ({})", J.place.str()));
  };
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const double* v = d.q[i].data();
    for (const auto& J : m.limbs[i].joints) {
      double value = 0;
      const int k = outside_limits(J, v, value);
      if (k >= 0) {
        report(J, "limb " + m.limbs[i].name, k, value);
        return false;
      }
      v += freedoms(J.type);
    }
  }
  for (std::size_t j = 0; j < m.head.joints.size() && j < d.head.size(); ++j) {
    const Joint& J = m.head.joints[j];
    // head joints (R, P) are set directly by their task values: the reported value
    const double value = d.head[j];
    if (J.limits.present && (value < J.limits.min[0] || value > J.limits.max[0])) {
      report(J, "the head", 0, value);
      return false;
    }
  }
  return true;
}

/// The closure tolerance used for a machine whose coordinates are of size `scale` (mm: its
/// length plus the distance of the platform origin from the base origin at home): the given
/// tolerance (1e-11 mm by default) between 100 mm and 2.8 m, where it lies between 16 eps and
/// 1e-13 of the scale, and clamped to those relative bounds outside, so that a machine scaled by
/// s closes to the same relative residual: never below what rounding of its coordinates allows
/// (1e-11 mm on a 300 m machine is below eps times its size, and every pose but home was
/// unreachable), never coarser than 1e-13 of its size (1e-11 mm on a 1 um machine is 1e-5 of it).
/// Every gallery machine (400 mm .. 2.1 m) is in the band: unchanged there.
double closure_tolerance(double tolerance, double scale) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  return std::min(std::max(tolerance, 16 * eps * scale), 1e-13 * scale);
}

/// False (status unreachable, the message naming the limb farthest beyond its bound) when a limb
/// of R, U and S joints (after any slides at the base) cannot span the target by its link lengths
/// (LimbReach), beyond them by 1e-6 L: there no configuration closes its loop, and the
/// continuation would only fail (its least-squares residual stays near that excess, far above
/// boundary_singular()'s threshold). Nothing of the configuration is changed; no allocation
/// unless the pose is refused.
bool within_reach(const Machine& m, PoseData& d, const Work& w, const std::vector<double>& task) {
  Vec6 target = d.pose;
  for (std::size_t i = 0; i < task.size(); ++i)
    if (m.task[i].pose_index >= 0) target(m.task[i].pose_index) = task[i];
  const double slack = 1e-6 * w.L;
  bool have_motion = false;
  Mat3 Rm = Mat3::Identity();  // the platform's rotation from home at the target (whole pose)
  // the limb farthest beyond its bound (the message names it), its distance and whether too far
  int worst = -1;
  double worst_excess = 0, worst_dist = 0;
  bool worst_far = false;
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const LimbReach& r = w.limbs[i].reach;
    if (!r.bounded) continue;
    Vec3 v;  // the chain's end less its first point (whole, or its known components)
    if (r.whole_pose) {
      if (!have_motion) {
        Rm = platform_rotation(m, target.tail<3>()) * w.R_home.transpose();
        have_motion = true;
      }
      v = Vec3(target.head<3>() + Rm * (r.end_home - w.p_home)) - r.base;
    } else {
      for (int k = 0; k < 3; ++k) v(k) = r.axis[static_cast<std::size_t>(k)] ? target(k) - r.base(k) : 0.0;
    }
    // from the line or plane the chain's first point slides on (the nearest of its points)
    for (int q = 0; q < r.n_span; ++q)
      v -= r.span[static_cast<std::size_t>(q)].dot(v) * r.span[static_cast<std::size_t>(q)];
    const double dist = v.norm();
    const double beyond = dist - r.sum;                                                       // > 0: too far
    const double within = r.whole_pose && r.first == 0 ? 2 * r.longest - r.sum - dist : 0.0;  // > 0: too near
    const double excess = std::max(beyond, within);
    if (excess > slack && excess > worst_excess) {
      worst = static_cast<int>(i);
      worst_excess = excess;
      worst_dist = dist;
      worst_far = beyond >= within;
    }
  }
  if (worst < 0) return true;
  d.status = PoseStatus::unreachable;
  const LimbReach& r = w.limbs[static_cast<std::size_t>(worst)].reach;
  const auto& joints = m.limbs[static_cast<std::size_t>(worst)].joints;
  const auto& J0 = joints[static_cast<std::size_t>(r.first)];
  const std::string from = r.first == 0 ? "its joint " + J0.name
                                        : fmt::format("the {} its joint {} slides {}", r.n_span == 2 ? "plane" : "line",
                                                      J0.name, r.n_span == 2 ? "in" : "along");
  d.message = fmt::format(
      "pose {} is unreachable: the limbs cannot meet the platform (limb {} would have to span {}{:.6g} mm from {} "
      "to {}, {} its links {}, {:.6g} mm)",
      task_text(m, task), m.limbs[static_cast<std::size_t>(worst)].name, r.whole_pose ? "" : "at least ", worst_dist,
      from, r.whole_pose ? "its joint " + joints.back().name : std::string("the platform origin"),
      worst_far ? "more than" : "less than", worst_far ? "reach" : "fold to",
      worst_far ? r.sum : 2 * r.longest - r.sum);
  return false;
}

}  // namespace

// long-function: the closure's one path in order (checks, predictor, continuation with step
// halving, fallback from home, limits, ranks) over one workspace whose continuation state every
// step reads and writes.
PoseStatus close_loops(const Machine& m, const std::vector<double>& task, PoseData& d, const ClosureOptions& opt) {
  if (task.size() != m.task.size())
    throw InvalidInput(fmt::format("close_loops: {} task values given, machine {} has {} task coordinates",
                                   task.size(), m.name, m.task.size()));
  for (std::size_t i = 0; i < task.size(); ++i)
    if (!std::isfinite(task[i]))  // (no eager message: close_loops must not allocate)
      throw InvalidInput(fmt::format("close_loops: task coordinate {} is not finite", m.task[i].name));
  if (!sized_for(m, d)) reset_to_home(m, d);
  Work& w = *d.work;
  ClosureOptions opt_scaled = opt;
  opt_scaled.tolerance = closure_tolerance(opt.tolerance, w.L + w.p_home.norm());
  d.iterations = 0;
  d.walks = 0;
  for (std::size_t i = 0; i < task.size(); ++i)
    if (m.task[i].head_joint >= 0) d.head[static_cast<std::size_t>(m.task[i].head_joint)] = task[i];

  if (opt.reach_check && !within_reach(m, d, w, task)) {
    w.solved = false;
    return d.status;
  }

  load_theta(m, d, w);
  for (std::size_t i = 0; i < task.size(); ++i)
    if (m.task[i].pose_index >= 0) w.task_start(static_cast<Eigen::Index>(i)) = d.pose(m.task[i].pose_index);
  w.theta_start = w.theta;
  w.theta_acc = w.theta;
  w.pose_start = d.pose;
  w.pose_acc = d.pose;

  // predictor: when the start is the last converged configuration and the target continues the
  // line of the last task values (as along a map row), Newton's first attempt starts from the
  // polynomial extrapolation of the last configurations, through as many of the last kHistory
  // (degree up to 4) as lie on that line in order with steps of comparable length, else from
  // the linear one through the last two. Along a map row of 401 points the degree-4 prediction
  // is within about 1e-7 mm (the quadratic one 1e-4 mm): one Newton step then closes the loops
  // to well below the tolerance, certainly so by its size (step_closes()), and the limbs are
  // walked once a pose. A failed attempt falls back to the start as before.
  w.solved = false;
  if (w.n_converged >= 2 && w.theta == w.theta_hist[0] && d.pose == w.pose_hist[0]) {
    // node positions along the line in units of the last step: s_0 = 0 (last), s_1 = -1, ...
    const auto& t0 = w.task_hist[0];
    double aa = 0, ab = 0, bb = 0;
    for (std::size_t i = 0; i < task.size(); ++i) {
      if (m.task[i].pose_index < 0) continue;
      const auto k = static_cast<Eigen::Index>(i);
      const double a = t0(k) - w.task_hist[1](k), b = task[i] - t0(k);
      aa += a * a;
      ab += a * b;
      bb += b * b;
    }
    const double lambda = aa > 0 ? ab / aa : 0;
    const bool collinear = aa > 0 && bb - lambda * ab <= 1e-12 * bb;  // |b - lambda a|^2 small
    if (collinear && lambda > 0 && lambda <= 2) {
      std::array<double, Work::kHistory> node{};
      node[1] = -1;
      int n = 2;
      for (; n < w.n_converged; ++n) {
        // the step from node n to node n - 1, in units of the last: mu (> 0 in line and the same way)
        double ac = 0, cc = 0;
        for (std::size_t i = 0; i < task.size(); ++i) {
          if (m.task[i].pose_index < 0) continue;
          const auto k = static_cast<Eigen::Index>(i);
          const double a = t0(k) - w.task_hist[1](k);
          const double c = w.task_hist[static_cast<std::size_t>(n - 1)](k) - w.task_hist[static_cast<std::size_t>(n)](k);
          ac += a * c;
          cc += c * c;
        }
        const double mu = ac / aa;
        if (!(cc > 0 && cc - mu * ac <= 1e-12 * cc && mu >= 0.5 && mu <= 2)) break;
        node[static_cast<std::size_t>(n)] = node[static_cast<std::size_t>(n - 1)] - mu;
      }
      // Lagrange weights of the nodes at lambda
      std::array<double, Work::kHistory> l{};
      for (int i = 0; i < n; ++i) {
        double li = 1;
        for (int j = 0; j < n; ++j)
          if (j != i) {
            const auto iu = static_cast<std::size_t>(i), ju = static_cast<std::size_t>(j);
            li *= (lambda - node[ju]) / (node[iu] - node[ju]);
          }
        l[static_cast<std::size_t>(i)] = li;
      }
      w.theta = l[0] * w.theta_hist[0];
      for (int i = 1; i < n; ++i) w.theta += l[static_cast<std::size_t>(i)] * w.theta_hist[static_cast<std::size_t>(i)];
      for (int f = 0; f < w.n_free; ++f) {
        const int idx = w.free_index[static_cast<std::size_t>(f)];
        double v = 0;
        for (int i = 0; i < n; ++i) v += l[static_cast<std::size_t>(i)] * w.pose_hist[static_cast<std::size_t>(i)](idx);
        d.pose(idx) = v;
      }
    }
  }

  // continuation s: 0 -> 1 from the start task values to the target, step h halved on failure
  double s = 0, h = 1;
  const double h_min = std::ldexp(1.0, -opt.max_halvings);
  const int max_attempts = 64 * (opt.max_halvings + 1);
  bool ok = true;
  for (int attempt = 0; s < 1; ++attempt) {
    const double s_try = std::min(1.0, s + h);
    for (std::size_t i = 0; i < task.size(); ++i) {
      const int pi = m.task[i].pose_index;
      if (pi < 0) continue;
      const double t0 = w.task_start(static_cast<Eigen::Index>(i));
      d.pose(pi) = s_try == 1.0 ? task[i] : t0 + s_try * (task[i] - t0);
    }
    if (newton(m, d, w, opt_scaled)) {
      s = s_try;
      w.theta_acc = w.theta;
      w.pose_acc = d.pose;
      h = std::min(1.0, 2 * h);
      continue;
    }
    w.theta = w.theta_acc;
    d.pose = w.pose_acc;
    h *= 0.5;
    if (h < h_min || attempt + 1 >= max_attempts) {
      ok = false;
      break;
    }
  }

  if (!ok) {
    // the limb with the largest residual of the last failed Newton attempt (before the polish
    // of boundary_singular() moves the least-squares residual elsewhere)
    Eigen::Index worst = 0;
    w.limb_residual.maxCoeff(&worst);
    const double worst_r = w.limb_residual(worst);
    if (boundary_singular(m, d, w, task, opt_scaled)) {
      w.theta = w.theta_start;
      d.pose = w.pose_start;
      d.p = d.pose.head<3>();
      d.R = platform_rotation(m, d.pose.tail<3>());
      return d.status;
    }
    d.status = PoseStatus::unreachable;
    d.message = fmt::format(
        "pose {} is unreachable: the limbs cannot meet the platform (loop closure followed the assembly from the "
        "start {:.4g} % of the way; largest closure residual {:.3g} mm in limb {})",
        task_text(m, task), 100.0 * s, worst_r, m.limbs[static_cast<std::size_t>(worst)].name);
    w.theta = w.theta_start;
    d.pose = w.pose_start;
    d.p = d.pose.head<3>();
    d.R = platform_rotation(m, d.pose.tail<3>());
    return d.status;
  }
  store_theta(m, d, w);
  // the history one place older (swaps: no allocation), this configuration the last
  std::rotate(w.theta_hist.rbegin(), w.theta_hist.rbegin() + 1, w.theta_hist.rend());
  std::rotate(w.pose_hist.rbegin(), w.pose_hist.rbegin() + 1, w.pose_hist.rend());
  std::rotate(w.task_hist.rbegin(), w.task_hist.rbegin() + 1, w.task_hist.rend());
  w.theta_hist[0] = w.theta;
  w.pose_hist[0] = d.pose;
  for (std::size_t i = 0; i < task.size(); ++i) w.task_hist[0](static_cast<Eigen::Index>(i)) = task[i];
  w.n_converged = std::min(Work::kHistory, w.n_converged + 1);
  d.status = PoseStatus::ok;
  d.message.clear();
  // a pose that closes outside the joint limits is not reachable (before the singularity test:
  // such a pose cannot be reached at all)
  if (!check_limits(m, d, task)) return d.status;
  // w.T holds the twists of the converged configuration (the last linearise())
  if (check_ranks(m, d, w, task)) {
    w.solved = true;
    w.solved_pose = d.pose;
    w.solved_p = d.p;
    w.solved_R = d.R;
  }
  return d.status;
}

PoseData solve_pose(const Machine& m, const std::vector<double>& task, const ClosureOptions& opt) {
  PoseData d;
  reset_to_home(m, d);
  if (close_loops(m, task, d, opt) != PoseStatus::ok) throw PoseError(d.status, d.message);
  return d;
}

}  // namespace pkm::mechanism
