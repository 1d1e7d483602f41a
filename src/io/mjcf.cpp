// io layer: outputs (result writers, above what they report; README layer table)
#include "pkm/io/mjcf.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <cmath>
#include <iterator>

#include "pkm/core/error.hpp"
#include "pkm/core/units.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/pose.hpp"

namespace pkm::io {

namespace mech = pkm::mechanism;

namespace {

constexpr double kM = 1e-3;  // mm -> m

std::string v3(const Vec3& v) { return fmt::format("{:.17g} {:.17g} {:.17g}", v.x(), v.y(), v.z()); }

/// XML-safe text of a name (the file's names are UTF-8; quotes and markup escaped).
std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  return o;
}

bool has_mass(const std::optional<mech::Body>& b) { return b && (b->mass > 0 || !b->inertia.isZero(0.0)); }

/// <inertial> of a body (internal units in), SI out; massless or point bodies padded.
std::string inertial(const std::optional<mech::Body>& b, const Vec3& fallback_com, const MjcfOptions& o) {
  double mass = o.point_mass;
  Vec3 com = fallback_com;
  Mat3 I = Mat3::Zero();
  if (has_mass(b)) {
    mass = std::max(b->mass / units::kg, o.point_mass);
    com = b->com;
    I = b->inertia / units::kg_m2;
  }
  I += o.point_inertia * Mat3::Identity();
  return fmt::format("<inertial pos=\"{}\" mass=\"{:.17g}\" fullinertia=\"{:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\"/>",
                     v3(com * kM), mass, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
}

/// The <joint> elements of one pkm joint (positions in m, B at home).
std::string joints_of(const mech::Joint& J) {
  const std::string pos = v3(J.at * kM), n = esc(J.name);
  const std::string arm = J.drive_inertia > 0
                              ? fmt::format(" armature=\"{:.17g}\"", J.drive_inertia / (J.type == mech::JointType::P ? units::kg : units::kg_m2))
                              : "";
  switch (J.type) {
    case mech::JointType::R:
      return fmt::format("<joint name=\"{}\" type=\"hinge\" pos=\"{}\" axis=\"{}\"{}/>", n, pos, v3(J.axis), arm);
    case mech::JointType::P:
      return fmt::format("<joint name=\"{}\" type=\"slide\" axis=\"{}\"{}/>", n, v3(J.axis), arm);
    case mech::JointType::U:
      return fmt::format("<joint name=\"{0}_1\" type=\"hinge\" pos=\"{1}\" axis=\"{2}\"/><joint name=\"{0}_2\" type=\"hinge\" pos=\"{1}\" axis=\"{3}\"/>",
                         n, pos, v3(J.axis), v3(J.axis2));
    case mech::JointType::S: return fmt::format("<joint name=\"{}\" type=\"ball\" pos=\"{}\"/>", n, pos);
    case mech::JointType::C:
      return fmt::format("<joint name=\"{0}_r\" type=\"hinge\" pos=\"{1}\" axis=\"{2}\"/><joint name=\"{0}_s\" type=\"slide\" axis=\"{2}\"/>",
                         n, pos, v3(J.axis));
  }
  return {};
}

}  // namespace

std::string mjcf_joint_name(const mech::Joint& j, int freedom) {
  switch (j.type) {
    case mech::JointType::U: return j.name + (freedom == 0 ? "_1" : "_2");
    case mech::JointType::C: return j.name + (freedom == 0 ? "_r" : "_s");
    default: return j.name;
  }
}

std::string mjcf_body_name(const std::string& limb, const mech::Joint& j) { return limb + "/" + j.name; }

namespace {

/// The bodies of one limb, nested base to platform side (one body a joint, named limb/joint, its
/// inertial from the joint's `body`); the last one is welded to the platform.
/// `L` is the machine's size (mm), `radius` the visual size (m).
void write_limb(std::string& x, const mech::Machine& m, const mech::Limb& limb, const MjcfOptions& o, double L,
                double radius) {
  auto out = std::back_inserter(x);
  int depth = 0;
  Vec3 prev = limb.joints.front().has_point() ? limb.joints.front().at : m.home.head<3>();
  for (const auto& J : limb.joints) {
    const Vec3 here = J.has_point() ? J.at : prev;
    fmt::format_to(out, "{}<body name=\"{}\">\n", std::string(4 + 2 * depth, ' '), esc(mjcf_body_name(limb.name, J)));
    const std::string ind(6 + 2 * depth, ' ');
    fmt::format_to(out, "{}{}\n", ind, joints_of(J));
    fmt::format_to(out, "{}{}\n", ind, inertial(J.body, here, o));
    if (o.visuals) {
      fmt::format_to(out, "{}<geom type=\"sphere\" size=\"{:.6g}\" pos=\"{}\" mass=\"0\"/>\n", ind, radius, v3(here * kM));
      if (has_mass(J.body) && (J.body->com - here).norm() > 1e-9 * L)
        fmt::format_to(out, "{}<geom type=\"capsule\" size=\"{:.6g}\" fromto=\"{} {}\" mass=\"0\"/>\n", ind, 0.5 * radius,
                       v3(here * kM), v3((2 * J.body->com - here) * kM));
    }
    prev = here;
    ++depth;
  }
  for (int d = depth - 1; d >= 0; --d) fmt::format_to(out, "{}</body>\n", std::string(4 + 2 * d, ' '));
}

/// The platform (a free body) with the head's serial chain on it, down to the tool site.
void write_platform(std::string& x, const mech::Machine& m, const MjcfOptions& o, double radius) {
  auto out = std::back_inserter(x);
  x += "    <body name=\"platform\">\n      <freejoint name=\"platform\"/>\n";
  fmt::format_to(out, "      {}\n", inertial(m.platform_body, m.home.head<3>(), o));
  if (o.visuals)
    fmt::format_to(out, "      <geom type=\"sphere\" size=\"{:.6g}\" pos=\"{}\" mass=\"0\" rgba=\"0.8 0.5 0.3 1\"/>\n", 2 * radius,
                   v3(m.home.head<3>() * kM));
  int depth = 0;
  for (const auto& J : m.head.joints) {
    fmt::format_to(out, "{}<body name=\"{}\">\n", std::string(6 + 2 * depth, ' '), esc(mjcf_body_name("head", J)));
    const std::string ind(8 + 2 * depth, ' ');
    fmt::format_to(out, "{}{}\n", ind, joints_of(J));
    fmt::format_to(out, "{}{}\n", ind, inertial(J.body, J.at, o));
    ++depth;
  }
  const Vec3 tip = m.head.present() ? m.head.tool : Vec3(m.home.head<3>() + mech::platform_rotation(m, m.home.tail<3>()) * m.point);
  fmt::format_to(out, "{}<site name=\"tool\" pos=\"{}\" size=\"{:.6g}\"/>\n", std::string(6 + 2 * depth, ' '), v3(tip * kM), radius);
  for (int d = depth - 1; d >= 0; --d) fmt::format_to(out, "{}</body>\n", std::string(6 + 2 * d, ' '));
  x += "    </body>\n";
}

/// The loop closures (each limb's last body welded to the platform) and a motor on each actuated
/// joint and each head joint.
void write_constraints_and_motors(std::string& x, const mech::Machine& m) {
  auto out = std::back_inserter(x);
  x += "  <equality>\n";
  for (const auto& limb : m.limbs)
    fmt::format_to(out, "    <weld body1=\"{}\" body2=\"platform\"/>\n", esc(mjcf_body_name(limb.name, limb.joints.back())));
  x += "  </equality>\n  <actuator>\n";
  for (const auto& limb : m.limbs)
    if (limb.actuated >= 0) {
      const auto& J = limb.joints[static_cast<std::size_t>(limb.actuated)];
      fmt::format_to(out, "    <motor name=\"{0}\" joint=\"{0}\" gear=\"1\"/>\n", esc(J.name));
    }
  for (const auto& J : m.head.joints) fmt::format_to(out, "    <motor name=\"{0}\" joint=\"{0}\" gear=\"1\"/>\n", esc(J.name));
  x += "  </actuator>\n";
}

/// MuJoCo's qpos at the task coordinates `task`: the tree's joints in the order written (a ball
/// joint as a quaternion, slides in m), then the platform's free joint (its motion from home),
/// then the head.
std::string reference_qpos(const mech::Machine& m, const std::vector<double>& task) {
  const mech::PoseData d = mech::solve_pose(m, task);
  std::string q;
  auto add = [&](double v) { fmt::format_to(std::back_inserter(q), "{}{:.17g}", q.empty() ? "" : " ", v); };
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    std::size_t f = 0;
    for (const auto& J : m.limbs[i].joints) {
      const double* v = &d.q[i][f];
      if (J.type == mech::JointType::S) {
        const Vec3 sv(v[0], v[1], v[2]);
        const Eigen::Quaterniond qq(sv.norm() > 0 ? Mat3(Eigen::AngleAxisd(sv.norm(), sv.normalized())) : Mat3::Identity());
        add(qq.w()), add(qq.x()), add(qq.y()), add(qq.z());
      } else {
        for (int k = 0; k < mech::freedoms(J.type); ++k) {
          const bool slide = J.type == mech::JointType::P || (J.type == mech::JointType::C && k == 1);
          add(v[k] * (slide ? kM : 1.0));
        }
      }
      f += static_cast<std::size_t>(mech::freedoms(J.type));
    }
  }
  const Mat3 R = d.R * mech::platform_rotation(m, m.home.tail<3>()).transpose();  // the platform's motion from home
  const Vec3 t = d.p - R * m.home.head<3>();
  const Eigen::Quaterniond qp(R);
  add(t.x() * kM), add(t.y() * kM), add(t.z() * kM), add(qp.w()), add(qp.x()), add(qp.y()), add(qp.z());
  for (std::size_t j = 0; j < m.head.joints.size(); ++j)
    add(d.head[j] * (m.head.joints[j].type == mech::JointType::P ? kM : 1.0));
  return q;
}

}  // namespace

