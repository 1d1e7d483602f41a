#pragma once
/// \file Kane's equations (virtual work over partial velocities) for any set of rigid bodies.
///
/// For bodies b with mass m_b, world inertia I_b = R_b I R_b^T, partial velocities Jv_b, Jw_b:
///   generalized inertia   M = sum_b Jv^T m Jv + Jw^T I Jw                          (N x N)
///   inertia force         F* = sum_b Jv^T m a + Jw^T (I alpha + w x I w)           (N)
///   gravity force         F_g = sum_b Jv^T m g
/// and Kane's equations read  F_active + F_g - F* = 0  (seed 001, eqs. 4, 25). Header-only
/// templates over the number of generalized speeds N so the per-point path uses fixed sizes.
#include <array>
#include <cstddef>

#include "pkm/dynamics/rigid_body.hpp"

namespace pkm::dynamics {

template <int N>
using VecN = Eigen::Matrix<double, N, 1>;
template <int N>
using MatN = Eigen::Matrix<double, N, N>;

/// Generalized inertia M = sum Jv^T m Jv + Jw^T I_w Jw (N x N, symmetric).
template <int N, std::size_t B>
MatN<N> generalized_inertia(const std::array<RigidBody, B>& bodies, const std::array<BodyMotion<N>, B>& motion) {
  MatN<N> M = MatN<N>::Zero();
  for (std::size_t b = 0; b < B; ++b) {
    const auto& mo = motion[b];
    M.noalias() += bodies[b].mass * (mo.Jv.transpose() * mo.Jv);
    const Mat3 Iw = mo.R * bodies[b].inertia * mo.R.transpose();
    M.noalias() += mo.Jw.transpose() * (Iw * mo.Jw);
  }
  return M;
}

/// Generalized inertia force F* = sum Jv^T m (Jv u_dot + a_bias) + Jw^T (I (Jw u_dot +
/// alpha_bias) + w x I w) for speeds u and their rates u_dot (N).
template <int N, std::size_t B>
VecN<N> generalized_inertia_force(const std::array<RigidBody, B>& bodies, const std::array<BodyMotion<N>, B>& motion, const VecN<N>& u,
                                  const VecN<N>& u_dot) {
  VecN<N> F = VecN<N>::Zero();
  for (std::size_t b = 0; b < B; ++b) {
    const auto& mo = motion[b];
    const Vec3 a = mo.Jv * u_dot + mo.a_bias;
    F.noalias() += mo.Jv.transpose() * (bodies[b].mass * a);
    const Mat3 Iw = mo.R * bodies[b].inertia * mo.R.transpose();
    const Vec3 w = mo.Jw * u;
    const Vec3 al = mo.Jw * u_dot + mo.alpha_bias;
    F.noalias() += mo.Jw.transpose() * (Iw * al + w.cross(Iw * w));
  }
  return F;
}

/// Generalized gravity force F_g = sum Jv^T m g, g in mm/s^2 (N).
template <int N, std::size_t B>
VecN<N> generalized_gravity_force(const std::array<RigidBody, B>& bodies, const std::array<BodyMotion<N>, B>& motion, const Vec3& g) {
  VecN<N> F = VecN<N>::Zero();
  for (std::size_t b = 0; b < B; ++b) F.noalias() += motion[b].Jv.transpose() * (bodies[b].mass * g);
  return F;
}

/// The three Kane sums of one inverse-dynamics evaluation in a single pass over the bodies
/// (each body's world inertia formed once): F*(u, u_dot), M y and F_g (each N).
template <int N>
struct KaneTerms {
  VecN<N> inertia_force = VecN<N>::Zero();  ///< F* = M u_dot + velocity-product terms
  VecN<N> inertia_times = VecN<N>::Zero();  ///< M y
  VecN<N> gravity = VecN<N>::Zero();        ///< F_g = sum Jv^T m g
};
template <int N, std::size_t B>
KaneTerms<N> kane_terms(const std::array<RigidBody, B>& bodies, const std::array<BodyMotion<N>, B>& motion,
                        const VecN<N>& u, const VecN<N>& u_dot, const VecN<N>& y, const Vec3& g) {
  KaneTerms<N> k;
  for (std::size_t b = 0; b < B; ++b) {
    const auto& mo = motion[b];
    const double m = bodies[b].mass;
    const Vec3 f = m * (mo.Jv * u_dot + mo.a_bias);
    k.inertia_force.noalias() += mo.Jv.transpose() * f;
    k.inertia_times.noalias() += mo.Jv.transpose() * (m * (mo.Jv * y));
    k.gravity.noalias() += mo.Jv.transpose() * (m * g);
    if (bodies[b].inertia.isZero(0.0)) continue;  // point mass
    const Mat3 Iw = mo.R * bodies[b].inertia * mo.R.transpose();
    const Vec3 w = mo.Jw * u;
    k.inertia_force.noalias() += mo.Jw.transpose() * (Iw * (mo.Jw * u_dot + mo.alpha_bias) + w.cross(Iw * w));
    k.inertia_times.noalias() += mo.Jw.transpose() * (Iw * (mo.Jw * y));
  }
  return k;
}

/// Kinetic energy T = sum 1/2 m |v|^2 + 1/2 w . I w (N*mm = mJ).
template <int N, std::size_t B>
double kinetic_energy(const std::array<RigidBody, B>& bodies, const std::array<BodyMotion<N>, B>& motion, const VecN<N>& u) {
  double T = 0;
  for (std::size_t b = 0; b < B; ++b) {
    const auto& mo = motion[b];
    const Vec3 v = mo.Jv * u;
    const Vec3 w = mo.Jw * u;
    const Mat3 Iw = mo.R * bodies[b].inertia * mo.R.transpose();
    T += 0.5 * bodies[b].mass * v.squaredNorm() + 0.5 * w.dot(Iw * w);
  }
  return T;
}

/// Potential energy of gravity U = -sum m g . com (N*mm), zero at the world origin.
template <int N, std::size_t B>
double potential_energy(const std::array<RigidBody, B>& bodies, const std::array<BodyMotion<N>, B>& motion, const Vec3& g) {
  double U = 0;
  for (std::size_t b = 0; b < B; ++b) U -= bodies[b].mass * g.dot(motion[b].com);
  return U;
}

}  // namespace pkm::dynamics
