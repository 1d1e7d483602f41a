#include "pkm/machines/ptt3_2r/mjcf.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "pkm/core/error.hpp"

namespace pkm::machines::ptt3_2r {

namespace {

// pkm internal units -> SI
constexpr double kM = 1e-3;     // mm -> m
constexpr double kKg = 1e3;     // t -> kg
constexpr double kKgM2 = 1e-3;  // t*mm^2 -> kg*m^2
constexpr double kMs2 = 1e-3;   // mm/s^2 -> m/s^2

std::string num(double v) {
  return fmt::format("{:.17g}", v);
}
std::string vec(const Vec3& v) {
  return fmt::format("{:.17g} {:.17g} {:.17g}", v.x(), v.y(), v.z());
}
std::string quat(const Mat3& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  return fmt::format("{:.17g} {:.17g} {:.17g} {:.17g}", q.w(), q.x(), q.y(), q.z());
}

Mat3 rot_x(double a) {
  return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix();
}
Mat3 rot_y(double a) {
  return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix();
}
Mat3 rot_z(double a) {
  return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix();
}

// The fixed scenery (visual only): a light, the table and the three screw axes.
void write_scenery(std::string& x, const Model& m, const Kinematics& k) {
  auto out = [&x](const std::string& s) { x += s; };
  const double top = (k.s.maxCoeff() + 0.5 * m.stroke_length) * kM;
  out("    <light pos=\"0 0 3\" dir=\"0 0 -1\" directional=\"true\"/>\n");
  out(fmt::format(
      "    <geom name=\"table\" type=\"box\" pos=\"0 0 -0.02\" size=\"{} {} 0.02\" rgba=\"0.5 0.5 0.55 1\"/>\n",
      num(m.screw_radius * kM), num(m.screw_radius * kM)));
  for (int i = 0; i < 3; ++i) {
    const Vec3 a = m.screw_radius * m.u(i) * kM;
    out(
        fmt::format("    <geom name=\"screw{}\" type=\"cylinder\" fromto=\"{} {} 0 {} {} {}\" size=\"0.02\" "
                    "rgba=\"0.7 0.7 0.7 1\"/>\n",
                    i + 1, num(a.x()), num(a.y()), num(a.x()), num(a.y()), num(top)));
  }
}

// One link (rod) of leg i, side 0 or 1 (a, b: -+ w/2 along t_i): a body hung from its saddle by
// the two hinges of its upper Hooke joint, whose frame and reference angles (alpha0, beta0) the
// saddle computes; the site at its lower end is where the loop closes on the platform.
void write_link(std::string& x, const Model& m, const MjcfOptions& opt, int i, int side, const Mat3& R_link,
                const Vec3& axis1, double a0, double b0) {
  auto out = [&x](const std::string& s) { x += s; };
  const Vec3 u = m.u(i), t = m.t(i);
  const double L = m.link_length;
  const double r = m.link_radius;
  // solid rod about its COM: transverse m (3 r^2 + L^2) / 12, axial m r^2 / 2 (t*mm^2)
  const double I_t = m.link_mass * (3 * r * r + L * L) / 12.0;
  const double I_s = m.link_mass * r * r / 2.0;
  const double sign = side == 0 ? -1.0 : 1.0;
  const char tag = side == 0 ? 'a' : 'b';
  const Vec3 offset = -m.saddle_offset * u + sign * 0.5 * m.link_spacing * t;  // from saddle to B_i -+ w/2 t_i
  out(fmt::format("      <body name=\"leg{}{}\" pos=\"{}\" quat=\"{}\">\n", i + 1, tag, vec(offset * kM),
                  quat(R_link)));
  out(fmt::format("        <joint name=\"leg{}{}_alpha\" type=\"hinge\" pos=\"0 0 0\" axis=\"{}\" ref=\"{}\"/>\n",
                  i + 1, tag, vec(axis1), num(a0)));
  out(fmt::format("        <joint name=\"leg{}{}_beta\" type=\"hinge\" pos=\"0 0 0\" axis=\"1 0 0\" ref=\"{}\"/>\n",
                  i + 1, tag, num(b0)));
  out(fmt::format("        <inertial pos=\"0 0 {}\" mass=\"{}\" diaginertia=\"{} {} {}\"/>\n", num(-0.5 * L * kM),
                  num(m.link_mass * kKg), num(I_t * kKgM2), num(I_t * kKgM2), num(I_s * kKgM2)));
  if (opt.visuals)
    out(fmt::format("        <geom type=\"capsule\" fromto=\"0 0 0 0 0 {}\" size=\"{}\" rgba=\"0.9 0.6 0.1 1\"/>\n",
                    num(-L * kM), num(r * kM)));
  out(fmt::format("        <site name=\"leg{}{}_end\" pos=\"0 0 {}\" size=\"0.008\"/>\n", i + 1, tag,
                  num(-L * kM)));
  out("      </body>\n");
}

// Saddle i: a body on its screw (slide joint s_i, a point mass) carrying the two links of leg i.
void write_saddle(std::string& x, const Model& m, const Kinematics& k, const MjcfOptions& opt, int i) {
  auto out = [&x](const std::string& s) { x += s; };
  const double Ip = opt.point_inertia;
  const auto si = static_cast<std::size_t>(i);
  const Vec3 u = m.u(i), t = m.t(i);
  const Vec3 saddle_pos = m.screw_radius * u + k.s[i] * Vec3::UnitZ();
  out(fmt::format("    <body name=\"saddle{}\" pos=\"{}\">\n", i + 1, vec(saddle_pos * kM)));
  out(fmt::format("      <joint name=\"s{}\" type=\"slide\" axis=\"0 0 1\" ref=\"{}\" armature=\"{}\"/>\n", i + 1,
                  num(k.s[i] * kM), num(m.screw_reflected_mass * kKg)));
  out(fmt::format("      <inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{} {} {}\"/>\n", num(m.saddle_mass * kKg),
                  num(Ip), num(Ip), num(Ip)));
  if (opt.visuals)
    out(
        fmt::format("      <geom type=\"box\" size=\"0.05 0.05 0.04\" rgba=\"0.2 0.4 0.8 1\"/>\n"
                    "      <geom type=\"capsule\" fromto=\"0 0 0 {}\" size=\"0.015\" rgba=\"0.2 0.4 0.8 1\"/>\n",
                    vec(-m.saddle_offset * u * kM)));
  // Link frame R_link = Q_i Ry(alpha) Rx(beta) (kinematics.hpp); hinge axes in that frame at the
  // reference: t_i -> Rx(-beta0) e_y, second axis e_x. With ref = (alpha0, beta0) MuJoCo's
  // R_ref Rot(a1, q1 - alpha0) Rot(e_x, q2 - beta0) equals Q_i Ry(q1) Rx(q2).
  const double a0 = k.hooke[si].alpha, b0 = k.hooke[si].beta;
  Mat3 Q;
  Q << u, t, Vec3::UnitZ();
  const Mat3 R_link = Q * rot_y(a0) * rot_x(b0);
  const Vec3 axis1 = rot_x(-b0) * Vec3::UnitY();
  for (int side = 0; side < 2; ++side) write_link(x, m, opt, i, side, R_link, axis1, a0, b0);
  out("    </body>\n");
}

// The 2R head on the platform: H1 on the C axis (hinge about z), H2 on the A axis (hinge about
// x) at d2, the tool tip site at d_tip; assembled at th1, th2 of the reference pose.
void write_head(std::string& x, const Model& m, const MjcfOptions& opt) {
  auto out = [&x](const std::string& s) { x += s; };
  const double th1 = opt.reference[3], th2 = opt.reference[4];
  out(fmt::format("      <body name=\"H1\" pos=\"0 0 0\" quat=\"{}\">\n", quat(rot_z(th1))));
  out(fmt::format(
      "        <joint name=\"C\" type=\"hinge\" pos=\"0 0 0\" axis=\"0 0 1\" ref=\"{}\" armature=\"{}\"/>\n", num(th1),
      num(m.rotor_inertia_C * kKgM2)));
  out(fmt::format("        <inertial pos=\"{}\" mass=\"{}\" diaginertia=\"{}\"/>\n", vec(m.h1_com * kM),
                  num(m.h1_mass * kKg), vec(m.h1_inertia * kKgM2)));
  if (opt.visuals)
    out(fmt::format("        <geom type=\"capsule\" fromto=\"0 0 0 {}\" size=\"0.04\" rgba=\"0.6 0.6 0.65 1\"/>\n",
                    vec(m.d2 * kM)));
  out(fmt::format("        <body name=\"H2\" pos=\"{}\" quat=\"{}\">\n", vec(m.d2 * kM), quat(rot_x(th2))));
  out(fmt::format(
      "          <joint name=\"A\" type=\"hinge\" pos=\"0 0 0\" axis=\"1 0 0\" ref=\"{}\" armature=\"{}\"/>\n",
      num(th2), num(m.rotor_inertia_A * kKgM2)));
  out(fmt::format("          <inertial pos=\"{}\" mass=\"{}\" diaginertia=\"{}\"/>\n", vec(m.h2_com * kM),
                  num(m.h2_mass * kKg), vec(m.h2_inertia * kKgM2)));
  if (opt.visuals)
    out(fmt::format("          <geom type=\"capsule\" fromto=\"0 0 0 {}\" size=\"0.02\" rgba=\"0.8 0.2 0.2 1\"/>\n",
                    vec(m.d_tip * kM)));
  out(fmt::format("          <site name=\"tip\" pos=\"{}\" size=\"0.006\"/>\n", vec(m.d_tip * kM)));
  out("        </body>\n");
  out("      </body>\n");
}

// The platform (free body, point mass at p) with the sites where the links close their loops,
// and the head.
void write_platform(std::string& x, const Model& m, const Kinematics& k, const MjcfOptions& opt) {
  auto out = [&x](const std::string& s) { x += s; };
  const double Ip = opt.point_inertia;
  out(fmt::format("    <body name=\"platform\" pos=\"{}\">\n", vec(k.p * kM)));
  out("      <freejoint name=\"platform\"/>\n");
  out(fmt::format("      <inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{} {} {}\"/>\n", num(m.platform_mass * kKg),
                  num(Ip), num(Ip), num(Ip)));
  for (int i = 0; i < 3; ++i)
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? -1.0 : 1.0;
      const Vec3 a = m.platform_radius * m.u(i) + sign * 0.5 * m.link_spacing * m.t(i);
      out(fmt::format("      <site name=\"leg{}{}_joint\" pos=\"{}\" size=\"0.008\"/>\n", i + 1, side == 0 ? 'a' : 'b',
                      vec(a * kM)));
      if (opt.visuals)
        out(fmt::format("      <geom type=\"capsule\" fromto=\"0 0 0 {}\" size=\"0.012\" rgba=\"0.3 0.7 0.3 1\"/>\n",
                        vec(a * kM)));
    }
  write_head(x, m, opt);
  out("    </body>\n");
}

// The loop closures (a connect equality a link: its lower end on the platform's joint site) and
// the five motors.
void write_constraints_and_motors(std::string& x, const Model& m, const MjcfOptions& opt) {
  auto out = [&x](const std::string& s) { x += s; };
  const double L = m.link_length;
  out("  <equality>\n");
  for (int i = 0; i < 3; ++i)
    for (char tag : {'a', 'b'})
      out(
          fmt::format("    <connect name=\"leg{0}{1}\" body1=\"leg{0}{1}\" body2=\"platform\" anchor=\"0 0 {2}\" "
                      "solref=\"{3} 1\"/>\n",
                      i + 1, tag, num(-L * kM), num(opt.constraint_timeconst)));
  out("  </equality>\n");

  out("  <actuator>\n");
  for (int i = 0; i < 3; ++i) out(fmt::format("    <motor name=\"F{0}\" joint=\"s{0}\" gear=\"1\"/>\n", i + 1));
  out("    <motor name=\"T_C\" joint=\"C\" gear=\"1\"/>\n");
  out("    <motor name=\"T_A\" joint=\"A\" gear=\"1\"/>\n");
  out("  </actuator>\n");
}

}  // namespace

