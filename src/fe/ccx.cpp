#include "pkm/fe/ccx.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "pkm/core/error.hpp"

namespace fs = std::filesystem;

namespace pkm::fe {

namespace {
bool is_executable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}
}  // namespace

fs::path find_ccx(const CcxOptions& opt) {
  std::string exe = opt.executable;
  std::string origin = "--ccx";
  if (exe.empty()) {
    if (const char* env = std::getenv("PKM_CCX"); env && *env) {
      exe = env;
      origin = "$PKM_CCX";
    } else {
      exe = "ccx";
      origin = "the default";
    }
  }
  if (exe.find('/') != std::string::npos) {
    if (is_executable(exe)) return fs::absolute(exe);
    throw ToolError(2, fmt::format("CalculiX executable '{}' (from {}) does not exist or is not executable; install "
                                   "calculix-ccx (scripts/setup.sh) or give the right path with --ccx or PKM_CCX",
                                   exe, origin));
  }
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path p = fs::path(dir) / exe;
    if (is_executable(p)) return p;
  }
  throw ToolError(2, fmt::format("CalculiX executable '{}' (from {}) was not found on PATH; install calculix-ccx "
                                 "(scripts/setup.sh: apt-get install calculix-ccx) or give its path with --ccx or PKM_CCX",
                                 exe, origin));
}

CcxRun run_ccx(const fs::path& dir, const std::string& job, const CcxOptions& opt) {
  CcxRun run;
  run.executable = find_ccx(opt);
  if (!fs::exists(dir / (job + ".inp"))) throw ToolError(3, fmt::format("no deck {} to solve", (dir / (job + ".inp")).string()));
  // absolute: the child changes into `dir` before it opens the log
  const fs::path log_path = fs::absolute(dir / (job + ".log"));
  int threads = opt.threads;
  if (threads <= 0) {
    const char* env = std::getenv("OMP_NUM_THREADS");
    threads = env && std::atoi(env) > 0 ? std::atoi(env) : 2;
  }
  const std::string nt = std::to_string(threads);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw ToolError(3, fmt::format("cannot start {}: {}", run.executable.string(), std::strerror(errno)));
  if (pid == 0) {
    // child: cd into the work folder, send output to the log, exec ccx
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    ::setenv("OMP_NUM_THREADS", nt.c_str(), 1);
    ::setenv("CCX_NPROC_EQUATION_SOLVER", nt.c_str(), 1);
    ::setenv("CCX_NPROC_STIFFNESS", nt.c_str(), 1);
    ::setenv("CCX_NPROC_RESULTS", nt.c_str(), 1);
    const std::string exe = run.executable.string();
    ::execl(exe.c_str(), exe.c_str(), "-i", job.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  {
    std::ifstream f(log_path);
    std::stringstream s;
    s << f.rdbuf();
    run.log = s.str();
  }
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
  std::string why;
  if (WIFSIGNALED(status))
    why = fmt::format("ccx was killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
  else if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    why = fmt::format("ccx could not be executed ({})", run.executable.string());
  else if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    why = fmt::format("ccx exited with status {}", WEXITSTATUS(status));
  if (!first_error.empty()) why += (why.empty() ? "" : "; ") + std::string("ccx reported: ") + first_error;
  if (why.empty() && !fs::exists(dir / (job + ".dat"))) why = "ccx wrote no .dat file";
  if (!why.empty())
    throw ToolError(3, fmt::format("the CalculiX solve of {} failed: {} (see {})", (dir / (job + ".inp")).string(), why,
                                   log_path.string()));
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
