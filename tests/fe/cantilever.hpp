#pragma once
// A clamped steel cantilever p0 -> p1 as a one-limb "machine" for the FE tests: no passive joint,
// so the limb carries every wrench (W_O = I) and the platform is the beam tip; `x_hint` is the
// beam's x hint (the section's y is its part normal to the axis).
#include <vector>

#include "pkm/beam/segment.hpp"
#include "pkm/stiffness/limb.hpp"

namespace pkm::test {

inline std::vector<stiffness::Limb> cantilever(const Vec3& p0, const Vec3& p1, const Vec3& x_hint,
                                               const beam::Section& s) {
  stiffness::Limb L;
  L.name = "cantilever";
  L.W_O = Mat6::Identity();
  beam::Segment seg;
  seg.p0 = p0;
  seg.p1 = p1;
  seg.x_hint = x_hint;
  seg.section = s;
  seg.material = {210000.0, 80000.0};
  L.segments = {seg};
  L.base_joint = {"clamp", p0, {}, {}};
  L.tip_joint = {"clamp", p1, {}, {}};
  return {L};
}

}  // namespace pkm::test
