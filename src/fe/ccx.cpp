#include "pkm/fe/ccx.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "pkm/core/error.hpp"
#include "pkm/fe/process.hpp"

namespace fs = std::filesystem;

namespace pkm::fe {

namespace {
const Program& calculix() {
  static const Program p{"CalculiX", "ccx", "--ccx", "PKM_CCX", "calculix-ccx"};
  return p;
}
}  // namespace

fs::path find_ccx(const CcxOptions& opt) { return find_program(calculix(), opt.executable); }

CcxRun run_ccx(const fs::path& dir, const std::string& job, const CcxOptions& opt) {
  CcxRun run;
  run.executable = find_ccx(opt);
  if (!fs::exists(dir / (job + ".inp"))) throw ToolError(3, fmt::format("no deck {} to solve", (dir / (job + ".inp")).string()));
  int threads = opt.threads;
  if (threads <= 0) {
    const char* env = std::getenv("OMP_NUM_THREADS");
    threads = env && std::atoi(env) > 0 ? std::atoi(env) : 2;
  }
  const std::string nt = std::to_string(threads);
  const ProcessRun p = run_program(run.executable, {"-i", job}, dir, dir / (job + ".log"),
                                   {{"OMP_NUM_THREADS", nt},
                                    {"CCX_NPROC_EQUATION_SOLVER", nt},
                                    {"CCX_NPROC_STIFFNESS", nt},
                                    {"CCX_NPROC_RESULTS", nt}});
  run.seconds = p.seconds;
  run.log = p.log;
  std::string first_error;
  {
    std::stringstream s(run.log);
    std::string line;
    while (std::getline(s, line))
      if (line.find("*ERROR") != std::string::npos) {
        first_error = line;
        std::string next;
        if (std::getline(s, next)) first_error += " " + next;
        break;
      }
  }
  std::string why = p.failure("ccx", run.executable);
  if (!first_error.empty()) why += (why.empty() ? "" : "; ") + std::string("ccx reported: ") + first_error;
  if (why.empty() && !fs::exists(dir / (job + ".dat"))) why = "ccx wrote no .dat file";
  if (!why.empty())
    throw ToolError(3, fmt::format("the CalculiX solve of {} failed: {} (see {})", (dir / (job + ".inp")).string(), why,
                                   p.log_path.string()));
  return run;
}

double StepDisplacements::at(int node, int dof) const {
  const auto it = u.find(node);
  return it == u.end() ? 0.0 : it->second[static_cast<std::size_t>(dof - 1)];
}

namespace {
// Fortran prints 3-digit exponents without the 'E' (1.234567-100): put it back.
double parse_fortran(const std::string& tok, bool& ok) {
  std::string s = tok;
  if (s.find_first_of("eEdD") == std::string::npos) {
    const auto p = s.find_last_of("+-");
    if (p != std::string::npos && p > 0) s.insert(p, "E");
  }
  for (auto& c : s)
    if (c == 'D' || c == 'd') c = 'E';
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  ok = end == s.c_str() + s.size() && !s.empty();
  return v;
}
}  // namespace

std::vector<StepDisplacements> read_dat(const fs::path& dat, std::size_t expected_steps) {
  std::ifstream f(dat);
  if (!f) throw ToolError(3, fmt::format("ccx result file {} is missing", dat.string()));
  std::vector<StepDisplacements> steps;
  std::string line;
  StepDisplacements* cur = nullptr;
  while (std::getline(f, line)) {
    if (line.find("displacements") != std::string::npos && line.find("for set") != std::string::npos) {
      steps.emplace_back();
      cur = &steps.back();
      const auto p = line.find("time");
      if (p != std::string::npos) {
        bool ok = false;
        std::stringstream s(line.substr(p + 4));
        std::string tok;
        s >> tok;
        cur->time = parse_fortran(tok, ok);
      }
      continue;
    }
    if (!cur) continue;
    std::stringstream s(line);
    std::string tok;
    if (!(s >> tok)) continue;  // blank line inside a block
    char* end = nullptr;
    const long node = std::strtol(tok.c_str(), &end, 10);
    if (*end != '\0' || node <= 0) {
      cur = nullptr;  // another kind of block begins
      continue;
    }
    std::array<double, 6> v{};
    std::size_t k = 0;
    bool ok = true;
    while (s >> tok && k < 6) {
      v[k++] = parse_fortran(tok, ok);
      if (!ok) break;
    }
    if (!ok || k < 3) throw ToolError(3, fmt::format("{}: cannot read the line '{}'", dat.string(), line));
    cur->u[static_cast<int>(node)] = v;
  }
  if (steps.size() < expected_steps)
    throw ToolError(3, fmt::format("{} holds {} displacement blocks, expected {} (one per step): the solve did not finish",
                                   dat.string(), steps.size(), expected_steps));
  return steps;
}

}  // namespace pkm::fe
