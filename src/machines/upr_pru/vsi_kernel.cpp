#include "pkm/machines/upr_pru/vsi_kernel.hpp"

#include <cmath>

namespace pkm::machines::upr_pru {

VsiKernel::VsiKernel(const Model& m, const Vec6& W_o)
    : m_(m),
      W_o_(W_o),
      H_upr_(beam::section_compliance(m.upr_section, m.upr_material)),
      G_pru_(beam::cantilever_compliance(m.l, beam::section_compliance(m.pru_section, m.pru_material))) {}

void VsiKernel::prepare_row(double beta, double z, VsiRow& row) const {
  row.beta = beta;
  row.z = z;
  row.cb = std::cos(beta);
  row.sb = std::sin(beta);
  row.status = PoseStatus::ok;
  const double h = z + m_.l3 * row.sb;
  const double r2 = m_.l * m_.l - h * h;
  if (!(row.cb > 1e-9) || !(r2 > 0)) {
    row.status = PoseStatus::unreachable;
    return;
  }
  row.o = Vec3(z * row.sb / row.cb, 0, z);
  row.u = Vec3(row.cb, 0, -row.sb);
  row.n = Vec3(row.sb, 0, row.cb);
  row.W_O = spatial::transport_wrench(W_o_, row.o, Vec3::Zero());
  // PRU limb (eq. 12 corrected, eq. 3)
  const double q3 = std::sqrt(r2) + m_.l3 * row.cb - z * row.sb / row.cb;
  const Vec3 A3 = row.o - m_.l3 * row.u;
  const Vec3 B3(-q3, 0, 0);
  Mat6K<3> W;
  W.col(0) = spatial::line_force(A3 - B3, B3);
  W.col(1) = spatial::line_force(Vec3::UnitY(), A3);
  W.col(2) = spatial::couple(row.n);
  const Vec3 e = (A3 - B3) / m_.l;
  Mat3 F;  // x along the R axis y, z along the limb
  F << Vec3::UnitY(), e.cross(Vec3::UnitY()), e;
  row.K_pru.setZero();
  if (!stiffness::add_limb_stiffness_lower<3>(B3, F, G_pru_, W, row.K_pru)) row.status = PoseStatus::singular;
}

PoseStatus VsiKernel::vsi(const VsiRow& row, double gamma, double cg, double sg, double& kappa) const {
  Mat6 K;
  const PoseStatus s = stiffness_lower(row, gamma, cg, sg, K);
  if (s != PoseStatus::ok) return s;
  return stiffness::vsi_from_lower(K, row.W_O, kappa);
}

PoseStatus VsiKernel::compliance_at_o(const VsiRow& row, double gamma, Mat6& C_o) const {
  Mat6 K;
  PoseStatus s = stiffness_lower(row, gamma, std::cos(gamma), std::sin(gamma), K);
  if (s != PoseStatus::ok) return s;
  const Eigen::LLT<Mat6, Eigen::Lower> llt(K);
  if (llt.info() != Eigen::Success) return PoseStatus::singular;
  for (int i = 0; i < 6; ++i)
    if (!(llt.matrixLLT()(i, i) * llt.matrixLLT()(i, i) > stiffness::singular_tolerance * K(i, i)))
      return PoseStatus::singular;
  // C_o = X^T C_O X with X the wrench transport o -> O: [I 0; [o]x I]
  const Mat6 X = spatial::wrench_transport(row.o, Vec3::Zero());
  Mat6 XC = X;  // solve K Y = X  =>  Y = C_O X
  llt.solveInPlace(XC);
  C_o.noalias() = X.transpose() * XC;
  return PoseStatus::ok;
}

bool VsiKernel::add_upr_limb_lower(const VsiRow& row, double cg, double sg, int limb, Mat6& K) const {
  // R e_y = (sb sg, cg, cb sg): A_1,2 = o +- l1 R e_y
  const double sign = limb == 0 ? 1.0 : -1.0;
  const Vec3 A = row.o + (sign * m_.l1) * Vec3(row.sb * sg, cg, row.cb * sg);
  const Vec3 B(0, sign * m_.l2, 0);
  const Vec3 d = A - B;
  const double q = d.norm();
  const Vec3 e = d / q;
  Mat6K<3> W;
  W.col(0) << e, B.cross(e);
  W.col(1) << row.u, B.cross(row.u);
  W.col(2) << Vec3::Zero(), row.n;
  // local frame: y along u (exactly normal to the limb), z along the limb
  Mat3 F;
  F << row.u.cross(e), row.u, e;
  return stiffness::add_limb_stiffness_lower<3>(B, F, beam::cantilever_compliance(q, H_upr_), W, K);
}

PoseStatus VsiKernel::stiffness_lower(const VsiRow& row, double gamma, double cg, double sg, Mat6& K) const {
  if (row.status != PoseStatus::ok) return row.status;
  if (!(std::abs(gamma) < 0.5 * M_PI)) return PoseStatus::unreachable;
  K = row.K_pru;
  for (int i = 0; i < 2; ++i)
    if (!add_upr_limb_lower(row, cg, sg, i, K)) return PoseStatus::singular;
  return PoseStatus::ok;
}

const Mat6& mirror_y_signs() {
  // S K S with S = diag(1, -1, 1, -1, 1, -1): the reflection y -> -y of a wrench [f; m]
  // (m is a pseudo-vector), i.e. entry (i, j) times s_i s_j.
  static const Mat6 signs = [] {
    Vec6 s;
    s << 1, -1, 1, -1, 1, -1;
    return Mat6(s * s.transpose());
  }();
  return signs;
}

}  // namespace pkm::machines::upr_pru
