// pkm mjcf: a machine with masses written as a MuJoCo model, to open in MuJoCo's `simulate`
// viewer: any format-1 machine (io/mjcf.hpp, assembled at home), or the 3PTT-2R's dedicated model
// (built-in name or dedicated file, assembled at --reference).
#include <fmt/format.h>

#include "command.hpp"
#include "common.hpp"
#include "machine_args.hpp"
#include "pkm/io/mjcf.hpp"
#include "pkm/io/output.hpp"
#include "pkm/machines/ptt3_2r/mjcf.hpp"

namespace pkm::cli {
namespace {

struct Options {
  MachineArgs machine;
  std::string out;
  std::string reference;
  bool no_visuals = false;
};

void run(const Options& o) {
  const auto resolved = resolve_machine(o.machine);
  if (!resolved.ptt3_2r) {  // any format-1 machine with masses
    if (!o.reference.empty())
      throw InvalidInput("--reference: only for the 3PTT-2R's dedicated model; a format-1 machine is written at home");
    io::MjcfOptions opt;
    opt.visuals = !o.no_visuals;
    io::atomic_write(o.out, io::to_mjcf(resolved.machine, opt));
    fmt::print("wrote {} ({}: MJCF, SI units, assembled at home, loops closed by welds; open it with MuJoCo's simulate viewer)\n",
               o.out, resolved.machine.name);
    return;
  }
  const auto& model = *resolved.ptt3_2r;
  const auto r = parse_list("--reference", o.reference.empty() ? "0,0,500,0,0" : o.reference, 5);
  machines::ptt3_2r::MjcfOptions opt;
  for (int i = 0; i < 5; ++i) opt.reference(i) = r[static_cast<std::size_t>(i)];
  opt.visuals = !o.no_visuals;
  io::atomic_write(o.out, machines::ptt3_2r::to_mjcf(model, opt));
  fmt::print("wrote {} (MJCF, SI units; open it with MuJoCo's simulate viewer)\n", o.out);
}

const Command reg([](CLI::App& app) {
  auto opt = std::make_shared<Options>();
  auto* sub = app.add_subcommand(
      "mjcf", "Write a machine with masses as a MuJoCo model (MJCF) with loop-closing equality constraints");
  add_machine_flags(sub, opt->machine, "", false);
  sub->add_option("--out", opt->out, "output .xml file")->required();
  sub->add_option("--reference", opt->reference,
                  "3PTT-2R dedicated model only: assembly pose x,y,z (mm),th1,th2 (rad), default 0,0,500,0,0");
  sub->add_flag("--no-visuals", opt->no_visuals, "no visual geoms");
  sub->callback([opt] { run(*opt); });
});

}  // namespace
}  // namespace pkm::cli
