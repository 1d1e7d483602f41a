#include "motion.hpp"

#include <fmt/format.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>

#include "pkm/core/error.hpp"

namespace pkm::fe::detail {

Motion platform_motion(const Deck& d, const Vec3& o) {
  Motion m;
  m.translation_node = d.platform_translation_node;
  m.translation_point = o;
  for (int k = 0; k < 3; ++k) m.rotations.push_back({d.platform_rotation_node, k + 1, Vec3::Unit(k), o});
  return m;
}

Motion free_body(Deck& d, const Vec3& c) {
  Motion m;
  m.translation_node = d.add_node(c);
  m.translation_point = c;
  const int r = d.add_node(c);
  for (int k = 0; k < 3; ++k) m.rotations.push_back({r, k + 1, Vec3::Unit(k), c});
  return m;
}

Motion through_joint(Deck& d, const Motion& body, const stiffness::JointRotations& joint, const std::string& where) {
  require(joint.axes.size() <= 3,
          fmt::format("{}: joint {} frees {} rotations; at most 3 are possible", where, joint.type, joint.axes.size()));
  require(joint.point.allFinite(), fmt::format("{}: joint {} centre is not finite", where, joint.type));
  Motion m = body;
  if (joint.axes.empty()) return m;
  Eigen::Matrix<double, 3, Eigen::Dynamic> A(3, static_cast<Eigen::Index>(joint.axes.size()));
  for (std::size_t i = 0; i < joint.axes.size(); ++i) {
    const Vec3& a = joint.axes[i];
    require(a.allFinite() && a.norm() > 1e-12, fmt::format("{}: joint {} axis {} is zero or not finite", where, joint.type, i + 1));
    A.col(static_cast<Eigen::Index>(i)) = a.normalized();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
  require(svd.singularValues().minCoeff() > 1e-9,
          fmt::format("{}: the rotation axes of joint {} are not independent", where, joint.type));
  const int jn = d.add_node(joint.point);
  for (std::size_t i = 0; i < joint.axes.size(); ++i) {
    Vec3 a = A.col(static_cast<Eigen::Index>(i));
    for (int k = 0; k < 3; ++k)
      if (std::abs(a(k)) < 1e-13) a(k) = 0.0;  // round-off of rotated axes (fe-calculix pitfall)
    m.rotations.push_back({jn, static_cast<int>(i) + 1, a.normalized(), joint.point});
  }
  for (int k = static_cast<int>(joint.axes.size()) + 1; k <= 3; ++k) d.fixed.emplace_back(jn, k);
  return m;
}

void attach_translations(Deck& d, int node, const Motion& m) {
  const Vec3 x = d.nodes[static_cast<std::size_t>(node - 1)];
  for (int k = 0; k < 3; ++k) {
    std::vector<Term> t{{node, k + 1, 1.0}};
    if (m.translation_node > 0) t.push_back({m.translation_node, k + 1, -1.0});
    for (const auto& r : m.rotations) {
      const Vec3 v = r.axis.cross(x - r.point);  // displacement of x per unit q
      t.push_back({r.node, r.dof, -v(k)});
    }
    d.add_equation(std::move(t));
  }
}

void attach_rotations(Deck& d, int node, const Motion& m) {
  for (int k = 0; k < 3; ++k) {
    std::vector<Term> t{{node, k + 4, 1.0}};
    for (const auto& r : m.rotations) t.push_back({r.node, r.dof, -r.axis(k)});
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
  for (const auto& r : m.rotations) {
    Vec6 col;
    col << r.axis.cross(c - r.point), (Ic / W) * r.axis;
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
