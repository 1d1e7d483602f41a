#include "pkm/stiffness/assembly.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <fmt/format.h>

#include "pkm/core/error.hpp"
#include "pkm/spatial/screw.hpp"

namespace pkm::stiffness {

Mat6 assemble_stiffness(const std::vector<Limb>& limbs) {
  Mat6 K = Mat6::Zero();
  for (const auto& limb : limbs) {
    const Eigen::MatrixXd C = limb_compliance(limb);
    const Eigen::MatrixXd W = limb.W_O;
    Eigen::LDLT<Eigen::MatrixXd> ldlt(C);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0))
      throw PoseError(PoseStatus::singular, "limb " + limb.name + ": compliance is not positive definite");
    K += W * ldlt.solve(W.transpose());
  }
  return 0.5 * (K + K.transpose());
}

Mat6 compliance_at(const Mat6& C_O, const Vec3& P) {
  const Mat6 Y = spatial::twist_transport(Vec3::Zero(), P);
  return Y * C_O * Y.transpose();
}

Conditioning conditioning(const Mat6& K_O, const Vec3& o) {
  const Mat6 Y = spatial::twist_transport(o, Vec3::Zero());  // D_O = Y D_o
  const Mat6 K = Y.transpose() * K_O * Y;                     // K at o
  Conditioning c;
  const double tt = K.block<3, 3>(0, 0).trace(), rr = K.block<3, 3>(3, 3).trace();
  double Lk = tt > 0 && rr > 0 ? std::sqrt(rr / tt) : 1.0;
  if (!(Lk > 0) || !std::isfinite(Lk)) Lk = 1.0;
  c.length = Lk;
  Vec6 sc;
  sc << 1, 1, 1, 1 / Lk, 1 / Lk, 1 / Lk;
  const Mat6 Ks = sc.asDiagonal() * (0.5 * (K + K.transpose())) * sc.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Mat6> es(Ks);
  const Vec6 ev = es.eigenvalues();
  c.span = ev(0) > 0 ? ev(5) / ev(0) : INFINITY;
  // the twist of the smallest eigenvalue: scaled v = [d; Lk theta]
  const Vec6 v = es.eigenvectors().col(0);
  c.soft << v.head<3>(), v.tail<3>() / Lk;
  return c;
}

PoseStatus conditioning_status(double span, const Vec6& D_o, double size) {
  if (!(span <= ill_conditioned_span)) return PoseStatus::ill_conditioned;
  if (!(D_o.tail<3>().stableNorm() <= small_rotation)) return PoseStatus::ill_conditioned;
  if (!(D_o.head<3>().stableNorm() <= small_displacement * size)) return PoseStatus::ill_conditioned;
  return PoseStatus::ok;
}

namespace {

/// "x", "y", "z" when the unit vector is within 8 deg of an axis (either sense), else
/// "[0.71, 0.71, 0]" (largest component positive).
std::string direction_words(Vec3 a) {
  const double n = a.norm();
  if (!(n > 0)) return "[0, 0, 0]";
  a /= n;
  Eigen::Index k = 0;
  a.cwiseAbs().maxCoeff(&k);
  if (std::abs(a(k)) > 0.99) return std::string(1, "xyz"[k]);
  if (a(k) < 0) a = -a;
  auto c = [](double x) { return std::abs(x) < 0.005 ? std::string("0") : fmt::format("{:.2f}", x); };
  return fmt::format("[{}, {}, {}]", c(a.x()), c(a.y()), c(a.z()));
}

}  // namespace

std::string soft_direction_text(const Conditioning& c) {
  const Vec3 d = c.soft.head<3>(), th = c.soft.tail<3>();
  const double t2 = d.squaredNorm(), r2 = (c.length * th).squaredNorm();  // scaled metric
  const double fr = r2 / std::max(t2 + r2, 1e-300);
  if (fr > 0.9) return fmt::format("mostly rotation about {} at o", direction_words(th));
  if (fr < 0.1) return fmt::format("mostly translation along {} at o", direction_words(d));
  return fmt::format("translation along {} with rotation about {} at o ({:.0f} % rotation, lengths scaled by {:.3g} mm)",
                     direction_words(d), direction_words(th), 100 * fr, c.length);
}

std::string ill_conditioned_reason(const Conditioning& c, const Vec6& D_o, double size) {
  std::vector<std::string> why;
  if (!(c.span <= ill_conditioned_span))
    why.push_back(fmt::format("the stiffness eigenvalues span {:.1f} decades, beyond the {:.0f} of the "
                              "ill-conditioned threshold (soft direction: {})",
                              std::log10(c.span), std::log10(ill_conditioned_span), soft_direction_text(c)));
  const double rot = D_o.tail<3>().stableNorm(), disp = D_o.head<3>().stableNorm();
  if (!(rot <= small_rotation))
    why.push_back(fmt::format("the deformation under the given wrench rotates the platform by {:.3g} rad, beyond "
                              "the small-displacement range ({:g} rad)",
                              rot, small_rotation));
  if (!(disp <= small_displacement * size))
    why.push_back(fmt::format("the deformation under the given wrench moves o by {:.3g} mm, beyond the "
                              "small-displacement range ({:g} % of the machine's size {:.4g} mm)",
                              disp, 100 * small_displacement, size));
  std::string s;
  for (const auto& w : why) s += (s.empty() ? "" : "; ") + w;
  return s;
}

