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

/// Compliance of the segment as a cantilever loaded at its start p0, in its local frame:
/// for a wrench w0 = [f; m] about p0 (local axes) carried through the whole segment, the
/// strain energy is U = 1/2 w0^T G w0 with
///   G = integral_0^L T(s)^T H T(s) ds,  internal wrench at s: [f; m + s (f x e_z)],
/// i.e. m_x(s) = m_x + s f_y, m_y(s) = m_y - s f_x (Timoshenko beam: axial, two shears, two
/// bendings, torsion). Closed form, exact. G is a diagonal plus the couplings G(1,3) = G(3,1)
/// (f_y with m_x) and G(0,4) = G(4,0) (f_x with m_y); the struct keeps only those.
struct Cantilever {
  Vec6 diag;
  double c13 = 0, c04 = 0;
  Mat6 dense() const {
    Mat6 G = diag.asDiagonal();
    G(1, 3) = G(3, 1) = c13;
    G(0, 4) = G(4, 0) = c04;
    return G;
  }
  /// G * X for a 6 x k X, using the sparsity.
  template <typename Derived>
  typename Derived::PlainObject apply(const Eigen::MatrixBase<Derived>& X) const {
    typename Derived::PlainObject Y = diag.asDiagonal() * X;
    Y.row(1) += c13 * X.row(3);
    Y.row(3) += c13 * X.row(1);
    Y.row(0) += c04 * X.row(4);
    Y.row(4) += c04 * X.row(0);
    return Y;
  }
};

inline Cantilever cantilever_compliance(double L, const Vec6& H) {
  Cantilever G;
  const double L2 = 0.5 * L * L, L3 = L * L * L / 3.0;
  G.diag << L * H(0) + L3 * H(4),  // f_x: shear x + bending about y
      L * H(1) + L3 * H(3),        // f_y: shear y + bending about x
      L * H(2),                    // axial
      L * H(3), L * H(4), L * H(5);  // bending x, bending y, torsion
  G.c13 = L2 * H(3);
  G.c04 = -L2 * H(4);
  return G;
}

/// Strain-energy compliance of a straight segment for a basis of wrenches carried through it:
///   C_jk = integral_0^L w_j(s)^T H w_k(s) ds                    (seed 000, eqs. 7-10, 13-15)
/// with w_j(s) the internal force and moment at the section s (moment about the section
/// centre, local frame) due to the unit wrench j. Computed as C = Wl^T G Wl with Wl the basis
/// moved to p0 in local axes and G the cantilever compliance (exact: the moment is linear in s).
/// \param seg the segment. \param frame columns local x,y,z (seg.local_frame(), passed so a
/// caller can compute it once). \param G cantilever_compliance(seg.length(), H).
/// \param W_O 6 x k wrench basis about the origin O (N, N*mm).
/// \return k x k compliance in the units of the basis (mm/N, 1/N, rad/(N*mm)).
template <typename Derived>
using BasisCompliance = Eigen::Matrix<double, Derived::ColsAtCompileTime, Derived::ColsAtCompileTime, 0,
                                      Derived::MaxColsAtCompileTime, Derived::MaxColsAtCompileTime>;

template <typename Derived>
BasisCompliance<Derived> segment_compliance(const Vec3& p0, const Mat3& frame, const Cantilever& G,
                                            const Eigen::MatrixBase<Derived>& W_O) {
  using Basis = Eigen::Matrix<double, 6, Derived::ColsAtCompileTime, 0, 6, Derived::MaxColsAtCompileTime>;
  const Eigen::Index k = W_O.cols();
  Basis Wl(6, k);
  for (Eigen::Index j = 0; j < k; ++j) {
    const Vec3 f = W_O.col(j).template head<3>();
    const Vec3 m0 = W_O.col(j).template tail<3>() - p0.cross(f);
    Wl.col(j) << frame.transpose() * f, frame.transpose() * m0;
  }
  const Basis GW = G.apply(Wl);
  const BasisCompliance<Derived> C = Wl.transpose() * GW;
  return C;
}

/// Convenience overload computing the frame and G from the segment.
template <typename Derived>
BasisCompliance<Derived> segment_compliance(const Segment& seg, const Eigen::MatrixBase<Derived>& W_O) {
  return segment_compliance(seg.p0, seg.local_frame(),
                            cantilever_compliance(seg.length(), section_compliance(seg.section, seg.material)), W_O);
}

/// The same integral by n-point Gauss-Legendre quadrature over the segment (n = 1..5), for
/// checks: exact for n >= 2 since the integrand is quadratic in s.
Eigen::MatrixXd segment_compliance_quadrature(const Segment& seg, const Eigen::MatrixXd& W_O, int n);

}  // namespace pkm::beam
