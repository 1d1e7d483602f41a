#include "pkm/fe/check.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "pkm/core/error.hpp"
#include "pkm/fe/solid_model.hpp"
#include "pkm/io/output.hpp"

namespace fs = std::filesystem;

namespace pkm::fe {

const char* to_string(ModelKind m) { return m == ModelKind::beam ? "beam" : "solid"; }
ModelKind parse_model(const std::string& s) {
  if (s == "beam") return ModelKind::beam;
  if (s == "solid") return ModelKind::solid;
  throw InvalidInput(fmt::format("--model: expected beam or solid, got '{}'", s));
}

Residual constraint_residual(const Deck& d, const std::vector<StepDisplacements>& u) {
  Residual worst;
  for (std::size_t s = 0; s < u.size(); ++s) {
    std::vector<double> res(d.equations.size()), scale(d.equations.size());
    double step_scale = 0;
    for (std::size_t e = 0; e < d.equations.size(); ++e) {
      double r = 0, a = 0;
      for (const auto& t : d.equations[e].terms) {
        const double v = t.coef * u[s].at(t.node, t.dof);
        r += v;
        a += std::abs(v);
      }
      res[e] = std::abs(r);
      scale[e] = a;
      step_scale = std::max(step_scale, a);
    }
    if (step_scale == 0) continue;
    for (std::size_t e = 0; e < d.equations.size(); ++e) {
      const double rel = res[e] / std::max(scale[e], 1e-3 * step_scale);
      if (rel > worst.max_relative) worst = {rel, e, s};
    }
  }
  return worst;
}

void require_constraints(const Deck& d, const Residual& r, double tol) {
  if (r.max_relative <= tol) return;
  std::string terms;
  const auto& eq = d.equations.at(r.equation);
  for (std::size_t i = 0; i < eq.terms.size() && i < 8; ++i)
    terms += fmt::format("{}{:+.6g}*u(node {}, dof {})", i ? " " : "", eq.terms[i].coef, eq.terms[i].node, eq.terms[i].dof);
  if (eq.terms.size() > 8) terms += fmt::format(" ... ({} terms)", eq.terms.size());
  throw ToolError(3, fmt::format("the CalculiX solution violates its constraint equations: equation {} ({} = 0) has a "
                                 "relative residual {:.3g} in step {} (tolerance {:.1g}); the result is discarded",
                                 r.equation + 1, terms, r.max_relative, r.step + 1, tol));
}

namespace {
// A compliance from a sound solve is symmetric (Maxwell-Betti) and positive definite; a dropped
// load or constraint shows up here even when every equation holds.
void require_symmetric_positive(const Mat6& C) {
  const Mat6 A = C - C.transpose();
  double worst = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) worst = std::max(worst, std::abs(A(i, j)) / std::sqrt(std::abs(C(i, i) * C(j, j))));
  const Vec6 D = C.diagonal().cwiseAbs().cwiseSqrt().cwiseInverse();
  const Mat6 Cs = D.asDiagonal() * (0.5 * (C + C.transpose())) * D.asDiagonal();
  const double min_eig = Eigen::SelfAdjointEigenSolver<Mat6>(Cs).eigenvalues().minCoeff();
  if (!(worst < 1e-4) || !(min_eig > 0) || !C.allFinite())
    throw ToolError(3, fmt::format("the CalculiX compliance is not symmetric positive definite (asymmetry {:.3g}, smallest "
                                   "scaled eigenvalue {:.3g}): a load or constraint was lost in the solve; the result "
                                   "is discarded",
                                   worst, min_eig));
}
}  // namespace

Deck build_deck(const std::vector<stiffness::Limb>& limbs, const Vec3& o, const Vec6& W_o, const Options& opt,
                const fs::path& dir, double* mesh_seconds) {
  require(W_o.allFinite(), "fe: the wrench has a non-finite component");
  Deck d;
  if (opt.model == ModelKind::beam) {
    d = beam_deck(limbs, o);
    if (mesh_seconds) *mesh_seconds = 0;
  } else {
    SolidOptions so;
    so.mesh = opt.mesh;
    so.coupling = opt.coupling;
    so.gmsh = opt.gmsh;
    so.job = opt.job;
    auto sd = solid_deck(limbs, o, so, dir);
    d = std::move(sd.deck);
    if (mesh_seconds) *mesh_seconds = sd.mesh_seconds;
  }
  d.add_carriers();
  add_wrench_steps(d, check_wrenches(W_o));
  return d;
}

