#pragma once
/// \file Rigid-body inverse dynamics of the 3PTT-2R and its joint-space form (seed 001,
/// eqs. 4-6, 17-22, 25-31, done completely: full 5x5 M, link spin, head coupling).
///
/// The machine layer builds 12 bodies and their partial velocities with respect to the
/// generalized speeds u = x_dot = [p_dot (mm/s), w1, w2 (rad/s)] and hands them to the
/// generic Kane layer (pkm/dynamics/kane.hpp). Actuator efforts follow from virtual work,
/// J_a^T tau = F* - F_g - J_tip^T F with J_a = blockdiag(J, I2) (q_dot = J_a x_dot).
///
/// Effort units: tau = [F1 F2 F3 (N, on the screws, positive lifting the saddle), T_C T_A
/// (N*mm, motor torque on the C / A axis)]. F_tip: force the workpiece exerts on the tool tip, N.
#include <array>
#include <string>

#include "pkm/dynamics/kane.hpp"
#include "pkm/machines/ptt3_2r/kinematics.hpp"

namespace pkm::machines::ptt3_2r {

/// Bodies: 0..2 saddles, 3..8 links (leg i: 3 + 2i at -w/2 t_i, 4 + 2i at +w/2 t_i),
/// 9 platform, 10 head body H1 (C axis), 11 head body H2 (A axis, spindle, tool).
inline constexpr std::size_t kBodies = 12;
using Bodies = std::array<dynamics::RigidBody, kBodies>;
using Motions = std::array<dynamics::BodyMotion<5>, kBodies>;

/// The 12 rigid bodies of the model (masses t, inertias t*mm^2 in each body's frame; the
/// link frame has its z axis along the link).
Bodies bodies(const Model& m);
/// "saddle1".."saddle3", "link1a", "link1b", ..., "platform", "head_C", "head_A".
const char* body_name(std::size_t b);

/// Poses and partial velocities of every body at kin for task rates x_dot (5): each body's
/// Jv, Jw (3 x 5) wrt x_dot, and the bias accelerations Jv_dot x_dot, Jw_dot x_dot.
void body_motions(const Model& m, const Kinematics& kin, const Vec5& x_dot, Motions& out);

/// Actuator efforts and their split (each 5: N on the screws, N*mm on the head axes).
/// total = gravity + inertial + coriolis + external, where (eq. 22 in actuator coordinates)
/// inertial = M(q) q_ddot, coriolis = C(q, q_dot) q_dot, gravity = G(q), external = -J_tip_q^T F.
struct Effort {
  Vec5 total = Vec5::Zero();
  Vec5 gravity = Vec5::Zero();
  Vec5 inertial = Vec5::Zero();
  Vec5 coriolis = Vec5::Zero();
  Vec5 external = Vec5::Zero();
};

/// Result of one inverse-dynamics evaluation.
struct InverseDynamics {
  PoseStatus status = PoseStatus::ok;
  std::string message;     ///< why the pose failed (empty when ok)
  Vec5 q = Vec5::Zero();       ///< [s1 s2 s3 (mm) th1 th2 (rad)]
  Vec5 q_dot = Vec5::Zero();   ///< mm/s, rad/s
  Vec5 q_ddot = Vec5::Zero();  ///< mm/s^2, rad/s^2
  Effort tau;
};

/// Inverse dynamics at task position x (mm, rad), rates x_dot (mm/s, rad/s), accelerations
/// x_ddot (mm/s^2, rad/s^2) with the tool-tip force F_tip (N). Never throws for a bad pose:
/// status/message as inverse_kinematics (efforts zero then).
InverseDynamics inverse_dynamics(const Model& m, const Vec5& x, const Vec5& x_dot, const Vec5& x_ddot,
                                 const Vec3& F_tip);
/// Same, throwing PoseError when the pose is not ok and InvalidInput for non-finite input.
InverseDynamics inverse_dynamics_checked(const Model& m, const Vec5& x, const Vec5& x_dot, const Vec5& x_ddot,
                                         const Vec3& F_tip);

/// Fast path for sweeps: efforts at an already computed, ok kin (no allocation). `bodies_`
/// from bodies(m); `work` is scratch.
void inverse_dynamics(const Model& m, const Bodies& bodies_, const Kinematics& kin, const Vec5& x_dot,
                      const Vec5& x_ddot, const Vec3& F_tip, Motions& work, Effort& out);

/// Joint-space form of eq. 22 in q = [s1 s2 s3 th1 th2]:
///   M(q) q_ddot + C(q, q_dot) q_dot + G(q) = tau + J_tip_q^T F_tip.
struct JointSpace {
  Vec5 q = Vec5::Zero();
  Vec5 q_dot = Vec5::Zero();
  Mat5 M = Mat5::Zero();   ///< full, symmetric positive definite (t; t*mm; t*mm^2), incl. reflected drive inertia
  Mat5 C = Mat5::Zero();   ///< Coriolis/centrifugal matrix from Christoffel symbols (M_dot - 2C skew)
  Vec5 Cqd = Vec5::Zero(); ///< C q_dot (N; N*mm)
  Vec5 G = Vec5::Zero();   ///< dU/dq (N; N*mm)
  Mat35 J_tip_q = Mat35::Zero();  ///< tool-tip Jacobian in actuator rates, v_tip = J_tip_q q_dot
};
/// Joint-space terms at an ok kin for task rates x_dot (C from the exact velocity-product
/// force by polarisation: Gamma_ijk then C_ij = sum_k Gamma_ijk q_dot_k).
JointSpace joint_space(const Model& m, const Kinematics& kin, const Vec5& x_dot);

/// Generalized inertia in task speeds, M_x = sum Jv^T m Jv + Jw^T I Jw (5 x 5, without drive inertia).
Mat5 task_inertia(const Model& m, const Kinematics& kin);

/// Dynamic-coupling report at one point (seed 001's "coupling factors", made quantitative).
struct Coupling {
  Mat5 normalized = Mat5::Zero();   ///< |M_ij| / sqrt(M_ii M_jj), diagonal 1
  double max_normalized = 0;        ///< largest off-diagonal entry of `normalized`
  Vec5 cross_force = Vec5::Zero();  ///< sum_{j != i} M_ij q_ddot_j: effort axis i feels from the others' accelerations
  double coriolis_share = 0;        ///< |C q_dot|_1 / (|M q_ddot|_1 + |C q_dot|_1), 0 at rest (screw rows, N)
};
Coupling coupling(const JointSpace& js, const Vec5& q_ddot);

/// Kinetic energy T (N*mm) at kin for task rates x_dot, including the drive inertia.
double kinetic_energy(const Model& m, const Kinematics& kin, const Vec5& x_dot);
/// Gravity potential U = -sum m g . com (N*mm).
double potential_energy(const Model& m, const Kinematics& kin);

}  // namespace pkm::machines::ptt3_2r
