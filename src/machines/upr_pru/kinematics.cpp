#include "pkm/machines/upr_pru/kinematics.hpp"

#include <cmath>
#include <fmt/format.h>

#include "pkm/core/units.hpp"

namespace pkm::machines::upr_pru {

void validate_pose(const Pose& p) {
  require(std::isfinite(p.beta), "pose: beta is not a finite angle");
  require(std::isfinite(p.gamma), "pose: gamma is not a finite angle");
  require(std::isfinite(p.z), "pose: z is not a finite height");
}

Kinematics inverse_kinematics(const Model& m, const Pose& p) {
  Kinematics k;
  const double cb = std::cos(p.beta), sb = std::sin(p.beta);
  const double cg = std::cos(p.gamma), sg = std::sin(p.gamma);
  if (!(cb > 1e-9) || !(std::abs(p.gamma) < 0.5 * M_PI)) {
    k.status = PoseStatus::unreachable;
    return k;
  }
  // eq. 1: R = R_y(beta) R_u(gamma)
  k.R << cb, sb * sg, sb * cg, 0, cg, -sg, -sb, cb * sg, cb * cg;
  k.o = Vec3(p.z * sb / cb, 0.0, p.z);  // parasitic x_o = z_o tan(beta)
  k.A[0] = k.o + k.R * Vec3(0, m.l1, 0);
  k.A[1] = k.o + k.R * Vec3(0, -m.l1, 0);
  k.A[2] = k.o + k.R * Vec3(-m.l3, 0, 0);
  k.B[0] = Vec3(0, m.l2, 0);
  k.B[1] = Vec3(0, -m.l2, 0);
  // eq. 3
  const double h = p.z + m.l3 * sb;
  const double r2 = m.l * m.l - h * h;
  if (!(r2 > 0)) {
    k.status = PoseStatus::unreachable;
    return k;
  }
  k.q[0] = (k.A[0] - k.B[0]).norm();
  k.q[1] = (k.A[1] - k.B[1]).norm();
  k.q[2] = std::sqrt(r2) + m.l3 * cb - p.z * sb / cb;
  k.B[2] = Vec3(-k.q[2], 0, 0);
  if (!(k.q[0] > 0) || !(k.q[1] > 0)) k.status = PoseStatus::singular;
  return k;
}

Kinematics inverse_kinematics_checked(const Model& m, const Pose& p) {
  validate_pose(p);
  Kinematics k = inverse_kinematics(m, p);
  if (k.status == PoseStatus::unreachable)
    throw PoseError(PoseStatus::unreachable,
                    fmt::format("pose beta = {:.4g} deg, gamma = {:.4g} deg, z = {:.4g} mm is outside the workspace: "
                                "the PRU link (l = {} mm) cannot reach, it needs |z + l3 sin(beta)| = {:.4g} mm < l "
                                "and |beta|, |gamma| < 90 deg",
                                p.beta / units::deg, p.gamma / units::deg, p.z, m.l, std::abs(p.z + m.l3 * std::sin(p.beta))));
  if (k.status == PoseStatus::singular)
    throw PoseError(PoseStatus::singular, fmt::format("pose beta = {:.4g} deg, gamma = {:.4g} deg, z = {:.4g} mm: a UPR limb has zero length",
                                                      p.beta / units::deg, p.gamma / units::deg, p.z));
  return k;
}

}  // namespace pkm::machines::upr_pru
