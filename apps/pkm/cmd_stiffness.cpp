// pkm stiffness: compliance, stiffness, deformation, limb wrenches and VSI of any machine at one
// pose: file -> model -> pose (loop closure) -> limbs -> stiffness at o -> output.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "common.hpp"
#include "machine_args.hpp"
#include "upr_pru_aliases.hpp"
#include "pkm/core/units.hpp"
#include "pkm/io/json.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "pkm/stiffness/indices.hpp"

namespace pkm::cli {
namespace {

struct Options {
  MachineArgs machine;
  std::string wrench;
  bool json = false;
};

void run(const Options& o) {
  const auto r = resolve_machine(o.machine);
  const auto& m = r.machine;
  const auto task = task_values(m, o.machine);
  const Vec6 W = parse_wrench("--wrench", o.wrench);
  const auto d = solve_pose_checked(m, task);
  const auto limbs = mechanism::stiffness_limbs(m, d);
  const auto res = [&] {
    try {
      return stiffness::evaluate(limbs, mechanism::reference_point(m, d), W);
    } catch (const PoseError& e) {  // name the machine and the pose
      throw PoseError(e.status(), fmt::format("{}: pose {}: {}", m.name, describe_task(m, task), e.what()));
    }
  }();
  // ill-conditioned: evaluated (exit 0), with a warning that says which criterion
  const auto [status, reason] = warn_conditioning(m, task, res);
  if (o.json) {
    auto j = io::stiffness_json(m, r.origin, d, limbs, res);
    j["status"] = to_string(status);
    j["eigenvalue_span_decades"] = std::log10(res.conditioning.span);
    j["soft_direction"] = stiffness::soft_direction_text(res.conditioning);
    if (status != PoseStatus::ok) j["status_reason"] = reason;
    std::cout << j.dump(2) << "\n";
    return;
  }
  fmt::print("{}: stiffness at {} ({})\n", m.name, describe_task(m, task), r.origin);
  fmt::print("platform pose: {}\n", io::readings_text(io::pose_readings(m, d, false), "{:.6g}"));
  fmt::print("reference point o = ({}, {}, {}) mm in the base frame\n", fmt_num(res.o.x()), fmt_num(res.o.y()),
             fmt_num(res.o.z()));
  fmt::print("actuators: {}\n", io::readings_text(io::actuator_readings(m, d), "{:.4f}"));
  fmt::print("wrench at o W = [{}] (N, N*mm)\n\n", fmt::join(std::vector<double>(W.data(), W.data() + 6), ", "));
  print_matrix("compliance C at o (rows/cols x y z rx ry rz; mm/N, 1/N, rad/(N*mm)):", res.C_o);
  fmt::print("\n");
  print_matrix("stiffness K at o (N/mm, N, N*mm/rad):", res.K_o);
  const char* names[6] = {"dx (mm)", "dy (mm)", "dz (mm)", "rx (rad)", "ry (rad)", "rz (rad)"};
  fmt::print("\ndeformation D at o:\n");
  for (int i = 0; i < 6; ++i) fmt::print("  {:<9} {:>13}\n", names[i], fmt_num(res.D_o(i)));
  fmt::print("\nlimb wrench magnitudes (actuation first: N or N*mm; then constraint forces N / couples N*mm):\n");
  for (std::size_t i = 0; i < limbs.size(); ++i) {
    std::vector<std::string> f;
    for (Eigen::Index k = 0; k < res.limb_wrench_magnitudes[i].size(); ++k)
      f.push_back(fmt_num(res.limb_wrench_magnitudes[i](k)));
    fmt::print("  {:<12} {}\n", limbs[i].name, fmt::join(f, "  "));
  }
  const auto ci = stiffness::classic_indices(res.K_o);
  fmt::print("\nstatus: {} (stiffness eigenvalues at o span {:.1f} decades, lengths scaled by {:.4g} mm; softest: {})\n",
             to_string(status), std::log10(res.conditioning.span), res.conditioning.length,
             stiffness::soft_direction_text(res.conditioning));
  fmt::print("VSI kappa = 1/(W^T C W) = {} 1/(N*mm)\n", fmt_num(res.vsi));
  fmt::print("eig(K_tt) = {}, {}, {} N/mm; eig(K_rr) = {}, {}, {} N*mm/rad\n", fmt_num(ci.translational_eigenvalues(0)),
             fmt_num(ci.translational_eigenvalues(1)), fmt_num(ci.translational_eigenvalues(2)),
             fmt_num(ci.rotational_eigenvalues(0)), fmt_num(ci.rotational_eigenvalues(1)),
             fmt_num(ci.rotational_eigenvalues(2)));
}

const Command reg([](CLI::App& app) {
  auto opt = std::make_shared<Options>();
  auto* sub = app.add_subcommand("stiffness", "Elastostatic stiffness of a machine at one pose");
  add_machine_flags(sub, opt->machine, true);
  add_upr_pru_pose_aliases(sub, opt->machine);  // the 2-UPR-PRU's older --beta/--gamma/--z
  sub->add_option("--wrench", opt->wrench, "Fx,Fy,Fz,Mx,My,Mz at o: N and N*mm (base axes)")->required();
  sub->add_flag("--json", opt->json, "one JSON object on stdout");
  sub->callback([opt] { run(*opt); });
});

}  // namespace
}  // namespace pkm::cli
