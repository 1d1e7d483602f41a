// pkm mjcf: a machine with masses written as a MuJoCo model (io/mjcf.hpp), to open in MuJoCo's
// `simulate` viewer: assembled at home, with an optional keyframe at a pose (--pose, or the
// 3PTT-2R's older --reference).
#include <fmt/format.h>

#include "command.hpp"
#include "common.hpp"
#include "machine_args.hpp"
#include "machining_output.hpp"
#include "pkm/io/mjcf.hpp"
#include "pkm/io/output.hpp"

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
  const auto& m = resolved.machine;
  io::MjcfOptions opt;
  opt.visuals = !o.no_visuals;
  if (!o.reference.empty()) {
    if (!o.machine.pose.empty()) throw InvalidInput("give --pose or --reference, not both");
    if (!has_seed001_layout(m))
      throw InvalidInput("--reference x,y,z,th1,th2 (mm, rad) is the 3PTT-2R's form; give --pose name=value,... (mm, deg)");
    const auto r = parse_list("--reference", o.reference, 5);  // x, y, z (mm), th1, th2 (rad): the task order
    opt.keyframe.assign(r.begin(), r.end());
  } else if (!o.machine.pose.empty()) {
    opt.keyframe = task_values(m, o.machine);
  }
  io::atomic_write(o.out, io::to_mjcf(m, opt));
  fmt::print("wrote {} ({}: MJCF, SI units, assembled at home{}, loops closed by welds; open it with MuJoCo's simulate "
             "viewer)\n",
             o.out, m.name, opt.keyframe.empty() ? "" : ", keyframe 'reference' at the pose");
}

const Command reg([](CLI::App& app) {
  auto opt = std::make_shared<Options>();
  auto* sub = app.add_subcommand(
      "mjcf", "Write a machine with masses as a MuJoCo model (MJCF) with loop-closing equality constraints");
  add_machine_flags(sub, opt->machine, false);
  sub->add_option("--out", opt->out, "output .xml file")->required();
  sub->add_option("--pose", opt->machine.pose,
                  "a pose written as the keyframe 'reference' (every task coordinate: name=value,..., mm and deg)");
  sub->add_option("--reference", opt->reference,
                  "the 3PTT-2R's older form of --pose: x,y,z (mm),th1,th2 (rad)");
  sub->add_flag("--no-visuals", opt->no_visuals, "no visual geoms");
  sub->callback([opt] { run(*opt); });
});

}  // namespace
}  // namespace pkm::cli
