#include "pkm/beam/segment.hpp"

#include <array>

#include "pkm/core/error.hpp"

namespace pkm::beam {

Mat3 Segment::local_frame() const {
  const Vec3 z = (p1 - p0).normalized();
  Vec3 x = x_hint - x_hint.dot(z) * z;
  if (x.norm() < 1e-9 * x_hint.norm() || !(x.norm() > 0)) {
    // hint along the axis: take any normal (a circle does not care which)
    x = z.unitOrthogonal();
  }
  x -= x.dot(z) * z;  // once more: a hint near the axis leaves x.z ~ 1e-16 / offset after the first
  x.normalize();
  Mat3 F;
  F << x, z.cross(x), z;
  return F;
}

Vec6 section_compliance(const Section& s, const Material& m) {
  Vec6 H;
  H << 1.0 / (m.G * s.Asx), 1.0 / (m.G * s.Asy), 1.0 / (m.E * s.A), 1.0 / (m.E * s.Ix),
      1.0 / (m.E * s.Iy), 1.0 / (m.G * s.J);
  return H;
}

Eigen::MatrixXd segment_compliance_quadrature(const Segment& seg, const Eigen::MatrixXd& W_O, int n) {
  require(n >= 1 && n <= 5, "segment_compliance_quadrature: n must be 1..5");
  static const std::array<std::array<double, 5>, 5> x = {{{0, 0, 0, 0, 0},
                                                          {-0.5773502691896257, 0.5773502691896257, 0, 0, 0},
                                                          {-0.7745966692414834, 0, 0.7745966692414834, 0, 0},
                                                          {-0.8611363115940526, -0.3399810435848563,
                                                           0.3399810435848563, 0.8611363115940526, 0},
                                                          {-0.9061798459386640, -0.5384693101056831, 0,
                                                           0.5384693101056831, 0.9061798459386640}}};
  static const std::array<std::array<double, 5>, 5> w = {{{2, 0, 0, 0, 0},
                                                          {1, 1, 0, 0, 0},
                                                          {0.5555555555555556, 0.8888888888888888,
                                                           0.5555555555555556, 0, 0},
                                                          {0.3478548451374538, 0.6521451548625461,
                                                           0.6521451548625461, 0.3478548451374538, 0},
                                                          {0.2369268850561891, 0.4786286704993665,
                                                           0.5688888888888889, 0.4786286704993665,
                                                           0.2369268850561891}}};
  const Mat3 F = seg.local_frame();
  const Vec6 H = section_compliance(seg.section, seg.material);
  const double L = seg.length();
  const Eigen::Index k = W_O.cols();
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(k, k);
  Eigen::MatrixXd ws(6, k);
  for (int i = 0; i < n; ++i) {
    const double s = 0.5 * L * (x[n - 1][i] + 1.0);
    const Vec3 X = seg.p0 + s * F.col(2);
    for (Eigen::Index j = 0; j < k; ++j) {
      const Vec3 f = W_O.col(j).head<3>();
      const Vec3 mX = W_O.col(j).tail<3>() - X.cross(f);
      ws.col(j) << F.transpose() * f, F.transpose() * mX;
    }
    C += (0.5 * L * w[n - 1][i]) * ws.transpose() * H.asDiagonal() * ws;
  }
  return C;
}

}  // namespace pkm::beam
