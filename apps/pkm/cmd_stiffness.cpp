// pkm stiffness: compliance, stiffness, deformation, limb wrenches and VSI at one pose.
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "common.hpp"
#include "pkm/core/units.hpp"
#include "pkm/io/json.hpp"
#include "pkm/io/machine_file.hpp"
#include "pkm/machines/upr_pru/limbs.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "pkm/stiffness/indices.hpp"

namespace pkm::cli {
namespace {

struct Options {
  std::string machine = "2upr-pru";
  double beta = 0, gamma = 0, z = 400;
  std::string wrench;
  bool json = false;
};

void run(const Options& o) {
  const auto model = io::resolve_upr_pru(o.machine);
  machines::upr_pru::Pose pose{require_finite("--beta", o.beta) * units::deg,
                               require_finite("--gamma", o.gamma) * units::deg, require_finite("--z", o.z)};
  const Vec6 W = parse_wrench("--wrench", o.wrench);
  const auto kin = machines::upr_pru::inverse_kinematics_checked(model, pose);
  const auto r = stiffness::evaluate(machines::upr_pru::limbs(model, kin), kin.o, W);
  if (o.json) {
    std::cout << io::stiffness_json(o.machine, pose, kin, r).dump(2) << "\n";
    return;
  }
  fmt::print("2-UPR-PRU stiffness at beta = {} deg, gamma = {} deg, z_o = {} mm (machine: {})\n", o.beta, o.gamma, o.z,
             o.machine);
  fmt::print("platform origin o = ({}, {}, {}) mm in O-xyz (x_o = z_o tan beta)\n", fmt_num(kin.o.x()), fmt_num(kin.o.y()),
             fmt_num(kin.o.z()));
  fmt::print("actuators q1, q2, q3 = {:.4f}, {:.4f}, {:.4f} mm\n", kin.q[0], kin.q[1], kin.q[2]);
  fmt::print("wrench at o W = [{}] (N, N*mm)\n\n", fmt::join(std::vector<double>(W.data(), W.data() + 6), ", "));
  print_matrix("compliance C at o (rows/cols x y z rx ry rz; mm/N, 1/N, rad/(N*mm)):", r.C_o);
  fmt::print("\n");
  print_matrix("stiffness K at o (N/mm, N, N*mm/rad):", r.K_o);
  const char* names[6] = {"dx (mm)", "dy (mm)", "dz (mm)", "rx (rad)", "ry (rad)", "rz (rad)"};
  fmt::print("\ndeformation D at o (eq. 20):\n");
  for (int i = 0; i < 6; ++i) fmt::print("  {:<9} {:>13}\n", names[i], fmt_num(r.D_o(i)));
  fmt::print("\nlimb wrench magnitudes (eq. 22; N, N, N*mm):\n");
  const char* limb_names[3] = {"UPR 1  f11 f12 m11", "UPR 2  f21 f22 m21", "PRU    f31 f32 m31"};
  for (int i = 0; i < 3; ++i) {
    const auto& f = r.limb_wrench_magnitudes[static_cast<std::size_t>(i)];
    fmt::print("  {:<20} {:>13} {:>13} {:>13}\n", limb_names[i], fmt_num(f(0)), fmt_num(f(1)), fmt_num(f(2)));
  }
  const auto ci = stiffness::classic_indices(r.K_o);
  fmt::print("\nVSI kappa = 1/(W^T C W) = {} 1/(N*mm)   (eq. 28)\n", fmt_num(r.vsi));
  fmt::print("eig(K_tt) = {}, {}, {} N/mm; eig(K_rr) = {}, {}, {} N*mm/rad\n", fmt_num(ci.translational_eigenvalues(0)),
             fmt_num(ci.translational_eigenvalues(1)), fmt_num(ci.translational_eigenvalues(2)),
             fmt_num(ci.rotational_eigenvalues(0)), fmt_num(ci.rotational_eigenvalues(1)),
             fmt_num(ci.rotational_eigenvalues(2)));
}

const Command reg([](CLI::App& app) {
  auto opt = std::make_shared<Options>();
  auto* sub = app.add_subcommand("stiffness", "Elastostatic stiffness of a 2-UPR-PRU at one pose (seed 000)");
  sub->add_option("--machine", opt->machine, "built-in name '2upr-pru' or a machine file (YAML)")->capture_default_str();
  sub->add_option("--beta", opt->beta, "rotation about y, deg")->required();
  sub->add_option("--gamma", opt->gamma, "rotation about u, deg")->required();
  sub->add_option("--z", opt->z, "height z_o of the platform origin o, mm")->required();
  sub->add_option("--wrench", opt->wrench, "Fx,Fy,Fz,Mx,My,Mz at o: N and N*mm")->required();
  sub->add_flag("--json", opt->json, "one JSON object on stdout");
  sub->callback([opt] { run(*opt); });
});

}  // namespace
}  // namespace pkm::cli