Result solve(const std::vector<stiffness::Limb>& limbs, const Vec3& o, const Vec6& W_o, const Options& opt,
             const fs::path& dir) {
  require(!opt.job.empty() && opt.job.find('/') == std::string::npos, "fe: the job name must be a plain file stem");
  find_ccx(opt.ccx);  // fail early (exit 2) when ccx is missing, before any meshing
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InvalidInput(fmt::format("cannot create the folder {}: {}", dir.string(), ec.message()));
  Result r;
  r.model = opt.model;
  const Deck d = build_deck(limbs, o, W_o, opt, dir, &r.mesh_seconds);
  const fs::path inp = dir / (opt.job + ".inp");
  io::atomic_write(inp, to_inp(d));
  const CcxRun run = run_ccx(dir, opt.job, opt.ccx);
  r.solver_seconds = run.seconds;
  const auto u = read_dat(dir / (opt.job + ".dat"), d.steps.size());
  const Residual res = constraint_residual(d, u);
  require_constraints(d, res);
  r.constraint_residual = res.max_relative;
  for (int c = 0; c < 6; ++c)
    for (int k = 0; k < 6; ++k)
      r.C_o(k, c) = u[static_cast<std::size_t>(c)].at(k < 3 ? d.platform_translation_node : d.platform_rotation_node, k % 3 + 1);
  for (int k = 0; k < 6; ++k)
    r.D_o(k) = u[6].at(k < 3 ? d.platform_translation_node : d.platform_rotation_node, k % 3 + 1);
  require_symmetric_positive(r.C_o);
  r.nodes = d.nodes.size() - d.carrier_count;
  r.elements = d.element_count();
  r.equations = d.equations.size();
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) r.files.push_back(e.path());
  return r;
}

Mat6 relative_error(const Mat6& fe, const Mat6& ref) {
  Mat6 e;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double floor = 1e-3 * std::sqrt(std::abs(ref(i, i) * ref(j, j)));
      const double den = std::max(std::abs(ref(i, j)), floor);
      e(i, j) = den > 0 ? std::abs(fe(i, j) - ref(i, j)) / den : std::abs(fe(i, j) - ref(i, j));
    }
  return e;
}

Vec6 relative_error(const Vec6& fe, const Vec6& ref) {
  Vec6 e;
  const double st = ref.head<3>().cwiseAbs().maxCoeff(), sr = ref.tail<3>().cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) {
    const double den = std::max(std::abs(ref(i)), 1e-3 * (i < 3 ? st : sr));
    e(i) = den > 0 ? std::abs(fe(i) - ref(i)) / den : std::abs(fe(i) - ref(i));
  }
  return e;
}

Comparison compare(const std::vector<stiffness::Limb>& limbs, const Vec3& o, const Vec6& W_o, const Options& opt,
                   const fs::path& dir) {
  Comparison c;
  c.analytic = stiffness::evaluate(limbs, o, W_o);
  c.fe = solve(limbs, o, W_o, opt, dir);
  c.C_rel = relative_error(c.fe.C_o, c.analytic.C_o);
  c.D_rel = relative_error(c.fe.D_o, c.analytic.D_o);
  c.max_C_rel = c.C_rel.maxCoeff();
  c.C_scaled = scaled_error(c.fe.C_o, c.analytic.C_o);
  c.max_C_scaled = c.C_scaled.maxCoeff();
  c.max_D_rel = c.D_rel.maxCoeff();
  return c;
}

std::string WorstEntry::name() const {
  static const char* rows[6] = {"x", "y", "z", "rx", "ry", "rz"};
  static const char* cols[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  return fmt::format("C[{},{}]", rows[row], cols[col]);
}

Mat6 scaled_error(const Mat6& fe, const Mat6& ref) {
  Mat6 e;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double den = std::sqrt(std::abs(ref(i, i) * ref(j, j)));
      const double diff = std::abs(fe(i, j) - ref(i, j));
      e(i, j) = den > 0 ? diff / den : diff;
    }
  return e;
}

WorstEntry worst_entry(const Comparison& c) {
  int row = 0, col = 0;
  double worst = -1;
  for (int j = 0; j < 6 && !std::isnan(worst); ++j)
    for (int i = 0; i < 6; ++i)
      if (!(c.C_scaled(i, j) <= worst)) {  // a NaN is the worst entry
        row = i;
        col = j;
        worst = c.C_scaled(i, j);
        if (std::isnan(worst)) break;
      }
  WorstEntry w;
  w.row = row;
  w.col = col;
  w.fe = c.fe.C_o(row, col);
  w.analytic = c.analytic.C_o(row, col);
  w.scaled = worst;
  w.relative = c.C_rel(row, col);
  return w;
}

void require_agreement(const Comparison& c, double tol) {
  require(std::isfinite(tol) && tol > 0, fmt::format("--tolerance: expected a finite number > 0, got {}", tol));
  const WorstEntry w = worst_entry(c);
  if (w.scaled <= tol) return;
  throw ToolError(4, fmt::format("the FE ({} model) and analytic compliances disagree: {} is {:.7g} (FE) against "
                                 "{:.7g} (analytic), an error of {:.3g} of its row/column scale (relative error "
                                 "{:.3g}), beyond the tolerance {:.3g}",
                                 to_string(c.fe.model), w.name(), w.fe, w.analytic, w.scaled, w.relative, tol));
}

}  // namespace pkm::fe
