#pragma once
/// \file Error types thrown at the public boundary of pkm.
///
/// Each type maps to one CLI exit code: InvalidInput -> 2, PoseError -> 3.
/// Inside sweeps, pkm reports a per-pose status instead of throwing.
#include <stdexcept>
#include <string>

namespace pkm {

/// A malformed or physically impossible input: a bad flag value, a NaN, a negative length,
/// a zero modulus, a malformed machine or states file. CLI exit code 2.
class InvalidInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Why a pose cannot be evaluated, or why its result needs care.
///  - ok: evaluated, well conditioned;
///  - unreachable: the limbs cannot meet the platform (outside the workspace);
///  - singular: a wrench system loses rank, the stiffness is not positive definite, or a limb
///    is at full stretch or fold (boundary singularity);
///  - ill_conditioned: evaluated, but the stiffness is near singular (eigenvalue span beyond
///    the documented threshold) or the deformation leaves the small-displacement range;
///  - limit: the loops close but a joint is outside its `limits`.
enum class PoseStatus { ok = 0, unreachable = 1, singular = 2, ill_conditioned = 3, limit = 4 };

/// Text form used in CSV files and messages: "ok", "unreachable", "singular",
/// "ill-conditioned", "limit".
const char* to_string(PoseStatus s);

/// A pose outside the workspace (unreachable, joint limit) or at a singularity. CLI exit code 3.
class PoseError : public std::runtime_error {
 public:
  PoseError(PoseStatus status, const std::string& what) : std::runtime_error(what), status_(status) {}
  PoseStatus status() const { return status_; }

 private:
  PoseStatus status_;
};

/// An external tool (ccx, gmsh) missing or failing. CLI exit code 3 when the solve failed,
/// 2 when the tool is not installed.
class ToolError : public std::runtime_error {
 public:
  ToolError(int exit_code, const std::string& what) : std::runtime_error(what), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

/// Throws InvalidInput with `what` unless `cond` holds.
inline void require(bool cond, const std::string& what) {
  if (!cond) throw InvalidInput(what);
}

}  // namespace pkm
