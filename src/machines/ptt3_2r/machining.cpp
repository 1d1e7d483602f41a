#include "pkm/machines/ptt3_2r/machining.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "pkm/core/error.hpp"
#include "pkm/machining/power_balance.hpp"

namespace pkm::machines::ptt3_2r {

const char* axis_name(int i) {
  static const char* n[5] = {"s1", "s2", "s3", "C", "A"};
  return n[i];
}
const char* effort_name(int i) {
  static const char* n[5] = {"F1", "F2", "F3", "T_C", "T_A"};
  return n[i];
}

void platform_state(const Model& model, const machining::ToolState& ts, Vec5& x, Vec5& x_dot, Vec5& x_ddot) {
  const double th1 = ts.th(0), th2 = ts.th(1);
  const Mat3 R1 = Eigen::AngleAxisd(th1, Vec3::UnitZ()).toRotationMatrix();
  const Mat3 R2 = R1 * Eigen::AngleAxisd(th2, Vec3::UnitX()).toRotationMatrix();
  const Vec3 e1 = R1 * model.d2, e2 = R2 * model.d_tip;
  const Vec3 a = R1.col(0);
  const Vec3 w1 = ts.th_dot(0) * Vec3::UnitZ();
  const Vec3 w2 = w1 + ts.th_dot(1) * a;
  const Vec3 al1 = ts.th_ddot(0) * Vec3::UnitZ();
  const Vec3 al2 = al1 + ts.th_ddot(1) * a + ts.th_dot(1) * w1.cross(a);
  x << ts.p_tip - e1 - e2, th1, th2;
  x_dot << ts.v_tip - w1.cross(e1) - w2.cross(e2), ts.th_dot;
  x_ddot << ts.a_tip - (al1.cross(e1) + w1.cross(w1.cross(e1))) - (al2.cross(e2) + w2.cross(w2.cross(e2))), ts.th_ddot;
}

std::vector<Sample> simulate(const Model& model, const machining::MachiningCase& mc,
                             const std::function<void(double)>& progress) {
  model.validate();
  mc.surface.validate();
  mc.force.validate();
  if (mc.law.r_end > mc.surface.aperture * (1 + 1e-12))
    throw InvalidInput(fmt::format("the path ends at r = {} mm, outside the surface aperture {} mm", mc.law.r_end,
                                   mc.surface.aperture));
  const std::vector<machining::PathPoint> path = machining::sample_spiral(mc.law);
  std::vector<Sample> out(path.size());
  const Bodies bodies = ptt3_2r::bodies(model);
  Motions work;
  const std::size_t every = std::max<std::size_t>(1, path.size() / 100);
  for (std::size_t k = 0; k < path.size(); ++k) {
    Sample& s = out[k];
    s.path = path[k];
    s.tool = machining::tool_state(mc.surface, mc.law, path[k], mc.axes);
    s.force = machining::cutting_force(mc.force, path[k].t, path[k].sigma, s.tool);
    platform_state(model, s.tool, s.x, s.x_dot, s.x_ddot);
    const Kinematics kin = inverse_kinematics(model, s.x);
    if (kin.status != PoseStatus::ok)
      throw PoseError(kin.status,
                      fmt::format("machining case '{}' at t = {:.3f} s (tool tip ({:.2f}, {:.2f}, {:.2f}) mm, "
                                  "platform ({:.2f}, {:.2f}, {:.2f}) mm): {}",
                                  mc.name, path[k].t, s.tool.p_tip.x(), s.tool.p_tip.y(), s.tool.p_tip.z(), s.x(0),
                                  s.x(1), s.x(2), kin.message));
    inverse_dynamics(model, bodies, kin, s.x_dot, s.x_ddot, s.force.total, work, s.tau);
    s.q = kin.x;
    s.q.head<3>() = kin.s;
    s.q_dot = actuator_rates(kin, s.x_dot);
    s.q_ddot = actuator_accelerations(kin, s.x_dot, s.x_ddot);
    const JointSpace js = joint_space(model, kin, s.x_dot);
    const Coupling c = coupling(js, s.q_ddot);
    s.coupling = c.normalized;
    s.cross_force = c.cross_force;
    s.energy = kinetic_energy(model, kin, s.x_dot) + potential_energy(model, kin);
    s.power_actuators = s.tau.total.dot(s.q_dot);
    s.power_tool = s.force.total.dot(s.tool.v_tip);
    if (progress && k % every == 0) progress(static_cast<double>(k) / static_cast<double>(path.size()));
  }
  machining::set_power_balance(out);  // d(T + U)/dt by three-point differences, and the residual
  if (progress) progress(1.0);
  return out;
}

Summary summarize(const std::vector<Sample>& samples) {
  Summary s;
  if (samples.empty()) return s;
  const double inf = std::numeric_limits<double>::infinity();
  s.samples = samples.size();
  s.duration = samples.back().path.t - samples.front().path.t;
  s.effort_min.setConstant(inf);
  s.effort_max.setConstant(-inf);
  s.q_min.setConstant(inf);
  s.q_max.setConstant(-inf);
  s.p_min.setConstant(inf);
  s.p_max.setConstant(-inf);
  for (auto* v : {&s.gravity_max_abs, &s.inertial_max_abs, &s.coriolis_max_abs, &s.cutting_max_abs, &s.q_dot_max_abs,
                  &s.cross_force_max_abs})
    v->setZero();
  double sum_non_g = 0, sum_in = 0, sum_cor = 0, sum_cut = 0, peak_non_g = 0, peak_cor = 0, sq = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Sample& x = samples[k];
    const auto& t = x.tau;
    s.effort_min = s.effort_min.cwiseMin(t.total);
    s.effort_max = s.effort_max.cwiseMax(t.total);
    s.gravity_max_abs = s.gravity_max_abs.cwiseMax(t.gravity.cwiseAbs());
    s.inertial_max_abs = s.inertial_max_abs.cwiseMax(t.inertial.cwiseAbs());
    s.coriolis_max_abs = s.coriolis_max_abs.cwiseMax(t.coriolis.cwiseAbs());
    s.cutting_max_abs = s.cutting_max_abs.cwiseMax(t.external.cwiseAbs());
    s.q_min = s.q_min.cwiseMin(x.q);
    s.q_max = s.q_max.cwiseMax(x.q);
    s.q_dot_max_abs = s.q_dot_max_abs.cwiseMax(x.q_dot.cwiseAbs());
    s.p_min = s.p_min.cwiseMin(Vec3(x.x.head<3>()));
    s.p_max = s.p_max.cwiseMax(Vec3(x.x.head<3>()));
    s.cross_force_max_abs = s.cross_force_max_abs.cwiseMax(x.cross_force.cwiseAbs());
    const double non_g = (t.total - t.gravity).head<3>().cwiseAbs().sum();
    const double cor = t.coriolis.head<3>().cwiseAbs().sum();
    sum_non_g += non_g;
    sum_in += t.inertial.head<3>().cwiseAbs().sum();
    sum_cor += cor;
    sum_cut += t.external.head<3>().cwiseAbs().sum();
    peak_non_g = std::max(peak_non_g, non_g);
    peak_cor = std::max(peak_cor, cor);
    s.coupling_max = s.coupling_max.cwiseMax(x.coupling);
    s.peak_power = std::max(s.peak_power, std::abs(x.power_actuators));
    s.peak_axis_power = std::max(s.peak_axis_power, t.total.cwiseProduct(x.q_dot).cwiseAbs().maxCoeff());
    s.residual_max_abs = std::max(s.residual_max_abs, std::abs(x.power_residual));
    sq += x.power_residual * x.power_residual;
    if (k > 0) {
      const Sample& p = samples[k - 1];
      s.tool_energy += 0.5 * (x.path.t - p.path.t) * (x.power_tool + p.power_tool);
    }
  }
  s.residual_rms = std::sqrt(sq / static_cast<double>(samples.size()));
  if (sum_non_g > 0) {
    s.inertial_share = sum_in / sum_non_g;
    s.coriolis_share = sum_cor / sum_non_g;
    s.cutting_share = sum_cut / sum_non_g;
  }
  s.coriolis_share_peak = peak_non_g > 0 ? peak_cor / peak_non_g : 0;
  for (int i = 0; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j)
      if (s.coupling_max(i, j) > s.coupling_max_offdiag) {
        s.coupling_max_offdiag = s.coupling_max(i, j);
        s.coupling_max_i = i;
        s.coupling_max_j = j;
      }
  return s;
}

}  // namespace pkm::machines::ptt3_2r
