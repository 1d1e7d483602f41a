#pragma once
// Random valid format-1 machines whose limbs have a passive joint between two elastic segments
// (an "elbow"), written as YAML text like tests/mechanism/random_machines.hpp:
//  - planar 3-RRR: revolute drives at the base, passive R elbows, passive R on the platform;
//  - spatial 3-RRS: revolute drives at the base, passive R elbows parallel to them, S on the
//    platform (the 3-RPS with its P replaced by an elbow);
//  - 6-R*XY: a revolute drive with a crank, an elbow X and a platform joint Y, per leg one of
//    U-S, S-U, C-S (the C's axis at right angles to the rod, so the drive still moves it) or
//    S-S (the rod's spin about its axis is an idle freedom).
// Sections, materials and drive springs are random; each machine comes from its own seed.
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mechanism/random_machines.hpp"

namespace pkm::test {

enum class ElbowFamily { rrr3_planar, rrs3, rxy6 };
inline const char* to_string(ElbowFamily f) {
  return f == ElbowFamily::rrr3_planar ? "planar 3-RRR" : f == ElbowFamily::rrs3 ? "3-RRS" : "6-R(US|SU|CS|SS)";
}

struct ElbowMachine {
  ElbowFamily family = ElbowFamily::rrr3_planar;
  std::uint32_t seed = 0;
  std::string yaml;
  std::vector<double> task_home, task_span;  ///< internal units, task order
  std::string describe() const { return fmt::format("{} seed {}; file:\n{}", to_string(family), seed, yaml); }
  mechanism::Machine load() const {
    return io::parse_format1(yaml, fmt::format("random-{}-{}.yaml", to_string(family), seed));
  }
};

namespace elbow_detail {
using random_detail::num;
using random_detail::uniform;
using random_detail::vec;

/// Sometimes (1 in 3) a lumped spring on a revolute drive, N*mm/rad.
inline std::string revolute_spring(std::mt19937& g) {
  if (uniform(g, 0, 1) > 1.0 / 3) return "";
  return ", stiffness: " + num(std::pow(10.0, uniform(g, 8.0, 10.0)));
}
/// A unit vector at right angles to `e`, at a random angle about it.
inline Vec3 normal_to(std::mt19937& g, const Vec3& e) {
  const Vec3 n1 = e.unitOrthogonal(), n2 = e.cross(n1);
  const double t = uniform(g, -M_PI, M_PI);
  return std::cos(t) * n1 + std::sin(t) * n2;
}
inline std::string segments(std::mt19937& g, const std::string& a, const std::string& b, const std::string& c,
                            double d) {
  return fmt::format("    segments:\n      - {{from: {}, to: {}, section: {}, material: {}}}\n"
                     "      - {{from: {}, to: {}, section: {}, material: {}}}\n",
                     a, b, random_detail::section(g, d), random_detail::material(g), b, c,
                     random_detail::section(g, 0.8 * d), random_detail::material(g));
}
}  // namespace elbow_detail

/// Planar 3-RRR (all axes along z, platform in z = 0): base joints on radius rb, platform
/// joints on radius rp, each elbow beside the mid-point of its limb (either side).
inline ElbowMachine random_rrr3_planar(std::uint32_t seed) {
  using namespace elbow_detail;
  std::mt19937 g(seed);
  ElbowMachine r;
  r.family = ElbowFamily::rrr3_planar;
  r.seed = seed;
  const double rb = uniform(g, 250, 500), rp = uniform(g, 0.2, 0.4) * rb, d = uniform(g, 0.05, 0.1) * rb;
  const auto phi = random_detail::leg_angles(g, 15);
  std::string s = random_detail::header("random planar 3-RRR", "");
  s += "pose:\n  rotation: [[a, x], [b, y], [c, z]]\n  task: [x, y, c]\n";
  s += "home: {x: 0, y: 0, z: 0, a: 0, b: 0, c: 0}\n";
  s += fmt::format("point: [{}, {}, 0]\nlimbs:\n", num(uniform(g, -0.3, 0.3) * rp), num(uniform(g, -0.3, 0.3) * rp));
  for (int i = 1; i <= 3; ++i) {
    const double t = phi[static_cast<std::size_t>(i - 1)] * units::deg, tp = t + uniform(g, -20, 20) * units::deg;
    const Vec3 B = rb * Vec3(std::cos(t), std::sin(t), 0), A = rp * Vec3(std::cos(tp), std::sin(tp), 0);
    const Vec3 n = Vec3::UnitZ().cross(A - B).normalized();
    const double side = uniform(g, 0, 1) < 0.5 ? -1.0 : 1.0;
    const Vec3 E = 0.5 * (A + B) + side * uniform(g, 0.25, 0.5) * (A - B).norm() * n;
    s += fmt::format("  - name: leg{}\n    joints:\n", i);
    s += fmt::format("      - {{name: B{}, type: R, at: {}, axis: [0, 0, 1], actuated: true{}}}\n", i, vec(B),
                     revolute_spring(g));
    s += fmt::format("      - {{name: E{}, type: R, at: {}, axis: [0, 0, 1]}}\n", i, vec(E));
    s += fmt::format("      - {{name: A{}, type: R, at: {}, axis: [0, 0, 1]}}\n", i, vec(A));
    s += segments(g, fmt::format("B{}", i), fmt::format("E{}", i), fmt::format("A{}", i), d);
  }
  r.yaml = s;
  r.task_home = {0, 0, 0};
  r.task_span = {0.05 * rp, 0.05 * rp, 4 * units::deg};
  return r;
}

/// Spatial 3-RRS: base R on radius rb with tangential axes (actuated), elbow R parallel to it
/// beside the mid-point of the leg in its vertical plane, S on radius rp at height h.
inline ElbowMachine random_rrs3(std::uint32_t seed) {
  using namespace elbow_detail;
  std::mt19937 g(seed);
  ElbowMachine r;
  r.family = ElbowFamily::rrs3;
  r.seed = seed;
  const double rb = uniform(g, 150, 400), rp = uniform(g, 0.3, 0.8) * rb, h = uniform(g, 0.8, 1.6) * rb;
  const double d = uniform(g, 0.06, 0.12) * rb;
  const auto phi = random_detail::leg_angles(g, 15);
  std::string s = random_detail::header("random 3-RRS", "");
  s += "pose:\n  rotation: [[a, x], [b, y], [c, z]]\n  task: [z, a, b]\n";
  s += fmt::format("home: {{x: 0, y: 0, z: {}, a: 0, b: 0, c: 0}}\n", num(h));
  s += fmt::format("point: [0, 0, {}]\nlimbs:\n", num(uniform(g, -0.3, 0.3) * h));
  for (int i = 1; i <= 3; ++i) {
    const double t = phi[static_cast<std::size_t>(i - 1)] * units::deg;
    const Vec3 u(std::cos(t), std::sin(t), 0), tang(-std::sin(t), std::cos(t), 0);
    const Vec3 B = rb * u, A = rp * u + Vec3(0, 0, h);
    const Vec3 n = tang.cross(A - B).normalized();  // in the leg's vertical plane
    const double side = uniform(g, 0, 1) < 0.5 ? -1.0 : 1.0;
    const Vec3 E = 0.5 * (A + B) + side * uniform(g, 0.25, 0.45) * (A - B).norm() * n;
    s += fmt::format("  - name: leg{}\n    joints:\n", i);
    s += fmt::format("      - {{name: B{}, type: R, at: {}, axis: {}, actuated: true{}}}\n", i, vec(B), vec(tang),
                     revolute_spring(g));
    s += fmt::format("      - {{name: E{}, type: R, at: {}, axis: {}}}\n", i, vec(E), vec(tang));
    s += fmt::format("      - {{name: A{}, type: S, at: {}}}\n", i, vec(A));
    s += segments(g, fmt::format("B{}", i), fmt::format("E{}", i), fmt::format("A{}", i), d);
  }
  r.yaml = s;
  r.task_home = {h, 0, 0};
  r.task_span = {0.05 * h, 4 * units::deg, 4 * units::deg};
  return r;
}

/// 6-R*XY on a semi-regular hexapod layout (tests/mechanism/random_machines.hpp): a revolute
/// drive at b_i with a horizontal tangential axis, a radial crank to the elbow c_i, a rod to the
/// platform joint; per leg U-S, S-U, C-S or S-S (U axes and the C axis at right angles to the
/// rod).
inline ElbowMachine random_rxy6(std::uint32_t seed) {
  using namespace elbow_detail;
  std::mt19937 g(seed);
  ElbowMachine r;
  r.family = ElbowFamily::rxy6;
  r.seed = seed;
  const double rb = uniform(g, 250, 500);
  const UpsGeometry G = ups_geometry(rb, uniform(g, 0.4, 0.7) * rb, uniform(g, 8, 25), uniform(g, 8, 25),
                                     uniform(g, 0.8, 1.5) * rb);
  const double lc = uniform(g, 0.2, 0.4) * rb, d = uniform(g, 0.05, 0.1) * rb;
  std::string s = random_detail::header("random 6-RXY", "");
  s += "pose:\n  rotation: [[a, x], [b, y], [c, z]]\n  task: [x, y, z, a, b, c]\n";
  s += fmt::format("home: {{x: 0, y: 0, z: {}, a: 0, b: 0, c: 0}}\n", num(G.z0));
  s += fmt::format("point: [0, 0, {}]\nlimbs:\n", num(uniform(g, -0.2, 0.4) * G.z0));
  for (int i = 0; i < 6; ++i) {
    const Vec3 u = Vec3(G.b[i].x(), G.b[i].y(), 0).normalized(), tang = Vec3::UnitZ().cross(u);
    const Vec3 B = G.b[i], C = B + lc * u, A = G.a_P[i] + Vec3(0, 0, G.z0);
    const Vec3 e = (A - C).normalized();
    const int kind = std::uniform_int_distribution<int>(0, 3)(g);  // 0: U-S, 1: S-U, 2: C-S, 3: S-S
    const Vec3 a1 = normal_to(g, e), a2 = e.cross(a1);
    s += fmt::format("  - name: leg{}\n    joints:\n", i + 1);
    s += fmt::format("      - {{name: B{}, type: R, at: {}, axis: {}, actuated: true{}}}\n", i + 1, vec(B), vec(tang),
                     revolute_spring(g));
    if (kind == 0) {
      s += fmt::format("      - {{name: E{}, type: U, at: {}, axes: [{}, {}]}}\n", i + 1, vec(C), vec(a1), vec(a2));
      s += fmt::format("      - {{name: A{}, type: S, at: {}}}\n", i + 1, vec(A));
    } else if (kind == 1) {
      s += fmt::format("      - {{name: E{}, type: S, at: {}}}\n", i + 1, vec(C));
      s += fmt::format("      - {{name: A{}, type: U, at: {}, axes: [{}, {}]}}\n", i + 1, vec(A), vec(a1), vec(a2));
    } else if (kind == 2) {
      s += fmt::format("      - {{name: E{}, type: C, at: {}, axis: {}}}\n", i + 1, vec(C), vec(a1));
      s += fmt::format("      - {{name: A{}, type: S, at: {}}}\n", i + 1, vec(A));
    } else {
      s += fmt::format("      - {{name: E{}, type: S, at: {}}}\n", i + 1, vec(C));
      s += fmt::format("      - {{name: A{}, type: S, at: {}}}\n", i + 1, vec(A));
    }
    s += segments(g, fmt::format("B{}", i + 1), fmt::format("E{}", i + 1), fmt::format("A{}", i + 1), d);
  }
  r.yaml = s;
  r.task_home = {0, 0, G.z0, 0, 0, 0};
  const double lin = 0.03 * G.a_P[0].norm(), ang = 3 * units::deg;
  r.task_span = {lin, lin, 0.03 * G.z0, ang, ang, ang};
  return r;
}

inline ElbowMachine random_elbow_machine(ElbowFamily f, std::uint32_t seed) {
  return f == ElbowFamily::rrr3_planar ? random_rrr3_planar(seed)
         : f == ElbowFamily::rrs3      ? random_rrs3(seed)
                                       : random_rxy6(seed);
}

inline std::vector<double> random_task(const ElbowMachine& r, std::mt19937& g) {
  std::vector<double> t = r.task_home;
  for (std::size_t k = 0; k < t.size(); ++k) t[k] += r.task_span[k] * random_detail::uniform(g, -1, 1);
  return t;
}

}  // namespace pkm::test
