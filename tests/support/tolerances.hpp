#pragma once
// Every tolerance of the suite, one constant per check, with its reason and the value
// measured when it was set (g++ 12 -O3 -march=native, this machine). A bound sits just above
// what is measured, so that a change of the computed numbers makes the test fail.
// Generic comparison helpers: support/near.hpp.

#include <limits>

namespace pkm::test::tol {

/// Machine epsilon. A round-off bound is a stated multiple of it times the problem's scale
/// (for example 100 eps |K|), never one build's measurement: another compiler, -march or FMA
/// contraction rounds differently (a bound set at 8x a -march=native measurement failed on a
/// plain build). The measured-value rule (just above what is measured) is for model errors.
inline constexpr double eps = std::numeric_limits<double>::epsilon();
/// The multiple used for the round-off of a few dozen floating-point operations.
inline constexpr double roundoff = 100 * eps;

/// 2-UPR-PRU stiffness (tests/machines/upr_pru).
namespace upr_pru {
/// sum_i W_i C_i^-1 W_i^T against its transpose and against assemble_stiffness (relative to
/// the largest entry): round-off of one 6x6 product per limb, 50 eps (1.1e-14). Measured:
/// 3.4e-16 (worst entry, 24 poses).
inline constexpr double k_symmetry = 50 * eps;
}  // namespace upr_pru

/// CalculiX finite-element check (tests/fe).
namespace fe {
/// Beam model against the analytic model on the 2-UPR-PRU (Table 3 cases and random poses):
/// the same section assumptions, so only ccx's printed digits (7) and the solve's round-off
/// differ. Measured worst: 6.5e-6 (C entry, random poses), 1.1e-6 (Table 3 cases).
inline constexpr double beam_machine = 1e-5;
/// One inclined cantilever, C and D entries. Measured: 5.2e-7 (C), 1.3e-6 (D).
inline constexpr double beam_cantilever = 3e-6;
/// Three multi-segment limbs with rigid gaps and joints. Measured: 3.9e-6 (C), 8.5e-7 (D).
inline constexpr double beam_multisegment = 1e-5;
/// Beam FE against Table 3's theory rows (non-zero entries): case 3 differs from the paper's
/// printed theory by up to 0.18 % (seed-000 note 6), cases 1-2 by the printed digits.
/// (Kept from before; not re-measured here.)
inline constexpr double table3_theory = 2e-3;
}  // namespace fe

/// MuJoCo cross-check of the 3PTT-2R dynamics (tests/mujoco).
namespace mujoco {
/// Efforts of MuJoCo's constrained dynamics against pkm's inverse dynamics, relative on
/// every effort (issue 3 (c)).
inline constexpr double effort = 1e-8;
/// Loop-closure residual at the states set (m, m/s^2).
inline constexpr double closure = 1e-12;
/// mj_inverse with soft equality constraints is not the reference: its screw forces are off
/// by more than this (relative). Measured: 26 (10 random states).
inline constexpr double mj_inverse_off = 10;
/// ... and it leaves more than this on unactuated joints (N or N m). Measured: 530.
inline constexpr double mj_inverse_unactuated = 100;
}  // namespace mujoco

}  // namespace pkm::test::tol

namespace pkm::test::ptt {
/// Test tolerances for the 3PTT-2R dynamics and kinematics (tests/machines/ptt3_2r).
struct PttTol {
  static constexpr double fd_central = 1e-6;          ///< central differences with h ~ 1e-4..1e-5 (relative)
  static constexpr double second_formulation = 1e-6;  ///< Lagrange (FD of M and U) vs Kane, relative
  /// the same quantity through different arithmetic (M q'' + C q' + G against Kane's sum, the
  /// coupling parts): round-off, 100 eps relative to the quantity (1e-9 before it was written as a
  /// multiple of eps). Measured: 3.5e-15 (15.6 eps, the worst entry over the trajectory).
  static constexpr double roundoff = 100 * tol::eps;
  /// joint_space's M against the polarised kinetic energy (relative to the largest entry), and
  /// the normalised couplings of both: round-off, amplified by the polarisation's differences
  /// of kinetic energies (M_ij = T(e_i + e_j) - T(e_i) - T(e_j), against the largest entry):
  /// 4500 eps (1e-12, the value before it was written as a multiple of eps). Measured: 2.9e-13
  /// (worst entry of M), 2.8e-16 (couplings).
  static constexpr double inertia_from_energy = 4500 * tol::eps;
};
}  // namespace pkm::test::ptt
