#pragma once
// Private to src/mechanism: a limb's joint twists at one configuration and its wrench systems
// (constraint wrenches reciprocal to all twists, the actuation wrench reciprocal to the passive
// ones), computed about a point c with lengths scaled by L so the rank tests are unit-free.
// Fixed-size and allocation-free (used per pose by sweeps).
#include <array>

#include "pkm/spatial/screw.hpp"
#include "work.hpp"

namespace pkm::mechanism {

/// The wrench system of a limb from its joint twists T about O (6 x n, the actuated one at
/// column actuated_col, or -1): the rank tests are done about c (mm) with lengths scaled by L
/// (mm). Constraint wrenches are scaled to unit force, or unit couple when they have no force.
/// One fixed-size QR when the twists are certainly independent (at most six), two SVD null
/// spaces otherwise. Allocation-free.
void wrench_basis(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& T, int actuated_col,
                  const Vec3& c, double L, WrenchBasis& out);

/// One limb at one configuration.
struct LimbState : WrenchBasis {
  LimbTwists T;                                   ///< joint twists about O, 6 x freedoms
  std::array<JointFrame, kMaxLimbFreedoms> frames;  ///< per joint
  std::array<Mat3, kMaxLimbFreedoms> link_R;        ///< per joint: rotation from home of the link after it
  std::array<int, kMaxLimbFreedoms> col{};          ///< first freedom of each joint
  int actuated_col = -1;
};

/// The section's y of an oriented segment at the current configuration (B, not normalised):
/// its home y turned by the link after its `from` joint, or by the platform's rotation from
/// home `R_platform` (d.R R_home^T) for a platform point.
inline Vec3 section_y(const Segment& sg, const LimbState& s, const Mat3& R_platform) {
  return sg.from.joint >= 0 ? Vec3(s.link_R[static_cast<std::size_t>(sg.from.joint)] * sg.y) : Vec3(R_platform * sg.y);
}

/// Twists, frames and wrench basis of limb `i` at the joint values v (d.q layout), about O;
/// the rank tests are done about c (mm) with lengths scaled by L (mm). Constraint wrenches are
/// scaled to unit force, or unit couple when they have no force.
void limb_state(const Machine& m, int i, const double* v, const Vec3& c, double L, LimbState& s);

}  // namespace pkm::mechanism
