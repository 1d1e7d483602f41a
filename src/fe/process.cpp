// One way to find and run the FE check's external programs (ccx, gmsh): fork, change into the
// work folder, send both output streams to the log, exec; wait through EINTR.
#include "pkm/fe/process.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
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

fs::path find_program(const Program& program, const std::string& given) {
  std::string exe = given;
  std::string origin = program.flag;
  if (exe.empty()) {
    if (const char* env = std::getenv(program.env.c_str()); env && *env) {
      exe = env;
      origin = "$" + program.env;
    } else {
      exe = program.executable;
      origin = "the default";
    }
  }
  if (exe.find('/') != std::string::npos) {
    if (is_executable(exe)) return fs::absolute(exe);
    throw ToolError(2, fmt::format("{} executable '{}' (from {}) does not exist or is not executable; install {} "
                                   "(scripts/setup.sh) or give the right path with {} or {}",
                                   program.name, exe, origin, program.package, program.flag, program.env));
  }
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path p = fs::path(dir) / exe;
    if (is_executable(p)) return p;
  }
  throw ToolError(2, fmt::format("{} executable '{}' (from {}) was not found on PATH; install {} "
                                 "(scripts/setup.sh: apt-get install {}) or give its path with {} or {}",
                                 program.name, exe, origin, program.package, program.package, program.flag,
                                 program.env));
}

std::string ProcessRun::failure(const std::string& name, const fs::path& exe) const {
  if (signal != 0) return fmt::format("{} was killed by signal {} ({})", name, signal, strsignal(signal));
  if (exit_status == 127) return fmt::format("{} could not be executed ({})", name, exe.string());
  if (exit_status != 0) return fmt::format("{} exited with status {}", name, exit_status);
  return {};
}

ProcessRun run_program(const fs::path& exe, const std::vector<std::string>& args, const fs::path& dir,
                       const fs::path& log, const std::vector<std::pair<std::string, std::string>>& env) {
  ProcessRun run;
  // absolute: the child changes into `dir` before it opens the log
  run.log_path = fs::absolute(log);
  const std::string exe_s = exe.string();
  std::vector<char*> argv;  // built before fork(): the child only calls async-signal-safe functions
  argv.push_back(const_cast<char*>(exe_s.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw ToolError(3, fmt::format("cannot start {}: {}", exe_s, std::strerror(errno)));
  if (pid == 0) {
    // child: cd into the work folder, send output to the log, exec the program
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    const int fd = ::open(run.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    for (const auto& [k, v] : env) ::setenv(k.c_str(), v.c_str(), 1);
    ::execv(exe_s.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (WIFEXITED(status)) run.exit_status = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
  std::ifstream f(run.log_path);
  std::stringstream s;
  s << f.rdbuf();
  run.log = s.str();
  return run;
}

}  // namespace pkm::fe
