#pragma once
/// \file The finite-element check of one pose: build the deck from the machine's limbs, solve
/// it with CalculiX, verify every constraint equation on the solution, and return the 6x6
/// compliance at o and the deformation under the wrench, next to the analytic model's.
#include <filesystem>
#include <string>
#include <vector>

#include "pkm/fe/ccx.hpp"
#include "pkm/fe/deck.hpp"
#include "pkm/fe/model.hpp"
#include "pkm/stiffness/assembly.hpp"

namespace pkm::fe {

/// Worst violation of the deck's equations by a solution: for equation e in step s,
/// |sum_i c_i u_i| / max(sum_i |c_i u_i|, 1e-3 * the largest such sum of that step).
struct Residual {
  double max_relative = 0;
  std::size_t equation = 0;  ///< index into Deck::equations of the worst one
  std::size_t step = 0;      ///< 0-based step
};
Residual constraint_residual(const Deck& d, const std::vector<StepDisplacements>& u);

/// Tolerance of require_constraints: ccx prints 7 significant digits, so an honoured
/// equation shows about 1e-7; the pitfall of the fe-calculix note showed 2e-2.
inline constexpr double residual_tolerance = 1e-5;

/// Throws ToolError (exit 3) naming the equation, its terms and the step when the residual
/// exceeds `tol`: a solution that violates its constraints is an error, never a result.
void require_constraints(const Deck& d, const Residual& r, double tol = residual_tolerance);

enum class ModelKind { beam, solid };
const char* to_string(ModelKind m);
ModelKind parse_model(const std::string& s);  ///< "beam" | "solid"; InvalidInput otherwise

struct Options {
  ModelKind model = ModelKind::beam;
  Mesh mesh = Mesh::medium;                  ///< solid model only
  Coupling coupling = Coupling::distributing;  ///< solid model only
  CcxOptions ccx;
  std::string gmsh;            ///< gmsh executable for the solid model (empty: $PKM_GMSH or "gmsh")
  std::string job = "pkm_fe";  ///< file stem: <job>.inp, .dat, .log (and <job>_rod*.msh)
};

struct Result {
  ModelKind model = ModelKind::beam;
  Mat6 C_o = Mat6::Zero();  ///< compliance at o, columns = the six unit-wrench steps (mm/N, 1/N, rad/(N*mm))
  Vec6 D_o = Vec6::Zero();  ///< deformation at o under the wrench: [d_o (mm); theta (rad)]
  std::size_t nodes = 0, elements = 0, equations = 0;
  double solver_seconds = 0;  ///< wall time of ccx
  double mesh_seconds = 0;    ///< wall time of gmsh (solid model)
  double constraint_residual = 0;
  std::vector<std::filesystem::path> files;  ///< written into the work folder
};

/// Builds the deck for `limbs` with the platform reference point o, writes it (and the mesh)
/// into `dir`, runs ccx there, reads the results and checks the constraints. Seven steps: the
/// six unit wrenches at o, then W_o. Throws ToolError (2: ccx/gmsh missing; 3: failed solve or
/// violated constraints), InvalidInput (bad limbs or options).
Result solve(const std::vector<stiffness::Limb>& limbs, const Vec3& o, const Vec6& W_o, const Options& opt,
             const std::filesystem::path& dir);

/// The deck solve() writes (for inspection and tests); `dir` receives the solid meshes.
Deck build_deck(const std::vector<stiffness::Limb>& limbs, const Vec3& o, const Vec6& W_o, const Options& opt,
                const std::filesystem::path& dir, double* mesh_seconds = nullptr);

/// Entry-wise relative error |fe - ref| / max(|ref_ij|, 1e-3 sqrt(|ref_ii ref_jj|)): entries
/// that are zero in the reference are measured against the scale of their row and column.
Mat6 relative_error(const Mat6& fe, const Mat6& ref);
/// |fe_i - ref_i| / max(|ref_i|, 1e-3 max_j |ref_j| over the same kind: translations 0..2 or
/// rotations 3..5).
Vec6 relative_error(const Vec6& fe, const Vec6& ref);

struct Comparison {
  Result fe;
  stiffness::Result analytic;
  Mat6 C_rel = Mat6::Zero();
  Mat6 C_scaled = Mat6::Zero();  ///< scaled_error(fe.C_o, analytic.C_o)
  Vec6 D_rel = Vec6::Zero();
  double max_C_rel = 0, max_D_rel = 0;
  double max_C_scaled = 0;
};

/// Entry-wise error scaled by its row and column: |fe_ij - ref_ij| / sqrt(|ref_ii ref_jj|) (the
/// diagonal: the relative error). Independent of units and of the point; an entry that is zero
/// in the reference (a symmetry zero) is measured against the scale of its row and column, so
/// the noise of a solid mesh there (1e-4 of the scale) is not a disagreement.
Mat6 scaled_error(const Mat6& fe, const Mat6& ref);

/// The worst compliance entry of a comparison by scaled_error: C_o(row, col), row = displacement
/// component (x y z rx ry rz), col = unit wrench (Fx Fy Fz Mx My Mz).
struct WorstEntry {
  int row = 0, col = 0;
  double fe = 0, analytic = 0;
  double scaled = 0;    ///< scaled_error of the entry (the verdict's measure)
  double relative = 0;  ///< relative_error of the entry (as printed)
  std::string name() const;  ///< "C[rx,Fy]"
};
WorstEntry worst_entry(const Comparison& c);

/// Default tolerance of the verdict on the scaled compliance entries: the beam model
/// reproduces the strain-energy compliance to the 7 digits ccx prints (worst measured on the
/// gallery and random machines 6.5e-6), 1e-3 leaves room for hand-built decks; the solid model
/// differs from beam theory by its modelling (end faces, tetrahedra: diagonal 0.2-1.7 %), 5e-2.
inline constexpr double default_tolerance(ModelKind m) { return m == ModelKind::beam ? 1e-3 : 5e-2; }

/// Throws ToolError (exit 4) naming the worst entry, both values and its scaled error when it
/// exceeds `tol` (InvalidInput unless tol is finite and > 0): the check ran, the models
/// disagree.
void require_agreement(const Comparison& c, double tol);

/// The analytic model first (throws PoseError at a singular pose, before any file is
/// written), then solve(), and the relative errors.
Comparison compare(const std::vector<stiffness::Limb>& limbs, const Vec3& o, const Vec6& W_o, const Options& opt,
                   const std::filesystem::path& dir);

}  // namespace pkm::fe
