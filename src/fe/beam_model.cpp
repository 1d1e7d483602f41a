#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "motion.hpp"
#include "pkm/core/error.hpp"
#include "pkm/fe/model.hpp"

namespace pkm::fe {

const char* to_string(Coupling c) { return c == Coupling::rigid ? "rigid" : "distributing"; }
const char* to_string(Mesh m) { return m == Mesh::coarse ? "coarse" : m == Mesh::medium ? "medium" : "fine"; }
Coupling parse_coupling(const std::string& s) {
  if (s == "rigid") return Coupling::rigid;
  if (s == "distributing") return Coupling::distributing;
  throw InvalidInput(fmt::format("--coupling: expected rigid or distributing, got '{}'", s));
}
Mesh parse_mesh(const std::string& s) {
  if (s == "coarse") return Mesh::coarse;
  if (s == "medium") return Mesh::medium;
  if (s == "fine") return Mesh::fine;
  throw InvalidInput(fmt::format("--mesh: expected coarse, medium or fine, got '{}'", s));
}

std::vector<Vec6> check_wrenches(const Vec6& W_o) {
  std::vector<Vec6> w;
  for (int k = 0; k < 6; ++k) w.push_back(Vec6::Unit(k));
  w.push_back(W_o);
  return w;
}

void add_wrench_steps(Deck& d, const std::vector<Vec6>& wrenches) {
  static const char* names[6] = {"unit force Fx = 1 N at o",      "unit force Fy = 1 N at o",
                                 "unit force Fz = 1 N at o",      "unit moment Mx = 1 N*mm about o",
                                 "unit moment My = 1 N*mm about o", "unit moment Mz = 1 N*mm about o"};
  for (std::size_t s = 0; s < wrenches.size(); ++s) {
    std::vector<Load> loads;
    for (int k = 0; k < 6; ++k) {
      const double v = wrenches[s](k);
      if (v == 0) continue;
      loads.push_back({k < 3 ? d.platform_translation_node : d.platform_rotation_node, k % 3 + 1, v});
    }
    d.steps.push_back(std::move(loads));
    d.step_names.push_back(s < 6 && wrenches.size() == 7 ? names[s] : fmt::format("wrench {}", s + 1));
  }
  if (wrenches.size() == 7) d.step_names.back() = "the user's wrench at o";
}

namespace {

struct SegmentNodes {
  int start = 0, end = 0;
};

SegmentNodes add_beam_segment(Deck& d, const beam::Segment& seg, const std::string& where) {
  seg.section.validate(where);
  seg.material.validate(where);
  const double L = seg.length();
  require(std::isfinite(L) && L > 0, fmt::format("{}: segment has zero length", where));
  const Mat3 F = seg.local_frame();
  const Vec3 mid = 0.5 * (seg.p0 + seg.p1);
  // ccx 2.20's U1 element has a sign error in its bending plane (axis, e3) (its s(3,9) is
  // +12 EI/L^3): only the plane (axis, e2) is right. So each span is two U1 elements in
  // parallel, one per principal plane, each with I22 = 1e-9 I11 and half the area.
  BeamSection S;
  S.A = 0.5 * seg.section.A;
  S.shear_factor = 1e8;
  S.E = seg.material.E;
  S.nu = seg.material.poisson();
  // ccx's U1 twists with G (I11 + I22); a smaller torsion constant J (any non-circular section)
  // adds the remaining torsion compliance as a spring on the middle node's twist jump.
  const double Ip = seg.section.Ix + seg.section.Iy;
  double torsion_spring = 0;  // 0: no twist jump
  if (seg.section.J < (1.0 - 1e-12) * Ip) {
    torsion_spring = 1.0 / (L / (seg.material.G * seg.section.J) - L / (seg.material.G * Ip));
  } else if (seg.section.J > (1.0 + 1e-12) * Ip) {
    const double G_eff = seg.material.G * seg.section.J / Ip;
    S.nu = S.E / (2.0 * G_eff) - 1.0;
    require(S.nu > -1.0, fmt::format("{}: torsion constant J = {} mm^4 is too large for the U1 beam of ccx", where,
                                     seg.section.J));
  }
  BeamSection Sx = S, Sy = S;
  Sx.e2 = F.col(0);  // bends with displacements along local x: about local y
  Sx.I11 = seg.section.Iy;
  Sx.I22 = 1e-9 * seg.section.Iy;
  Sy.e2 = F.col(1);  // bends with displacements along local y: about local x
  Sy.I11 = seg.section.Ix;
  Sy.I22 = 1e-9 * seg.section.Ix;
  d.sections.push_back(Sx);
  d.sections.push_back(Sy);
  const int sec = static_cast<int>(d.sections.size()) - 2;
  const int a = d.add_node(seg.p0), m1 = d.add_node(mid), m2 = d.add_node(mid), b = d.add_node(seg.p1);
  // auxiliary node: DOFs 1, 2 = shear jump along local x, y (mm); DOF 3 = twist jump (rad)
  const int q = d.add_node(mid);
  for (int k = 0; k < 2; ++k) {
    d.beams.push_back({a, m1, sec + k});
    d.beams.push_back({m2, b, sec + k});
  }
  d.springs.push_back({q, 1, seg.material.G * seg.section.Asx / L});
  d.springs.push_back({q, 2, seg.material.G * seg.section.Asy / L});
  if (torsion_spring > 0)
    d.springs.push_back({q, 3, torsion_spring});
  else
    d.fixed.emplace_back(q, 3);
  for (int k = 0; k < 3; ++k) {
    d.add_equation({{m2, k + 1, 1.0}, {m1, k + 1, -1.0}, {q, 1, -F(k, 0)}, {q, 2, -F(k, 1)}});
    if (torsion_spring > 0)
      d.add_equation({{m2, k + 4, 1.0}, {m1, k + 4, -1.0}, {q, 3, -F(k, 2)}});
    else
      d.add_equation({{m2, k + 4, 1.0}, {m1, k + 4, -1.0}});
  }
  return {a, b};
}

}  // namespace

Deck beam_deck(const std::vector<stiffness::Limb>& limbs, const Vec3& o) {
  require(!limbs.empty(), "fe: the machine has no limbs");
  require(o.allFinite(), "fe: the platform origin o is not finite");
  Deck d;
  d.title = "pkm fe-check: beam model (U1 Euler-Bernoulli + shear springs), rigid platform, kinematic joints";
  d.platform_translation_node = d.add_node(o);
  d.platform_rotation_node = d.add_node(o);
  const detail::Motion platform = detail::platform_motion(d, o);
  const detail::Motion ground{};
  for (const auto& limb : limbs) {
    const std::string where = "limb " + limb.name;
    require(!limb.segments.empty() || !limb.springs.empty(),
            fmt::format("fe: {} has neither an elastic segment nor an actuator spring", where));
    // chain: ground | actuator springs | junction 0 | segment 1 | junction 1 | ... | junction n |
    // platform. The springs sit at the base end: anything rigid in series gives the same limb
    // compliance (small motions: the chain's twists add).
    const auto chain = limb.joint_chain();
    const std::size_t nseg = limb.segments.size();
    const detail::Motion sprung = detail::through_springs(d, ground, limb);
    const detail::Motion base = detail::through_junction(d, sprung, chain.front(), where, 0, nseg);
    if (nseg == 0) {
      detail::attach_rigid_limb(d, base, platform, platform, "fe: " + where);
      continue;
    }
    const detail::Motion tip = detail::through_junction(d, platform, chain.back(), where, nseg, nseg);
    int prev_end = 0;
    for (std::size_t s = 0; s < nseg; ++s) {
      const auto nodes = add_beam_segment(d, limb.segments[s], fmt::format("{} segment {}", where, s + 1));
      if (s == 0) {
        detail::attach_translations(d, nodes.start, base);
        detail::attach_rotations(d, nodes.start, base);
      } else {
        // the previous segment's end node (a rigid body with that node's motion), then the
        // passive joints of the junction between the two segments
        detail::Motion link;
        link.translation_node = prev_end;
        link.translation_point = d.nodes[static_cast<std::size_t>(prev_end - 1)];
        for (int k = 0; k < 3; ++k)
          link.terms.push_back({prev_end, k + 4, Vec3::Unit(k), link.translation_point, Vec3::Zero()});
        const detail::Motion next = detail::through_junction(d, link, chain[s], where, s, nseg);
        detail::attach_translations(d, nodes.start, next);
        detail::attach_rotations(d, nodes.start, next);
      }
      prev_end = nodes.end;
    }
    detail::attach_translations(d, prev_end, tip);
    detail::attach_rotations(d, prev_end, tip);
  }
  d.print_nodes.resize(d.nodes.size());
  std::iota(d.print_nodes.begin(), d.print_nodes.end(), 1);
  return d;
}

}  // namespace pkm::fe
