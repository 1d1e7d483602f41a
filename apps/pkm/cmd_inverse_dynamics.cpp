// pkm inverse-dynamics: actuator efforts of the 3PTT-2R along a list of task states (seed 001).
#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "machine_args.hpp"
#include "pkm/core/interrupt.hpp"
#include "pkm/core/units.hpp"
#include "pkm/io/output.hpp"
#include "pkm/machines/ptt3_2r/dynamics.hpp"
#include "states_csv.hpp"

namespace pkm::cli {
namespace {

namespace ptt = machines::ptt3_2r;

constexpr const char* kOutHeader = "t,s1,s2,s3,F1,F2,F3,T_C,T_A";
// States per chunk: read, solved in parallel, written, then the next. Memory is bounded by
// the chunk, not the file: peak RSS 46.8 MB for 10^5 to 10^7 rows, 8.4 MB of it for 3 rows
// (docs/bounded-resources.md).
constexpr std::size_t kChunkRows = 65536;

struct Options {
  MachineArgs machine;
  std::string states, out;
};

void run(const Options& o) {
  const auto resolved = resolve_machine(o.machine);
  const ptt::Model model = machines::require_ptt3_2r(resolved, "inverse-dynamics");
  install_interrupt_handlers();
  StatesReader reader(o.states);
  const ptt::Bodies bodies = ptt::bodies(model);
  auto task = [](const StateRow& r) { return ptt::Vec5(r.v[1], r.v[2], r.v[3], r.v[4], r.v[5]); };
  // per row only what the output needs (a Kinematics per row would be ~1 kB)
  std::vector<StateRow> rows;
  std::vector<ptt::Effort> eff;
  std::vector<Vec3> s;
  std::vector<PoseStatus> status;
  std::string text;
  std::optional<io::AtomicFile> out;  // opened with the first good chunk: a bad file writes nothing
  // the joint limits of the machine's format-1 description (machines/3ptt-2r.yaml): a state that
  // puts a joint outside them is refused as `pkm stiffness` refuses the pose (status limit, exit 3)
  const mechanism::Machine& fm = resolved.machine;
  std::vector<int> task_of;  // index of x, y, z, C, A in the format-1 task order
  for (const char* n : {"x", "y", "z", "C", "A"}) task_of.push_back(fm.task_index(n));
  const bool limits = fm.has_limits() && fm.task.size() == 5 &&
                      std::none_of(task_of.begin(), task_of.end(), [](int k) { return k < 0; });
  auto format1_task = [&](const StateRow& r, std::vector<double>& t) {
    t.assign(5, 0.0);
    for (std::size_t k = 0; k < 5; ++k) t[static_cast<std::size_t>(task_of[k])] = r.v[k + 1];
  };
  while (reader.next(rows, kChunkRows)) {
    const auto n = static_cast<long>(rows.size());
    eff.resize(rows.size());
    s.resize(rows.size());
    status.assign(rows.size(), PoseStatus::ok);
#pragma omp parallel
    {
      ptt::Motions work;
      mechanism::PoseData pd;  // per thread, warm-started along the states
      std::vector<double> ft;
      if (limits) mechanism::reset_to_home(fm, pd);
#pragma omp for schedule(static)
      for (long i = 0; i < n; ++i) {
        const auto si = static_cast<std::size_t>(i);
        const double* v = rows[si].v;
        const ptt::Vec5 xd(v[6], v[7], v[8], v[9], v[10]), xdd(v[11], v[12], v[13], v[14], v[15]);
        const ptt::Kinematics k = ptt::inverse_kinematics(model, task(rows[si]));
        status[si] = k.status;
        s[si] = k.s;
        if (limits && k.status == PoseStatus::ok) {
          format1_task(rows[si], ft);
          // only the limit status is taken from the format-1 closure (the dedicated kinematics
          // decides reachability and singularity)
          if (mechanism::close_loops(fm, ft, pd) == PoseStatus::limit) status[si] = PoseStatus::limit;
          if (pd.status != PoseStatus::ok) mechanism::reset_to_home(fm, pd);
        }
        if (k.status == PoseStatus::ok)
          ptt::inverse_dynamics(model, bodies, k, xd, xdd, Vec3(v[16], v[17], v[18]), work, eff[si]);
      }
    }
    throw_if_interrupted();
    text.clear();
    if (!out) text = std::string(kOutHeader) + "\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (status[i] != PoseStatus::ok) {
        // a malformed line later in the file is still reported first (exit 2), as when the
        // whole file was read before solving: read the rest, then report the pose
        const ptt::Kinematics k = ptt::inverse_kinematics(model, task(rows[i]));
        std::string message = k.message;
        if (status[i] == PoseStatus::limit) {  // the message of the closure from home
          std::vector<double> ft;
          format1_task(rows[i], ft);
          mechanism::PoseData pd;
          mechanism::reset_to_home(fm, pd);
          mechanism::close_loops(fm, ft, pd);
          if (!pd.message.empty()) message = pd.message;
        }
        PoseError e(status[i], fmt::format("{}:{}: state at t = {} s: {}", o.states, rows[i].line, rows[i].v[0], message));
        while (reader.next(rows, kChunkRows)) throw_if_interrupted();
        throw e;
      }
      const auto& tau = eff[i].total;
      fmt::format_to(std::back_inserter(text), "{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n",
                     rows[i].v[0], s[i](0), s[i](1), s[i](2), tau(0), tau(1), tau(2), tau(3) / units::N_m,
                     tau(4) / units::N_m);
    }
    if (!out) out.emplace(o.out);
    out->write(text);
  }
  if (reader.count() == 0) throw InvalidInput(fmt::format("{}: no states after the header", o.states));
  out->commit();
}

const Command reg([](CLI::App& app) {
  auto opt = std::make_shared<Options>();
  auto* sub = app.add_subcommand(
      "inverse-dynamics",
      "Actuator efforts of the 3PTT-2R along task states (seed 001): screw forces (N) and C/A torques (N m)");
  add_machine_flags(sub, opt->machine, ptt::kName, false);
  sub->add_option("--states", opt->states,
                  std::string("CSV with the header ") + kStatesHeader +
                      " (platform centre mm, head angles rad, rates mm/s rad/s, accelerations mm/s^2 rad/s^2, "
                      "force of the workpiece on the tool tip N)")
      ->required();
  sub->add_option("--out", opt->out, std::string("output CSV: ") + kOutHeader + " (s, mm, N, N m)")->required();
  sub->callback([opt] { run(*opt); });
});

}  // namespace
}  // namespace pkm::cli
