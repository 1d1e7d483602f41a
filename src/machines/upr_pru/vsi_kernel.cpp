#include "pkm/machines/upr_pru/vsi_kernel.hpp"

#include <cmath>

namespace pkm::machines::upr_pru {

VsiKernel::VsiKernel(const Model& m, const Vec6& W_o)
    : m_(m),
      W_o_(W_o),
      H_upr_(beam::section_compliance(m.upr_section, m.upr_material)),
      H_pru_(beam::section_compliance(m.pru_section, m.pru_material)) {}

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
  beam::Segment s;
  s.p0 = B3;
  s.p1 = A3;
  s.x_hint = Vec3::UnitY();
  row.K_pru.setZero();
  if (!stiffness::add_limb_stiffness_lower<3>(s, s.local_frame(), H_pru_, W, row.K_pru)) row.status = PoseStatus::singular;
}

PoseStatus VsiKernel::vsi(const VsiRow& row, double gamma, double& kappa) const {
  if (row.status != PoseStatus::ok) return row.status;
  if (!(std::abs(gamma) < 0.5 * M_PI)) return PoseStatus::unreachable;
  const double cg = std::cos(gamma), sg = std::sin(gamma);
  // R e_y = (sb sg, cg, cb sg): A_1,2 = o +- l1 R e_y
  const Vec3 v(row.sb * sg, cg, row.cb * sg);
  Mat6 K = row.K_pru;
  for (int i = 0; i < 2; ++i) {
    const double sign = i == 0 ? 1.0 : -1.0;
    const Vec3 A = row.o + sign * m_.l1 * v;
    const Vec3 B(0, sign * m_.l2, 0);
    const Vec3 e = (A - B).normalized();
    Mat6K<3> W;
    W.col(0) << e, B.cross(e);
    W.col(1) << row.u, B.cross(row.u);
    W.col(2) << Vec3::Zero(), row.n;
    beam::Segment s;
    s.p0 = B;
    s.p1 = A;
    // local frame: y along u (exactly normal to the limb), z along the limb
    Mat3 F;
    F << row.u.cross(e), row.u, e;
    if (!stiffness::add_limb_stiffness_lower<3>(s, F, H_upr_, W, K)) return PoseStatus::singular;
  }
  return stiffness::vsi_from_lower(K, row.W_O, kappa);
}

}  // namespace pkm::machines::upr_pru
