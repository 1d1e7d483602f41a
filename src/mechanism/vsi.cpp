// The VSI of a closed pose without allocation: per limb the fixed-size wrench basis, the
// strain-energy compliance of its segments plus the actuator spring, K_O += W C^-1 W^T.
// After close_loops() the joint frames, twists and wrench bases of the converged configuration
// are in PoseData::Work (one limb walk and one QR per limb for the closure's rank test and the
// VSI); a configuration set otherwise is walked again here.
#include "pkm/mechanism/vsi.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "pkm/beam/segment.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/stiffness/fixed.hpp"
#include "wrench_system.hpp"

namespace pkm::mechanism {

namespace {

/// True when the joint data in `w` (close_loops(), converged) belong to the configuration of d.
bool solved_here(const PoseData& d, const PoseData::Work& w) {
  if (!w.solved || !(w.solved_pose == d.pose) || !(w.solved_p == d.p) || !(w.solved_R == d.R)) return false;
  for (std::size_t i = 0; i < w.limbs.size(); ++i) {
    const double* t = w.theta.data() + w.limbs[i].offset;
    const auto& q = d.q[i];
    for (std::size_t k = 0; k < q.size(); ++k)
      if (!(q[k] == t[k])) return false;
  }
  return true;
}

/// True when the eigenvalue span of K at o, scaled as stiffness::conditioning() scales it, is
/// certainly within half the ill-conditioned threshold, so its eigenvalues need not be computed:
/// with Ks = F F^T, lambda_max <= tr Ks and lambda_min >= 1 / |F^-1|_F^2 (a bound at most 36
/// times the span). False when inconclusive (then the eigenvalues decide, as before).
/// K_O = Lk Lk^T is given by its Cholesky factor (lower triangle of Lk): Ks = S Y^T K_O Y S, Y the
/// twist transport to o and S the scaling of the rotations, has the factor F = S Y^T Lk, so
/// |F^-1|_F^2 = |Lk^-1 Y^-T S^-1|_F^2 with Y^-T S^-1 = [I 0; [o]x l I] (no second factorisation).
bool span_bound_ok(const Mat6& K_O, const Mat6& Lk, const Vec3& o) {
  // the diagonal of Y^T K_O Y: its translational block is K_O's; a rotational column of Y is
  // [[o]x e_r; e_r]
  const Mat3 Ox = skew(o);
  const Mat6 K = K_O.selfadjointView<Eigen::Lower>();
  const double tt = K.block<3, 3>(0, 0).trace();
  double rr = 0;
  for (int r = 0; r < 3; ++r) {
    Vec6 y;
    y << Ox.col(r), Vec3::Unit(r);
    rr += y.dot(K * y);
  }
  double l = tt > 0 && rr > 0 ? std::sqrt(rr / tt) : 1.0;
  if (!(l > 0) || !std::isfinite(l)) l = 1.0;
  const double trace = tt + rr / (l * l);
  Mat6 Z = Mat6::Zero();
  Z.block<3, 3>(0, 0).setIdentity();
  Z.block<3, 3>(3, 0) = Ox;
  Z.block<3, 3>(3, 3) = l * Mat3::Identity();
  stiffness::lower_solve_in_place(Lk, Z);
  return trace * Z.squaredNorm() <= 0.5 * stiffness::ill_conditioned_span;
}

/// K_O += W C^-1 W^T for one limb (its lower triangle); the status (ok or singular). NW is the
/// number of wrenches of its basis, fixed at compile time (the products are NW wide, not six).
template <int NW>
PoseStatus add_limb_n(const Limb& L, const PoseData& d, const PoseData::Work& w, const JointFrame* frames,
                      const Mat3* link_R, const Vec6* segment_H,
                      const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& T, int actuated_col,
                      const WrenchBasis& wb, const Mat3& R_platform, Mat6& K_O) {
  using Basis = Eigen::Matrix<double, 6, NW>;
  using Square = Eigen::Matrix<double, NW, NW>;
  const Basis W = wb.W_O.leftCols<NW>();
  Square C = Square::Zero();
  for (std::size_t s = 0; s < L.segments.size(); ++s) {
    const Segment& sg = L.segments[s];
    beam::Segment b;
    b.p0 = sg.from.joint >= 0 ? frames[sg.from.joint].point : Vec3(d.p + d.R * sg.from.platform_point);
    b.p1 = sg.to.joint >= 0 ? frames[sg.to.joint].point : Vec3(d.p + d.R * sg.to.platform_point);
    const double len = b.length();
    if (!(len > 1e-9 * w.L)) return PoseStatus::singular;
    // the section's y turned with its link; any normal for an axisymmetric section
    b.x_hint = sg.oriented() ? (sg.from.joint >= 0 ? Vec3(link_R[sg.from.joint] * sg.y) : Vec3(R_platform * sg.y))
                             : Vec3((b.p1 - b.p0).unitOrthogonal());
    C.noalias() += beam::segment_compliance(b.p0, b.local_frame(), beam::cantilever_compliance(len, segment_H[s]), W);
  }
  const bool spring = L.actuated >= 0 && L.joints[static_cast<std::size_t>(L.actuated)].stiffness > 0;
  if (spring) {
    const Eigen::Matrix<double, NW, 1> a = W.transpose() * T.col(actuated_col);
    C.noalias() += a * a.transpose() / L.joints[static_cast<std::size_t>(L.actuated)].stiffness;
  }
  if (L.segments.empty() && !spring) return PoseStatus::singular;
  // C = L L^T (lower triangle of C, in place), every pivot positive and above
  // singular_tolerance C(j, j)
  double inv_pivot[NW];
  for (int j = 0; j < NW; ++j) {
    const double cjj = C(j, j);
    double dj = cjj;
    for (int i = 0; i < j; ++i) dj -= C(j, i) * C(j, i);
    if (!(dj > 0) || !(dj > stiffness::singular_tolerance * cjj)) return PoseStatus::singular;
    const double inv = 1.0 / std::sqrt(dj);
    inv_pivot[j] = inv;
    for (int r = j + 1; r < NW; ++r) {
      double s = C(r, j);
      for (int i = 0; i < j; ++i) s -= C(r, i) * C(j, i);
      C(r, j) = s * inv;
    }
  }
  // W C^-1 W^T = B^T B with L B = W^T
  Eigen::Matrix<double, NW, 6> B = W.transpose();
  for (int r = 0; r < NW; ++r) {
    for (int i = 0; i < r; ++i) B.row(r) -= C(r, i) * B.row(i);
    B.row(r) *= inv_pivot[r];
  }
  for (int b = 0; b < 6; ++b)
    for (int a = b; a < 6; ++a) K_O(a, b) += B.col(a).dot(B.col(b));
  return PoseStatus::ok;
}

/// add_limb_n() for the limb's number of wrenches (at most six; none: nothing to add).
template <typename... Args>
PoseStatus add_limb(const WrenchBasis& wb, Args&&... args) {
  return with_size(static_cast<int>(wb.W_O.cols()), [&](auto nw) {
    constexpr int NW = decltype(nw)::value;
    if constexpr (NW == Eigen::Dynamic) return PoseStatus::ok;  // (0 wrenches)
    else return add_limb_n<NW>(args...);
  });
}

}  // namespace

PoseStatus vsi(const Machine& m, PoseData& d, const Vec6& W_o, double& kappa) {
  if (d.status != PoseStatus::ok || !d.work) return d.status;
  const PoseData::Work& w = *d.work;
  Mat6 K_O = Mat6::Zero();
  const Mat3 R_platform = d.R * w.R_home.transpose();
  if (solved_here(d, w)) {
    for (std::size_t i = 0; i < m.limbs.size(); ++i) {
      const LimbLayout& lay = w.limbs[i];
      const WrenchBasis& wb = w.wrenches[i];
      if (wb.rank_all != lay.rank_all || !wb.actuation_ok) return PoseStatus::singular;
      const auto jo = static_cast<std::size_t>(lay.joint_offset);
      const PoseStatus s =
          add_limb(wb, m.limbs[i], d, w, &w.frames[jo], &w.link_R[jo], w.segment_H.data() + lay.segment_offset,
                   w.T.middleCols(lay.offset, lay.freedoms), lay.actuated_col, wb, R_platform, K_O);
      if (s != PoseStatus::ok) return s;
    }
  } else {
    LimbState s;
    for (std::size_t i = 0; i < m.limbs.size(); ++i) {
      limb_state(m, static_cast<int>(i), d.q[i].data(), d.p, w.L, s);
      if (s.rank_all != w.limbs[i].rank_all || !s.actuation_ok) return PoseStatus::singular;
      const PoseStatus st =
          add_limb(s, m.limbs[i], d, w, s.frames.data(), s.link_R.data(), w.segment_H.data() + w.limbs[i].segment_offset,
                   s.T, s.actuated_col, s, R_platform, K_O);
      if (st != PoseStatus::ok) return st;
    }
  }
  const Vec3 o = reference_point(m, d);
  const Vec6 W_O = spatial::transport_wrench(W_o, o, Vec3::Zero());
  // kappa = 1 / (W_O^T K_O^-1 W_O) by the fixed-size Cholesky of the lower triangle, with the
  // singularity test of evaluate() (stiffness::vsi_from_lower(), inlined to keep the factor)
  Mat6 Lk = K_O;
  if (!stiffness::cholesky_in_place(Lk)) return PoseStatus::singular;
  for (int i = 0; i < 6; ++i)
    if (!stiffness::pivot_ok(Lk, K_O, i)) return PoseStatus::singular;
  Vec6 y = W_O;
  stiffness::lower_solve_in_place(Lk, y);
  kappa = 1.0 / y.squaredNorm();
  // ill-conditioned (the same test as the single pose): eigenvalue span at o, and the
  // deformation under W_o against the small-displacement range (kappa is kept)
  for (int i = 5; i >= 0; --i) {  // D_O = L^-T y
    for (int k = i + 1; k < 6; ++k) y(i) -= Lk(k, i) * y(k);
    y(i) /= Lk(i, i);
  }
  const Vec6 D_o = spatial::wrench_transport(o, Vec3::Zero()).transpose() * y;
  const double span =
      span_bound_ok(K_O, Lk, o) ? 1.0 : stiffness::conditioning(K_O.selfadjointView<Eigen::Lower>(), o).span;
  return stiffness::conditioning_status(span, D_o, w.L);
}

}  // namespace pkm::mechanism
