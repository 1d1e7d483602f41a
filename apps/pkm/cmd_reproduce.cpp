// pkm reproduce NAME --out DIR: re-runs a seed paper's study (registered in study_<name>.cpp).
#include <fmt/format.h>

#include "command.hpp"
#include "pkm/core/error.hpp"

namespace pkm::cli {
namespace {

struct Options {
  std::string study;
  std::string out;
  bool solid = false;
};

void run(const Options& o) {
  std::string names;
  for (const auto& s : studies()) {
    names += (names.empty() ? "" : ", ") + s.name;
    if (s.name == o.study) {
      std::vector<std::string> options;
      if (o.solid) options.push_back("solid");
      s.run(o.out, options);
      return;
    }
  }
  throw InvalidInput(fmt::format("unknown study '{}' (available: {})", o.study, names));
}

const Command reg([](CLI::App& app) {
  auto opt = std::make_shared<Options>();
  auto* sub = app.add_subcommand("reproduce", "Reproduce a seed paper's study into a folder (tables, figures, report.md)");
  sub->add_option("study", opt->study, "study name: seed000 (2-UPR-PRU stiffness) or seed001 (3PTT-2R dynamics)")
      ->required();
  sub->add_option("--out", opt->out, "output folder")->required();
  sub->add_flag("--solid", opt->solid, "seed000: also run the solid finite-element model (slow)");
  sub->callback([opt] { run(*opt); });
});

}  // namespace
}  // namespace pkm::cli
