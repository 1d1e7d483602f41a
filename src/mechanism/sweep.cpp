// The VSI of a closed pose without allocation: per limb the fixed-size wrench basis, the
// strain-energy compliance of its segments plus the actuator spring, K_O += W C^-1 W^T.
// After close_loops() the joint frames, twists and wrench bases of the converged configuration
// are in PoseData::Work (one limb walk and one QR per limb for the closure's rank test and the
// VSI); a configuration set otherwise is walked again here.
#include "pkm/mechanism/sweep.hpp"

#include <Eigen/Cholesky>

#include "pkm/beam/segment.hpp"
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

/// K_O += W C^-1 W^T for one limb (lower triangle); the status (ok or singular).
PoseStatus add_limb(const Limb& L, const PoseData& d, const PoseData::Work& w, const JointFrame* frames,
                    const Mat3* link_R, const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& T,
                    int actuated_col, const WrenchBasis& wb, const Mat3& R_platform, Mat6& K_O) {
  using Compliance = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  using Transposed = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6>;
  const auto k = wb.W_O.cols();
  if (k == 0) return PoseStatus::ok;
  Compliance C = Compliance::Zero(k, k);
  for (const auto& sg : L.segments) {
    beam::Segment b;
    b.p0 = sg.from.joint >= 0 ? frames[sg.from.joint].point : Vec3(d.p + d.R * sg.from.platform_point);
    b.p1 = sg.to.joint >= 0 ? frames[sg.to.joint].point : Vec3(d.p + d.R * sg.to.platform_point);
    const double len = b.length();
    if (!(len > 1e-9 * w.L)) return PoseStatus::singular;
    // the section's y turned with its link; any normal for an axisymmetric section
    b.x_hint = sg.oriented() ? (sg.from.joint >= 0 ? Vec3(link_R[sg.from.joint] * sg.y) : Vec3(R_platform * sg.y))
                             : Vec3((b.p1 - b.p0).unitOrthogonal());
    const auto G = beam::cantilever_compliance(len, beam::section_compliance(sg.section, sg.material));
    C += beam::segment_compliance(b.p0, b.local_frame(), G, wb.W_O);
  }
  const bool spring = L.actuated >= 0 && L.joints[static_cast<std::size_t>(L.actuated)].stiffness > 0;
  if (spring) {
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> a = wb.W_O.transpose() * T.col(actuated_col);
    C += a * a.transpose() / L.joints[static_cast<std::size_t>(L.actuated)].stiffness;
  }
  if (L.segments.empty() && !spring) return PoseStatus::singular;
  const Eigen::LLT<Compliance> llt(C);
  if (llt.info() != Eigen::Success) return PoseStatus::singular;
  for (Eigen::Index j = 0; j < k; ++j) {
    const double l = llt.matrixLLT()(j, j);
    if (!(l * l > stiffness::singular_tolerance * C(j, j))) return PoseStatus::singular;
  }
  // W C^-1 W^T = B^T B with L B = W^T
  Transposed B = wb.W_O.transpose();
  llt.matrixL().solveInPlace(B);
  K_O.noalias() += B.transpose() * B;
  return PoseStatus::ok;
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
      const PoseStatus s = add_limb(m.limbs[i], d, w, &w.frames[jo], &w.link_R[jo],
                                    w.T.middleCols(lay.offset, lay.freedoms), lay.actuated_col, wb, R_platform, K_O);
      if (s != PoseStatus::ok) return s;
    }
  } else {
    LimbState s;
    for (std::size_t i = 0; i < m.limbs.size(); ++i) {
      limb_state(m, static_cast<int>(i), d.q[i].data(), d.p, w.L, s);
      if (s.rank_all != w.limbs[i].rank_all || !s.actuation_ok) return PoseStatus::singular;
      const PoseStatus st =
          add_limb(m.limbs[i], d, w, s.frames.data(), s.link_R.data(), s.T, s.actuated_col, s, R_platform, K_O);
      if (st != PoseStatus::ok) return st;
    }
  }
  const Vec3 o = reference_point(m, d);
  const Vec6 W_O = spatial::transport_wrench(W_o, o, Vec3::Zero());
  const PoseStatus s_vsi = stiffness::vsi_from_lower(K_O, W_O, kappa);
  if (s_vsi != PoseStatus::ok) return s_vsi;
  // ill-conditioned (the same test as the single pose): eigenvalue span at o, and the
  // deformation under W_o against the small-displacement range (kappa is kept)
  const Mat6 K = K_O.selfadjointView<Eigen::Lower>();
  const Eigen::LLT<Mat6> llt(K);
  const Vec6 D_o = spatial::wrench_transport(o, Vec3::Zero()).transpose() * llt.solve(W_O);
  return stiffness::conditioning_status(stiffness::conditioning(K, o).span, D_o, w.L);
}

}  // namespace pkm::mechanism
