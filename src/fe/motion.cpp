#include "motion.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "pkm/core/error.hpp"

namespace pkm::fe::detail {

Vec6 FreeTerm::twist_O() const {
  Vec6 t;
  t << point.cross(axis) + slide, axis;
  return t;
}

FreeTerm twist_term(int node, int dof, const Vec6& xi_O) {
  FreeTerm t;
  t.node = node;
  t.dof = dof;
  const Vec3 v = xi_O.head<3>(), w = xi_O.tail<3>();
  const double w2 = w.squaredNorm();
  if (w2 == 0) {
    t.slide = v;
    return t;
  }
  t.axis = w;
  t.point = w.cross(v) / w2;      // the point of the screw axis nearest to O
  t.slide = (w.dot(v) / w2) * w;  // pitch translation
  return t;
}

Motion platform_motion(const Deck& d, const Vec3& o) {
  Motion m;
  m.translation_node = d.platform_translation_node;
  m.translation_point = o;
  for (int k = 0; k < 3; ++k) m.terms.push_back({d.platform_rotation_node, k + 1, Vec3::Unit(k), o, Vec3::Zero()});
  return m;
}

Motion free_body(Deck& d, const Vec3& c) {
  Motion m;
  m.translation_node = d.add_node(c);
  m.translation_point = c;
  const int r = d.add_node(c);
  for (int k = 0; k < 3; ++k) m.terms.push_back({r, k + 1, Vec3::Unit(k), c, Vec3::Zero()});
  return m;
}

namespace {
// Unit, independent directions (rotation axes or slides) of a joint, with round-off cleaned.
std::vector<Vec3> checked_directions(const std::vector<Vec3>& dirs, const char* what, const stiffness::JointRotations& joint,
                                     const std::string& where) {
  require(dirs.size() <= 3, fmt::format("{}: joint {} frees {} {}; at most 3 are possible", where, joint.type, dirs.size(), what));
  std::vector<Vec3> out;
  if (dirs.empty()) return out;
  Eigen::Matrix<double, 3, Eigen::Dynamic> A(3, static_cast<Eigen::Index>(dirs.size()));
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const Vec3& a = dirs[i];
    require(a.allFinite() && a.norm() > 1e-12,
            fmt::format("{}: joint {} {} {} is zero or not finite", where, joint.type, what, i + 1));
    A.col(static_cast<Eigen::Index>(i)) = a.normalized();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
  require(svd.singularValues().minCoeff() > 1e-9,
          fmt::format("{}: the {} of joint {} are not independent", where, what, joint.type));
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    Vec3 a = A.col(static_cast<Eigen::Index>(i));
    for (int k = 0; k < 3; ++k)
      if (std::abs(a(k)) < 1e-13) a(k) = 0.0;  // round-off of rotated axes (fe-calculix pitfall)
    out.push_back(a.normalized());
  }
  return out;
}
}  // namespace

Motion through_joint(Deck& d, const Motion& body, const stiffness::JointRotations& joint, const std::string& where) {
  require(joint.point.allFinite(), fmt::format("{}: joint {} centre is not finite", where, joint.type));
  // rotations and slides together are independent twists when each set is independent
  // (sum c_i [p x a_i; a_i] + sum s_j [t_j; 0] = 0 forces c = 0, then s = 0)
  const auto axes = checked_directions(joint.axes, "rotation axes", joint, where);
  const auto slides = checked_directions(joint.slides, "slide directions", joint, where);
  Motion m = body;
  if (!axes.empty()) {
    const int jn = d.add_node(joint.point);
    for (std::size_t i = 0; i < axes.size(); ++i) m.terms.push_back({jn, static_cast<int>(i) + 1, axes[i], joint.point, Vec3::Zero()});
    for (int k = static_cast<int>(axes.size()) + 1; k <= 3; ++k) d.fixed.emplace_back(jn, k);
  }
  if (!slides.empty()) {
    const int sn = d.add_node(joint.point);
    for (std::size_t i = 0; i < slides.size(); ++i)
      m.terms.push_back({sn, static_cast<int>(i) + 1, Vec3::Zero(), joint.point, slides[i]});
    for (int k = static_cast<int>(slides.size()) + 1; k <= 3; ++k) d.fixed.emplace_back(sn, k);
  }
  return m;
}

std::string junction_name(std::size_t index, std::size_t segments) {
  if (index == 0) return segments == 0 ? "between base and platform" : "at the base";
  if (index == segments) return "at the platform";
  return fmt::format("between segments {} and {}", index, index + 1);
}

Motion through_junction(Deck& d, const Motion& body, const stiffness::Junction& junction, const std::string& where,
                        std::size_t index, std::size_t segments) {
  Motion m = body;
  for (std::size_t j = 0; j < junction.size(); ++j)
    m = through_joint(d, m, junction[j],
                      fmt::format("{} joint {} ({} of {} {})", where, junction[j].type.empty() ? "?" : junction[j].type,
                                  j + 1, junction.size(), junction_name(index, segments)));
  return m;
}