std::string to_mjcf(const Model& m, const MjcfOptions& opt) {
  m.validate();
  require(opt.point_inertia > 1e-15 && std::isfinite(opt.point_inertia),
          fmt::format("MJCF point_inertia must be a finite value > 1e-15 kg m^2, got {}", opt.point_inertia));
  require(opt.timestep > 0 && std::isfinite(opt.timestep),
          fmt::format("MJCF timestep must be positive (s), got {}", opt.timestep));
  require(std::isfinite(opt.constraint_timeconst) && opt.constraint_timeconst >= 2 * opt.timestep,
          fmt::format("MJCF constraint_timeconst must be >= 2 timestep = {} s, got {}", 2 * opt.timestep,
                      opt.constraint_timeconst));
  validate_finite(opt.reference, "MJCF reference pose");
  const Kinematics k = inverse_kinematics_checked(m, opt.reference);

  const double th1 = opt.reference[3], th2 = opt.reference[4];

  std::string x;
  auto out = [&x](const std::string& s) { x += s; };
  out(fmt::format("<mujoco model=\"{}\">\n", opt.name));
  out("  <!-- written by pkm (machines/ptt3_2r/mjcf.hpp): SI units, assembled at the reference pose\n");
  out(fmt::format("       x = {} {} {} mm, th1 = {} rad, th2 = {} rad; joint values equal pkm's coordinates -->\n",
                  num(k.p.x()), num(k.p.y()), num(k.p.z()), num(th1), num(th2)));
  out("  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n");
  out(fmt::format("  <option gravity=\"{}\" timestep=\"{}\"/>\n", vec(m.gravity * kMs2), num(opt.timestep)));
  out("  <default>\n");
  out("    <joint damping=\"0\" armature=\"0\" frictionloss=\"0\" limited=\"false\"/>\n");
  out("    <geom contype=\"0\" conaffinity=\"0\" group=\"1\"/>\n");
  out("  </default>\n");
  out("  <worldbody>\n");
  if (opt.visuals) write_scenery(x, m, k);
  for (int i = 0; i < 3; ++i) write_saddle(x, m, k, opt, i);
  write_platform(x, m, k, opt);
  out("  </worldbody>\n");
  write_constraints_and_motors(x, m, opt);
  out("</mujoco>\n");
  return x;
}

}  // namespace pkm::machines::ptt3_2r
