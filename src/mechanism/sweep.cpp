// The VSI of a closed pose without allocation: per limb the fixed-size wrench basis, the
// strain-energy compliance of its segments plus the actuator spring, K_O += W C^-1 W^T.
#include "pkm/mechanism/sweep.hpp"

#include <Eigen/Cholesky>

#include "pkm/beam/segment.hpp"
#include "pkm/stiffness/fixed.hpp"
#include "wrench_system.hpp"

namespace pkm::mechanism {

PoseStatus vsi(const Machine& m, PoseData& d, const Vec6& W_o, double& kappa) {
  if (d.status != PoseStatus::ok || !d.work) return d.status;
  const PoseData::Work& w = *d.work;
  using Compliance = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  using Transposed = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6>;
  Mat6 K_O = Mat6::Zero();
  const Mat3 R_platform = d.R * w.R_home.transpose();
  LimbState s;
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const Limb& L = m.limbs[i];
    limb_state(m, static_cast<int>(i), d.q[i].data(), d.p, w.L, s);
    if (s.rank_all != w.limbs[i].rank_all || !s.actuation_ok) return PoseStatus::singular;
    const auto k = s.W_O.cols();
    if (k == 0) continue;
    Compliance C = Compliance::Zero(k, k);
    for (const auto& sg : L.segments) {
      beam::Segment b;
      b.p0 = sg.from.joint >= 0 ? s.frames[static_cast<std::size_t>(sg.from.joint)].point
                                : Vec3(d.p + d.R * sg.from.platform_point);
      b.p1 = sg.to.joint >= 0 ? s.frames[static_cast<std::size_t>(sg.to.joint)].point
                              : Vec3(d.p + d.R * sg.to.platform_point);
      const double len = b.length();
      if (!(len > 1e-9 * w.L)) return PoseStatus::singular;
      // the section's y turned with its link; any normal for an axisymmetric section
      b.x_hint = sg.oriented() ? section_y(sg, s, R_platform) : Vec3((b.p1 - b.p0).unitOrthogonal());
      const auto G = beam::cantilever_compliance(len, beam::section_compliance(sg.section, sg.material));
      C += beam::segment_compliance(b.p0, b.local_frame(), G, s.W_O);
    }
    const bool spring = L.actuated >= 0 && L.joints[static_cast<std::size_t>(L.actuated)].stiffness > 0;
    if (spring) {
      const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> a = s.W_O.transpose() * s.T.col(s.actuated_col);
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
    Transposed B = s.W_O.transpose();
    llt.matrixL().solveInPlace(B);
    K_O.noalias() += B.transpose() * B;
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
