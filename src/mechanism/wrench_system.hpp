#pragma once
// Private to src/mechanism: a limb's joint twists at one configuration and its wrench systems
// (constraint wrenches reciprocal to all twists, the actuation wrench reciprocal to the passive
// ones), computed about a point c with lengths scaled by L so the rank tests are unit-free.
// Fixed-size and allocation-free (used per pose by sweeps).
#include <array>

#include "pkm/spatial/screw.hpp"
#include "work.hpp"

namespace pkm::mechanism {

/// One limb at one configuration.
struct LimbState {
  LimbTwists T;                                   ///< joint twists about O, 6 x freedoms
  std::array<JointFrame, kMaxLimbFreedoms> frames;  ///< per joint
  std::array<Mat3, kMaxLimbFreedoms> link_R;        ///< per joint: rotation from home of the link after it
  std::array<int, kMaxLimbFreedoms> col{};          ///< first freedom of each joint
  int actuated_col = -1;
  spatial::ScrewSet W_O;  ///< [actuation wrench (unit work on the actuated twist); constraint wrenches]
  int n_act = 0;          ///< 1 if W_O starts with an actuation wrench
  int rank_all = 0, rank_passive = 0;
  bool actuation_ok = true;  ///< false when the actuated twist lies in the span of the passive ones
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