std::string to_mjcf(const mech::Machine& m, const MjcfOptions& o) {
  require(o.point_inertia > 0 && std::isfinite(o.point_inertia), "MJCF point_inertia must be finite and > 0 (kg m^2)");
  require(o.point_mass > 0 && std::isfinite(o.point_mass), "MJCF point_mass must be finite and > 0 (kg)");
  require(o.timestep > 0 && std::isfinite(o.timestep), "MJCF timestep must be finite and > 0 (s)");
  bool any = has_mass(m.platform_body);
  for (const auto& l : m.limbs)
    for (const auto& J : l.joints) any = any || has_mass(J.body);
  for (const auto& J : m.head.joints) any = any || has_mass(J.body);
  if (!any)
    throw InvalidInput(fmt::format("machine {}: no masses, so no MuJoCo model: give the moving links a `body` "
                                   "(docs/machine-format.md, \"Masses (dynamics)\")", m.name));
  const double L = mech::machine_size(m);
  const double radius = 0.01 * L * kM;  // visual sizes, m
  std::string x;
  auto out = std::back_inserter(x);
  fmt::format_to(out, "<mujoco model=\"{}\">\n", esc(m.name));
  fmt::format_to(out, "  <!-- written by pkm from {}: SI units (m, kg, kg m^2), assembled at home -->\n",
                 esc(m.file.empty() ? "a built-in description" : m.file));
  x += "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  fmt::format_to(out, "  <option timestep=\"{:.17g}\" gravity=\"{}\"/>\n", o.timestep, v3(m.gravity / units::m));
  x += "  <default><geom contype=\"0\" conaffinity=\"0\" rgba=\"0.6 0.65 0.75 1\"/></default>\n";
  x += "  <worldbody>\n";
  fmt::format_to(out, "    <light pos=\"0 0 {:.6g}\" dir=\"0 0 -1\"/>\n", 4 * L * kM);
  for (const auto& limb : m.limbs) write_limb(x, m, limb, o, L, radius);
  write_platform(x, m, o, radius);
  x += "  </worldbody>\n";
  write_constraints_and_motors(x, m);
  if (!o.keyframe.empty())
    fmt::format_to(out, "  <keyframe>\n    <key name=\"reference\" qpos=\"{}\"/>\n  </keyframe>\n",
                   reference_qpos(m, o.keyframe));
  x += "</mujoco>\n";
  return x;
}

}  // namespace pkm::io