Motion through_springs(Deck& d, const Motion& body, const stiffness::Limb& limb) {
  Motion m = body;
  for (std::size_t i = 0; i < limb.springs.size(); ++i) {
    const auto& sp = limb.springs[i];
    const std::string where = fmt::format("limb {} actuator spring {}", limb.name, i + 1);
    require(std::isfinite(sp.k) && sp.k > 0, fmt::format("{}: stiffness k = {} must be positive", where, sp.k));
    require(sp.twist_O.allFinite() && sp.twist_O.norm() > 1e-12,
            fmt::format("{}: the actuated twist is zero or not finite", where));
    Vec6 xi = sp.twist_O;
    for (int k = 0; k < 6; ++k)
      if (std::abs(xi(k)) < 1e-13 * xi.cwiseAbs().maxCoeff()) xi(k) = 0.0;  // round-off of rotated twists
    // the node sits at the screw axis point (or O for a translation); only DOF 1 is used
    const FreeTerm t = twist_term(0, 1, xi);
    const int n = d.add_node(t.point);
    d.springs.push_back({n, 1, sp.k});
    d.fixed.emplace_back(n, 2);
    d.fixed.emplace_back(n, 3);
    FreeTerm tn = t;
    tn.node = n;
    m.terms.push_back(tn);
  }
  return m;
}

void attach_rigid_limb(Deck& d, const Motion& base, const Motion& tip, const Motion& platform, const std::string& where) {
  require(base.translation_node == 0 && tip.translation_node == platform.translation_node &&
              tip.terms.size() >= platform.terms.size(),
          "fe: attach_rigid_limb needs a base motion from ground and a tip motion from the platform");
  // own DOFs: every base term (ground has none), then the tip terms after the platform's
  std::vector<FreeTerm> own(base.terms);
  for (std::size_t i = platform.terms.size(); i < tip.terms.size(); ++i) own.push_back(tip.terms[i]);
  const auto n = static_cast<Eigen::Index>(own.size());
  require(n >= 6,
          fmt::format("{}: a limb without elastic segments must be a rigid link whose actuator springs and passive "
                      "joints free six independent motions; it frees {}",
                      where, own.size()));
  // M q = V_O: base twist = tip twist, M = [base twists, -tip twists]
  Eigen::Matrix<double, 6, Eigen::Dynamic> M(6, n);
  for (Eigen::Index i = 0; i < n; ++i)
    M.col(i) = (static_cast<std::size_t>(i) < base.terms.size() ? 1.0 : -1.0) * own[static_cast<std::size_t>(i)].twist_O();
  // independence on a unit-free M: translation rows over a length scale, columns normalised
  double L = 1.0;
  for (const auto& t : own) L = std::max(L, t.point.norm());
  Eigen::MatrixXd S = M;
  S.topRows<3>() /= L;
  for (Eigen::Index c = 0; c < n; ++c) S.col(c).normalize();
  // the six dependent DOFs: the best-conditioned columns
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(S);
  std::vector<Eigen::Index> dep(6), rest;
  for (int k = 0; k < 6; ++k) dep[static_cast<std::size_t>(k)] = qr.colsPermutation().indices()(k);
  for (Eigen::Index c = 0; c < n; ++c)
    if (std::find(dep.begin(), dep.end(), c) == dep.end()) rest.push_back(c);
  Mat6 Sd, Md;
  for (int k = 0; k < 6; ++k) {
    Sd.col(k) = S.col(dep[static_cast<std::size_t>(k)]);
    Md.col(k) = M.col(dep[static_cast<std::size_t>(k)]);
  }
  const Vec6 sv = Eigen::JacobiSVD<Mat6>(Sd).singularValues();
  require(sv(5) > 1e-9 * sv(0),
          fmt::format("{}: a limb without elastic segments must be a rigid link whose actuator springs and passive "
                      "joints free six independent motions; they free fewer (a limb that would transmit a "
                      "constraint wrench needs an elastic segment; or a spring twist the joints already free)",
                      where));
  // platform twist about O from its DOFs: translation node [e_k; 0], terms twist_O()
  std::vector<Term> pdofs;
  Eigen::Matrix<double, 6, Eigen::Dynamic> P(6, static_cast<Eigen::Index>(3 + platform.terms.size()));
  auto add_col = [&](int node, int dof, const Vec6& col) {
    P.col(static_cast<Eigen::Index>(pdofs.size())) = col;
    pdofs.push_back({node, dof, 0.0});
  };
  for (int k = 0; k < 3; ++k) add_col(platform.translation_node, k + 1, (Vec6() << Vec3::Unit(k), Vec3::Zero()).finished());
  for (const auto& t : platform.terms) add_col(t.node, t.dof, t.twist_O());
  const Mat6 Mi = Md.inverse();
  const Eigen::MatrixXd H = Mi * P;
  for (int k = 0; k < 6; ++k) {
    const auto& q = own[static_cast<std::size_t>(dep[static_cast<std::size_t>(k)])];
    std::vector<Term> eq{{q.node, q.dof, 1.0}};
    for (std::size_t j = 0; j < pdofs.size(); ++j)
      eq.push_back({pdofs[j].node, pdofs[j].dof, -H(k, static_cast<Eigen::Index>(j))});
    for (const Eigen::Index c : rest) {
      const double g = Mi.row(k).dot(M.col(c));
      const auto& r = own[static_cast<std::size_t>(c)];
      eq.push_back({r.node, r.dof, g});
    }
    d.add_equation(std::move(eq));
  }
}

