#pragma once
/// \file Running CalculiX (ccx) on a deck and reading its printed displacements.
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace pkm::fe {

struct CcxOptions {
  /// ccx executable: a path, or a name looked up on PATH. Empty: $PKM_CCX if set, else "ccx".
  std::string executable;
  /// Threads for ccx (OMP_NUM_THREADS, CCX_NPROC_EQUATION_SOLVER, CCX_NPROC_STIFFNESS,
  /// CCX_NPROC_RESULTS). 0: keep $OMP_NUM_THREADS if set, else 2.
  int threads = 0;
};

/// Resolves the ccx executable (see CcxOptions::executable). Throws ToolError (exit code 2)
/// naming what was looked for when it does not exist or is not executable.
std::filesystem::path find_ccx(const CcxOptions& opt = {});

struct CcxRun {
  std::filesystem::path executable;
  double seconds = 0;  ///< wall time of the ccx process, s
  std::string log;     ///< ccx's stdout and stderr (also written to <job>.log)
};

/// Runs `ccx -i job` in `dir` (where job.inp must exist). Throws ToolError (exit 3) when ccx
/// fails: non-zero exit, a crash, an *ERROR line, or no .dat file; the message quotes the first
/// error line and names the log file.
CcxRun run_ccx(const std::filesystem::path& dir, const std::string& job, const CcxOptions& opt = {});

/// Displacements of one step: node -> its printed DOF values (3 for solid-only nodes, 6 when
/// the node has rotations; missing entries are zero).
struct StepDisplacements {
  double time = 0;
  std::map<int, std::array<double, 6>> u;
  double at(int node, int dof) const;  ///< 0 when not printed
};

/// Reads every "displacements" block of a ccx .dat file, in step order. Throws ToolError (3)
/// if the file is missing or has fewer than `expected_steps` blocks.
std::vector<StepDisplacements> read_dat(const std::filesystem::path& dat, std::size_t expected_steps);

}  // namespace pkm::fe
