#pragma once
/// \file Straight beam segment and its strain-energy compliance for any wrench basis.
#include "pkm/beam/section.hpp"
#include "pkm/spatial/types.hpp"

namespace pkm::beam {

/// A straight elastic beam from p0 to p1 (world frame, mm). Its local frame has z along
/// p1 - p0 and x along the part of `x_hint` normal to z (the section's principal x axis).
struct Segment {
  Vec3 p0 = Vec3::Zero();
  Vec3 p1 = Vec3::UnitZ();
  Vec3 x_hint = Vec3::UnitX();
  Section section;
  Material material;

  double length() const { return (p1 - p0).norm(); }
  /// Columns: local x, y, z in world coordinates.
  Mat3 local_frame() const;
};

/// Diagonal section compliance H = diag(1/(G Asx), 1/(G Asy), 1/(E A), 1/(E Ix), 1/(E Iy),
/// 1/(G J)) for the local internal wrench [fx fy fz mx my mz] (1/N per mm, 1/(N*mm^2) per mm).
Vec6 section_compliance(const Section& s, const Material& m);

/// Strain-energy compliance of a straight segment for a basis of wrenches carried through it:
///   C_jk = integral_0^L w_j(s)^T H w_k(s) ds                    (seed 000, eqs. 7-10, 13-15)
/// with w_j(s) the internal force and moment at the section s (moment about the section
/// centre, local frame) due to the unit wrench j. The moment is linear in s, so the integral
/// is computed exactly in closed form.
/// \param seg the segment. \param frame columns local x,y,z (seg.local_frame(), passed so a
/// caller can compute it once). \param W_O 6 x k wrench basis about the origin O (N, N*mm).
/// \return k x k compliance in the units of the basis (mm/N, 1/N, rad/(N*mm)).
template <typename Derived>
using BasisCompliance = Eigen::Matrix<double, Derived::ColsAtCompileTime, Derived::ColsAtCompileTime, 0,
                                      Derived::MaxColsAtCompileTime, Derived::MaxColsAtCompileTime>;

template <typename Derived>
BasisCompliance<Derived> segment_compliance(const Segment& seg, const Mat3& frame, const Vec6& H, const Eigen::MatrixBase<Derived>& W_O) {
  using Basis = Eigen::Matrix<double, 6, Derived::ColsAtCompileTime, 0, 6, Derived::MaxColsAtCompileTime>;
  const double L = seg.length();
  const Vec3 e = frame.col(2);
  const Eigen::Index k = W_O.cols();
  // Internal wrench at s: force f, moment m_O - X(s) x f with X(s) = p0 + s e.
  // a: value at s = 0 (local frame); b: derivative d/ds = [0; f x e].
  Basis a(6, k), b(6, k);
  for (Eigen::Index j = 0; j < k; ++j) {
    const Vec3 f = W_O.col(j).template head<3>();
    const Vec3 m0 = W_O.col(j).template tail<3>() - seg.p0.cross(f);
    a.col(j) << frame.transpose() * f, frame.transpose() * m0;
    b.col(j) << Vec3::Zero(), frame.transpose() * f.cross(e);
  }
  const auto Hd = H.asDiagonal();
  // C = L a'Ha + L^2/2 (a'Hb + b'Ha) + L^3/3 b'Hb
  const BasisCompliance<Derived> aHb = a.transpose() * Hd * b;
  const BasisCompliance<Derived> C = L * (a.transpose() * Hd * a) + (0.5 * L * L) * (aHb + aHb.transpose()) +
                    (L * L * L / 3.0) * (b.transpose() * Hd * b);
  return C;
}

/// The same integral by n-point Gauss-Legendre quadrature over the segment (n = 1..5), for
/// checks: exact for n >= 2 since the integrand is quadratic in s.
Eigen::MatrixXd segment_compliance_quadrature(const Segment& seg, const Eigen::MatrixXd& W_O, int n);

}  // namespace pkm::beam