void attach_translations(Deck& d, int node, const Motion& m) {
  const Vec3 x = d.nodes[static_cast<std::size_t>(node - 1)];
  for (int k = 0; k < 3; ++k) {
    std::vector<Term> t{{node, k + 1, 1.0}};
    if (m.translation_node > 0) t.push_back({m.translation_node, k + 1, -1.0});
    for (const auto& r : m.terms) {
      const Vec3 v = r.axis.cross(x - r.point) + r.slide;  // displacement of x per unit q
      t.push_back({r.node, r.dof, -v(k)});
    }
    d.add_equation(std::move(t));
  }
}

void attach_rotations(Deck& d, int node, const Motion& m) {
  for (int k = 0; k < 3; ++k) {
    std::vector<Term> t{{node, k + 4, 1.0}};
    for (const auto& r : m.terms) t.push_back({r.node, r.dof, -r.axis(k)});
    d.add_equation(std::move(t));
  }
}

void attach_distributing(Deck& d, const std::vector<int>& face, const std::vector<double>& w, const Vec3& c,
                         const Motion& m) {
  require(face.size() >= 3 && face.size() == w.size(), "fe: a distributing coupling needs >= 3 weighted face nodes");
  const Eigen::Index n = static_cast<Eigen::Index>(face.size());
  double W = 0;
  for (double wi : w) W += wi;
  require(W > 0, "fe: distributing coupling weights sum to zero");
  // rows: 3 mean-translation equations, 3 least-squares-rotation equations, each divided by W.
  // Face part F (6 x 3n) times face displacements = body part B (6 x nb) times body DOFs.
  Mat3 Ic = Mat3::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec3 r = d.nodes[static_cast<std::size_t>(face[static_cast<std::size_t>(i)] - 1)] - c;
    Ic += w[static_cast<std::size_t>(i)] * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  }
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(6, 3 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double wi = w[static_cast<std::size_t>(i)] / W;
    const Vec3 r = d.nodes[static_cast<std::size_t>(face[static_cast<std::size_t>(i)] - 1)] - c;
    F.block<3, 3>(0, 3 * i) = wi * Mat3::Identity();
    F.block<3, 3>(3, 3 * i) = wi * skew(r);
  }
  // body side: u(c) and Ic/W phi, as coefficients of the body DOFs
  std::vector<Term> body;  // node/dof list; coefficients in B
  Eigen::MatrixXd B(6, 0);
  auto add_body = [&](int node, int dof, const Vec6& col) {
    B.conservativeResize(6, B.cols() + 1);
    B.col(B.cols() - 1) = col;
    body.push_back({node, dof, 0.0});
  };
  if (m.translation_node > 0)
    for (int k = 0; k < 3; ++k) {
      Vec6 col = Vec6::Zero();
      col(k) = 1.0;
      add_body(m.translation_node, k + 1, col);
    }
  for (const auto& r : m.terms) {
    Vec6 col;
    col << r.axis.cross(c - r.point) + r.slide, (Ic / W) * r.axis;
    add_body(r.node, r.dof, col);
  }
  // choose 6 well-conditioned dependent face DOFs and solve for them, so that each dependent
  // DOF appears in exactly one equation (no circular elimination inside ccx)
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(F);
  require(qr.rank() == 6, "fe: a distributing coupling face is degenerate (its nodes do not span a plane)");
  std::vector<Eigen::Index> dep(6);
  for (int k = 0; k < 6; ++k) dep[static_cast<std::size_t>(k)] = qr.colsPermutation().indices()(k);
  Eigen::Matrix<double, 6, 6> A;
  for (int k = 0; k < 6; ++k) A.col(k) = F.col(dep[static_cast<std::size_t>(k)]);
  const Eigen::MatrixXd Ainv = A.inverse();
  const Eigen::MatrixXd G = Ainv * F;  // identity on the dependent columns
  const Eigen::MatrixXd H = Ainv * B;
  for (int k = 0; k < 6; ++k) {
    const Eigen::Index jd = dep[static_cast<std::size_t>(k)];
    std::vector<Term> t{{face[static_cast<std::size_t>(jd / 3)], static_cast<int>(jd % 3) + 1, 1.0}};
    for (Eigen::Index j = 0; j < 3 * n; ++j) {
      if (std::find(dep.begin(), dep.end(), j) != dep.end()) continue;
      t.push_back({face[static_cast<std::size_t>(j / 3)], static_cast<int>(j % 3) + 1, G(k, j)});
    }
    for (std::size_t j = 0; j < body.size(); ++j)
      t.push_back({body[j].node, body[j].dof, -H(k, static_cast<Eigen::Index>(j))});
    d.add_equation(std::move(t));
  }
}

}  // namespace pkm::fe::detail