namespace {
void check_positive_definite(const Mat6& K, const Eigen::LLT<Mat6>& llt, const Vec3& o) {
  bool ok = llt.info() == Eigen::Success;
  if (ok) {
    const Mat6 L = llt.matrixL();
    for (int i = 0; i < 6; ++i) ok = ok && pivot_ok(L, K, i);
  }
  if (ok) {
    // and unit-consistently: the eigenvalues of K with its rotation rows and columns scaled by
    // the length sqrt(tr K_rr / tr K_tt) (a collapsed direction that mixes translation and
    // rotation does not always show in a single pivot)
    const double Lk = std::sqrt(std::max(K.block<3, 3>(3, 3).trace(), 0.0) / std::max(K.block<3, 3>(0, 0).trace(), 1e-300));
    if (Lk > 0 && std::isfinite(Lk)) {
      Vec6 sc;
      sc << 1, 1, 1, 1 / Lk, 1 / Lk, 1 / Lk;
      const Mat6 Ks = sc.asDiagonal() * K * sc.asDiagonal();
      const Vec6 ev = Eigen::SelfAdjointEigenSolver<Mat6>(Ks, Eigen::EigenvaluesOnly).eigenvalues();
      ok = ev(0) > singular_tolerance * ev(5);
    }
  }
  if (!ok)
    throw PoseError(PoseStatus::singular,
                    fmt::format("the stiffness matrix is singular at this pose (a platform motion meets no limb "
                                "stiffness): the soft direction is {}; the pose is at or next to a singularity",
                                soft_direction_text(conditioning(K, o))));
}
}  // namespace

Result evaluate(const std::vector<Limb>& limbs, const Vec3& o, const Vec6& W_o) {
  require(W_o.allFinite(), "the wrench has a non-finite component");
  require(o.allFinite(), "the platform origin is not finite");
  require(W_o.squaredNorm() > 0, "the wrench is zero: give at least one non-zero component");
  Result r;
  r.o = o;
  r.W_o = W_o;
  r.K_O = assemble_stiffness(limbs);
  Eigen::LLT<Mat6> llt(r.K_O);
  check_positive_definite(r.K_O, llt, o);
  r.conditioning = conditioning(r.K_O, o);
  const Mat6 C_O = llt.solve(Mat6::Identity());
  // W_O = X W_o (X: wrench transport o -> O), D_o = X^T D_O, so C_o = X^T C_O X.
  const Mat6 X = spatial::wrench_transport(o, Vec3::Zero());
  r.C_o = X.transpose() * C_O * X;
  r.C_o = 0.5 * (r.C_o + r.C_o.transpose());
  r.K_o = r.C_o.inverse();
  r.K_o = 0.5 * (r.K_o + r.K_o.transpose());
  const Vec6 W_O = X * W_o;
  const Vec6 D_O = llt.solve(W_O);
  r.D_o = X.transpose() * D_O;
  r.work = W_o.dot(r.D_o);
  r.vsi = 1.0 / W_O.dot(D_O);
  for (const auto& limb : limbs) {
    const Eigen::MatrixXd C = limb_compliance(limb);
    const Eigen::MatrixXd W = limb.W_O;
    // f_i = K_i J_wi^T D_O  (eqs. 19, 22)
    r.limb_wrench_magnitudes.push_back(C.ldlt().solve(W.transpose() * D_O));
  }
  // nothing non-finite leaves here: a result that overflows is the input's problem (a wrench,
  // a reference point or moduli at the edge of floating point), named
  bool finite = r.C_o.allFinite() && r.K_o.allFinite() && r.D_o.allFinite() && std::isfinite(r.vsi) &&
                std::isfinite(r.work);
  for (const auto& f : r.limb_wrench_magnitudes) finite = finite && f.allFinite();
  if (!finite)
    throw InvalidInput(fmt::format(
        "the results overflow in floating point for this input (wrench [{:g}, {:g}, {:g}] N, [{:g}, {:g}, {:g}] N*mm "
        "at o = [{:g}, {:g}, {:g}] mm; largest stiffness entry {:.3g}): rescale the wrench, or check the "
        "machine's sizes and moduli",
        W_o(0), W_o(1), W_o(2), W_o(3), W_o(4), W_o(5), o(0), o(1), o(2), r.K_O.cwiseAbs().maxCoeff()));
  return r;
}

}  // namespace pkm::stiffness
