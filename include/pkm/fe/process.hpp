#pragma once
/// \file The external programs of the FE check (CalculiX's ccx, gmsh): finding one (a path given
/// on the command line, an environment variable, or a name on PATH) and running it in a work
/// folder with its output captured to a log file. Used by ccx.cpp and solid_model.cpp.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace pkm::fe {

/// How an external program is found and named in messages.
struct Program {
  std::string name;         ///< in messages: "CalculiX", "gmsh"
  std::string executable;   ///< the default executable name looked up on PATH: "ccx", "gmsh"
  std::string flag;         ///< the CLI flag that gives it: "--ccx"
  std::string env;          ///< the environment variable that gives it: "PKM_CCX"
  std::string package;      ///< the Debian package that installs it: "calculix-ccx"
};

/// Resolves `program`: `given` (a path, or a name looked up on PATH) when not empty, else
/// $<env> when set, else the default name on PATH. Throws ToolError (exit code 2) naming the
/// program, what was looked for and where it came from when it does not exist or is not
/// executable. A path is returned absolute (the run changes into its work folder).
std::filesystem::path find_program(const Program& program, const std::string& given);

/// How one run of a program ended.
struct ProcessRun {
  std::filesystem::path log_path;  ///< absolute: stdout and stderr of the program
  std::string log;                 ///< the log's contents
  double seconds = 0;              ///< wall time, s
  int exit_status = -1;            ///< exit status when it exited, else -1
  int signal = 0;                  ///< the signal that killed it, else 0
  bool ok() const { return exit_status == 0 && signal == 0; }
  /// Why it failed, naming `name` ("ccx was killed by signal 11 (...)", "ccx could not be
  /// executed (...)", "ccx exited with status 1"); empty when ok().
  std::string failure(const std::string& name, const std::filesystem::path& exe) const;
};

/// Runs `exe args...` with `dir` as its working folder, its stdout and stderr written to
/// `log` (relative paths are taken in the caller's folder), the variables `env` set for it
/// only. Waits for it (a signal to pkm does not abandon the child: the wait resumes; an
/// interrupted pkm stops at its next interruption point after the program ends). Throws
/// ToolError (exit 3) when the process cannot be started; every other outcome is in the result.
ProcessRun run_program(const std::filesystem::path& exe, const std::vector<std::string>& args,
                       const std::filesystem::path& dir, const std::filesystem::path& log,
                       const std::vector<std::pair<std::string, std::string>>& env = {});

}  // namespace pkm::fe
