#pragma once
// Generic machines written by hand in C++ for the mechanism tests: the spec's 3-RPS example,
// the 2-UPR-PRU of seed 000, and a 6-UPS Stewart-Gough platform with rigid legs.
#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "pkm/machines/upr_pru/model.hpp"
#include "pkm/mechanism/model.hpp"

namespace pkm::test {

inline mechanism::Joint joint(const std::string& name, mechanism::JointType type, const Vec3& at, const Vec3& axis,
                              const Vec3& axis2 = Vec3::UnitX()) {
  mechanism::Joint j;
  j.name = name;
  j.type = type;
  j.at = at;
  j.axis = axis.normalized();
  j.axis2 = axis2.normalized();
  return j;
}
inline mechanism::Joint actuated(mechanism::Joint j, double offset, double stiffness = 0) {
  j.actuated = true;
  j.offset = offset;
  j.stiffness = stiffness;
  return j;
}
inline mechanism::Segment segment(int from, int to, double d, double E, double G) {
  mechanism::Segment s;
  s.from.joint = from;
  s.to.joint = to;
  s.section = beam::Section::solid_circle(d);
  s.material = {E, G};
  return s;
}
inline mechanism::TaskCoordinate task(const std::string& name, int pose_index) {
  mechanism::TaskCoordinate t;
  t.name = name;
  t.pose_index = pose_index;
  t.angular = pose_index >= 3;
  return t;
}
inline void set_actuated(mechanism::Limb& l) {
  for (std::size_t j = 0; j < l.joints.size(); ++j)
    if (l.joints[j].actuated) l.actuated = static_cast<int>(j);
}

/// The 3-RPS of the format spec (examples/3rps-demo.yaml), parameters as there.
inline mechanism::Machine rps3(double rb = 200, double rp = 100, double h = 300, double d = 30) {
  using mechanism::JointType;
  mechanism::Machine m;
  m.name = "3-RPS demo";
  m.coordinate_names = {"x", "y", "z", "a", "b", "c"};
  m.rotation_axes = {0, 1, 2};
  m.task = {task("z", 2), task("a", 3), task("b", 4)};
  m.home << 0, 0, h, 0, 0, 0;
  const double c2 = std::cos(120 * M_PI / 180), s2 = std::sin(120 * M_PI / 180);
  const Vec3 dir[3] = {{1, 0, 0}, {c2, s2, 0}, {c2, -s2, 0}};   // radial
  const Vec3 tang[3] = {{0, 1, 0}, {-s2, c2, 0}, {s2, c2, 0}};  // R axes as in the file
  for (int i = 0; i < 3; ++i) {
    const std::string n = std::to_string(i + 1);
    mechanism::Limb l;
    l.name = "leg" + n;
    const Vec3 B = rb * dir[i], A = rp * dir[i] + Vec3(0, 0, h);
    l.joints = {joint("R" + n, JointType::R, B, tang[i]),
                actuated(joint("P" + n, JointType::P, Vec3::Zero(), A - B), std::hypot(rb - rp, h)),
                joint("S" + n, JointType::S, A, Vec3::UnitZ())};
    l.segments = {segment(0, 2, d, 210000, 80000)};
    set_actuated(l);
    m.limbs.push_back(l);
  }
  return m;
}

/// The 2-UPR-PRU of seed 000 (z down; R = R_y(beta) R_x(gamma); task [beta, gamma, z]).
inline mechanism::Machine upr_pru(const machines::upr_pru::Model& md = machines::upr_pru::Model::table1(),
                                  double z = 400) {
  using mechanism::JointType;
  mechanism::Machine m;
  m.name = "2-UPR-PRU";
  m.coordinate_names = {"x", "y", "z", "beta", "gamma", "alpha"};
  m.rotation_axes = {1, 0, 2};
  m.task = {task("beta", 3), task("gamma", 4), task("z", 2)};
  m.home << 0, 0, z, 0, 0, 0;
  const Vec3 X = Vec3::UnitX(), Y = Vec3::UnitY();
  for (int i = 0; i < 2; ++i) {
    const double sg = i == 0 ? 1 : -1;
    const Vec3 B(0, sg * md.l2, 0), A(0, sg * md.l1, z);
    const std::string n = std::to_string(i + 1);
    mechanism::Limb l;
    l.name = "UPR" + n;
    l.joints = {joint("U" + n, JointType::U, B, Y, X),
                actuated(joint("P" + n, JointType::P, Vec3::Zero(), A - B), (A - B).norm()),
                joint("R" + n, JointType::R, A, X)};
    l.segments = {segment(0, 2, md.upr_section.d, md.upr_material.E, md.upr_material.G)};
    set_actuated(l);
    m.limbs.push_back(l);
  }
  const double q3 = std::sqrt(md.l * md.l - z * z) + md.l3;
  mechanism::Limb l;
  l.name = "PRU";
  l.joints = {actuated(joint("P3", JointType::P, Vec3::Zero(), -X), q3), joint("R3", JointType::R, Vec3(-q3, 0, 0), Y),
              joint("U3", JointType::U, Vec3(-md.l3, 0, z), Y, X)};
  l.segments = {segment(1, 2, md.pru_section.d, md.pru_material.E, md.pru_material.G)};
  set_actuated(l);
  m.limbs.push_back(l);
  return m;
}

/// A 6-UPS Stewart-Gough platform with rigid legs and lumped actuator springs k (N/mm):
/// base joints on a circle of radius 300, platform joints on radius 150, height 400.
struct Stewart {
  Vec3 b[6], a_P[6];  ///< base points (B) and platform points (platform frame), mm
  double height = 400, k = 1e5;
};
inline Stewart stewart_geometry() {
  Stewart s;
  for (int i = 0; i < 6; ++i) {
    const double tb = (i / 2) * 2 * M_PI / 3 + (i % 2 ? 0.25 : -0.25);
    const double tp = (i / 2) * 2 * M_PI / 3 + (i % 2 ? 0.8 : -0.8);
    s.b[i] = Vec3(300 * std::cos(tb), 300 * std::sin(tb), 0);
    s.a_P[i] = Vec3(150 * std::cos(tp), 150 * std::sin(tp), 0);
  }
  return s;
}
inline mechanism::Machine stewart(const Stewart& s) {
  using mechanism::JointType;
  mechanism::Machine m;
  m.name = "6-UPS";
  m.coordinate_names = {"x", "y", "z", "a", "b", "c"};
  m.rotation_axes = {0, 1, 2};
  m.task = {task("x", 0), task("y", 1), task("z", 2), task("a", 3), task("b", 4), task("c", 5)};
  m.home << 0, 0, s.height, 0, 0, 0;
  for (int i = 0; i < 6; ++i) {
    const std::string n = std::to_string(i + 1);
    const Vec3 A = s.a_P[i] + Vec3(0, 0, s.height);
    const Vec3 e = (A - s.b[i]).normalized();
    const Vec3 a1 = e.cross(Vec3::UnitZ()).normalized(), a2 = e.cross(a1);
    mechanism::Limb l;
    l.name = "leg" + n;
    l.joints = {joint("U" + n, JointType::U, s.b[i], a1, a2),
                actuated(joint("P" + n, JointType::P, Vec3::Zero(), e), (A - s.b[i]).norm(), s.k),
                joint("S" + n, JointType::S, A, Vec3::UnitZ())};
    set_actuated(l);
    m.limbs.push_back(l);
  }
  return m;
}

/// The machine with every segment given a section with two bending axes (a rectangle, a box and
/// a general {A, Iy, Iz, J} in turn) whose y at home is the normal part of `hint` rotated by
/// 40 deg per segment about the segment. `legs`: first add a segment from the first joint to
/// the last to every limb that has none (the Stewart's rigid legs). Home angles must be zero.
inline mechanism::Machine oriented(mechanism::Machine m, bool legs = false, const Vec3& hint = Vec3(0.2, 0.3, 1.0)) {
  int n = 0;
  for (auto& l : m.limbs) {
    if (legs && l.segments.empty()) l.segments = {segment(0, static_cast<int>(l.joints.size()) - 1, 30, 210000, 80000)};
    for (auto& sg : l.segments) {
      const auto point = [&](const mechanism::SegmentEnd& e) {
        return e.joint >= 0 ? l.joints[static_cast<std::size_t>(e.joint)].at : Vec3(m.home.head<3>() + e.platform_point);
      };
      const Vec3 x = (point(sg.to) - point(sg.from)).normalized();
      const Vec3 y0 = (hint - hint.dot(x) * x).normalized();
      sg.y = Eigen::AngleAxisd(0.7 * n, x) * y0;
      if (n % 3 == 0) {
        sg.section = beam::Section::rectangle(36, 20);
      } else if (n % 3 == 1) {
        sg.section = beam::Section::box(44, 30, 3);
      } else {
        sg.section = beam::Section();
        sg.section.A = 500, sg.section.Ix = 9000, sg.section.Iy = 31000, sg.section.J = 6000;
        sg.section.Asx = 420, sg.section.Asy = 260;
      }
      ++n;
    }
  }
  return m;
}

}  // namespace pkm::test
