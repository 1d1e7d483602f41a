#pragma once
/// \file Rigid-body dynamics of any format-1 machine (closed chains, with or without a serial
/// head): actuator efforts by Kane's equations over the machine's bodies, and the task-space form
///   M(x) x_ddot + C(x, x_dot) x_dot + G(x) = J_a^T tau + J_tool^T W_tool
/// with the full coupled M (the reflected drive inertias included).
///
/// The speeds are the task rates x_dot (mm/s, rad/s, Machine::task order); each body's twist is
/// a linear map of them (mechanism/rates.hpp), T_b x_dot, and its spatial acceleration
/// T_b x_ddot + a_b(x_dot). With the spatial inertia M_b of a body about O,
///   M = sum_b T_b^T M_b T_b + sum_drives I_d U_d^T U_d,
///   C x_dot = sum_b T_b^T W_b(velocity-product accelerations) + drives,
///   G = -sum_b T_b^T [m g; c x m g].
/// J_a: actuator rates per unit task rate (a limb's actuated freedom; a head joint's own rate).
///
/// Internal units (mm, t, t*mm^2, s, N, N*mm). Efforts tau: N along a prismatic actuator's axis,
/// N*mm about a revolute one's: the effort the drive applies to the link after it.
#include <Eigen/Core>
#include <Eigen/LU>
#include <string>
#include <vector>

#include "pkm/core/error.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/mechanism/rates.hpp"

namespace pkm::dynamics {

/// One rigid body of the machine and the link it rides on.
struct MachineBody {
  enum class Carrier { limb, platform, head };
  std::string name;  ///< the joint whose `body` it is, or "platform"
  Carrier carrier = Carrier::limb;
  int limb = -1, joint = -1;     ///< limb and joint (limb), or head joint (head)
  double mass = 0;               ///< t
  Vec3 com_home = Vec3::Zero();  ///< mm, B at home
  Mat3 inertia_home = Mat3::Zero();  ///< about the COM, B's axes at home, t*mm^2
};

/// One actuator: a limb's actuated joint or a head joint, in file order.
struct Actuator {
  std::string name;
  bool angular = false;     ///< revolute (rad, N*mm) or prismatic (mm, N)
  int limb = -1;            ///< limb index, or -1 for a head joint
  int freedom = -1;         ///< flat freedom index (limb actuators)
  int limb_freedom = -1;    ///< its index in the limb's PoseData::q (limb actuators)
  int head_joint = -1;      ///< head joint index (head actuators)
  int task = -1;            ///< the task coordinate it is (head actuators)
  double offset = 0;        ///< actuator reading at home (mm or rad)
  double drive_inertia = 0; ///< reflected drive inertia: t (P) or t*mm^2 (R)
};

/// The constant dynamic description of a machine.
struct MachineModel {
  std::vector<MachineBody> bodies;
  std::vector<Actuator> actuators;
  Vec3 gravity = Vec3::Zero();  ///< mm/s^2, B
  int k = 0;                    ///< task coordinates
  /// Body index of each limb joint (limb-major, as Rates::after_joint) and head joint, or -1.
  std::vector<int> limb_joint_body, head_joint_body;
  int platform_body = -1;
  double total_mass() const;
};

/// The dynamic description of `m`. Throws InvalidInput when the machine has no masses (no
/// `body` with a positive mass anywhere), naming what is missing, or when the number of
/// actuators (actuated limb joints and head joints) differs from the task coordinates.
MachineModel dynamics_model(const mechanism::Machine& m);

/// The parts of the actuator efforts (each one entry per actuator, N or N*mm):
/// total = inertial + velocity + gravity + tool, split as in the actuator coordinates q
/// (M_q(q) q_ddot + C_q(q, q_dot) q_dot + G_q(q) = tau + J_tool,q^T W_tool, seed 001 eq. 22):
/// inertial = M_q q_ddot, velocity = C_q q_dot, gravity = G_q, tool = -J_tool,q^T W_tool.
struct Efforts {
  Eigen::VectorXd total, inertial, velocity, gravity, tool;
};

/// The task-space terms at one state (k = task coordinates).
struct TaskTerms {
  Eigen::MatrixXd M;      ///< k x k, symmetric positive definite (t, t*mm, t*mm^2 by unit pairs)
  Eigen::VectorXd Cxd;    ///< C(x, x_dot) x_dot, the velocity-product force (N or N*mm per coordinate)
  Eigen::VectorXd G;      ///< gravity force dU/dx (N or N*mm)
  Eigen::VectorXd Mxdd;   ///< M x_ddot
  Eigen::VectorXd tool;   ///< J_tool^T W_tool, the tool wrench's generalized force
  Eigen::MatrixXd Ja;     ///< k x k: actuator rates per unit task rate
  Eigen::Matrix<double, 6, Eigen::Dynamic> J_tool;  ///< [tool-tip velocity mm/s; tool angular velocity] per unit task rate
};

/// Per-thread workspace, sized by reset(); nothing allocates per state afterwards.
struct Workspace {
  mechanism::Rates rates;
  TaskTerms terms;
  Eigen::Matrix<double, 6, Eigen::Dynamic> T, MT, T_last;  ///< partial twists of a link, M_b T_b, of the last link
  Eigen::VectorXd x_dot, x_ddot, rhs, qdd_bias, Mb;
  Eigen::MatrixXd Ja_inv, MJ, Mq;  ///< J_a^-1, M J_a^-1 and M_q = J_a^-T M J_a^-1 (actuator_inertia)
  Eigen::MatrixXd Ja_scaled;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::VectorXd row_scale, col_scale;
  // the tool link (the last head link, or the platform) at the last task_terms()
  Vec3 tool_tip = Vec3::Zero();       ///< tool tip (at o without a head), mm, B
  Mat3 tool_R = Mat3::Identity();     ///< rotation of the tool link from home
  Vec6 tool_twist = Vec6::Zero();     ///< its twist about O at x_dot
  Vec6 tool_acc_bias = Vec6::Zero();  ///< its spatial acceleration at x_ddot = 0
};
void reset(const mechanism::Machine& m, const MachineModel& model, const mechanism::PoseData& d, Workspace& ws);

/// The task-space terms at the closed pose `d` (status ok) for task rates x_dot and accelerations
/// x_ddot (internal units per s, per s^2) and the tool wrench W_tool = [F (N); M (N*mm)] that the
/// workpiece exerts on the tool at the tool tip (at o for a machine without a head), B's axes.
/// Fills ws.terms. Returns singular (ws untouched otherwise) when J_a is singular: the actuators
/// do not fix the task rates.
PoseStatus task_terms(const mechanism::Machine& m, const MachineModel& model, const mechanism::PoseData& d,
                      const double* x_dot, const double* x_ddot, const Vec6& W_tool, Workspace& ws);

/// Actuator efforts from the terms of the last task_terms(): J_a^T tau = M x_ddot + C x_dot + G - tool
/// (the task-space form), split in the actuator coordinates (see Efforts).
void efforts(const MachineModel& model, Workspace& ws, Efforts& out);

/// The actuator-space form at the last task_terms() (q the actuator values, q_dot = J_a x_dot):
///   M_q = J_a^-T M J_a^-1,  C_q q_dot = J_a^-T (C x_dot - M J_a^-1 (J_a)_dot x_dot),  G_q = J_a^-T G,
/// so that M_q q_ddot + C_q q_dot + G_q = tau + J_a^-T J_tool^T W_tool. M_q in t (prismatic
/// pairs), t*mm (mixed), t*mm^2 (revolute pairs). Allocates (for reports, not per state).
struct ActuatorSpace {
  Eigen::MatrixXd M;
  Eigen::VectorXd Cqd, G;
};
ActuatorSpace actuator_space(const MachineModel& model, Workspace& ws);

/// M_q alone, into ws.Mq, without allocating (maps, trajectories): after task_terms().
void actuator_inertia(Workspace& ws);

/// The Coriolis-centrifugal matrix C(x, x_dot) of the task-space form from the Christoffel symbols
/// of M (so that M_dot - 2 C is skew and C x_dot is the velocity-product force), at the closed pose
/// `d`. The derivatives of M come from the exact velocity-product force h(x_dot) = C x_dot by
/// polarisation: with S_ijk = 2 B(e_j, e_k)_i, B the symmetric bilinear form of h,
/// dM_ij/dx_k = (S_ijk + S_jik) / 2; Gamma_ijk = (dM_ij/dx_k + dM_ik/dx_j - dM_jk/dx_i) / 2.
/// Costs k (k + 1) / 2 + 1 evaluations of the terms (for reports, not per trajectory point).
/// `dM` (optional) receives dM/dx_k, k matrices.
Eigen::MatrixXd coriolis_matrix(const mechanism::Machine& m, const MachineModel& model, const mechanism::PoseData& d,
                                const Eigen::VectorXd& x_dot, Workspace& ws, std::vector<Eigen::MatrixXd>* dM = nullptr);

/// Kinetic energy 1/2 x_dot^T M x_dot (N*mm) and gravity potential -sum m g . com (N*mm, zero at
/// O), both at the configuration of the last task_terms() (the potential from the placements of
/// the last velocity_map() in `r`).
double kinetic_energy(const Workspace& ws);
double potential_energy(const MachineModel& model, const mechanism::Rates& r);

/// Actuator values (offset + joint value, mm or rad) at the configuration `d`, into `out` (k).
void actuator_values(const MachineModel& model, const mechanism::PoseData& d, Eigen::VectorXd& out);

/// The inverse dynamics of one state of a trajectory, the per-state work of
/// `pkm inverse-dynamics` (and of pkm.Machine.inverse_dynamics in Python): closes the loops at
/// x (warm-started from the configuration in `d`; from home when that fails), the task terms at
/// x_dot, x_ddot and W_tool, the efforts and the actuator values. x, x_dot, x_ddot: k values
/// each (internal units: mm or rad, per s, per s^2); W_tool as in task_terms(). Fills `out`
/// (6 k values): the actuator values (offset applied, mm or rad), then the efforts total,
/// gravity, inertial, velocity and tool (N or N*mm), each k long; a part that vanishes is +0.
/// Returns ok (an ill-conditioned pose counts as ok), or why not with `message` set and `d`
/// reset to home (the next state starts from there). Does not allocate once `ws` and `d` are
/// sized, and does not throw on a bad state; the caller checks `out` is finite.
PoseStatus state_efforts(const mechanism::Machine& m, const MachineModel& model, mechanism::PoseData& d,
                         Workspace& ws, const std::vector<double>& x, const double* x_dot, const double* x_ddot,
                         const Vec6& W_tool, Efforts& e, Eigen::VectorXd& q, double* out, std::string& message);

/// The largest normalised coupling |M_ij| / sqrt(M_ii M_jj), i != j (0 for k = 1).
double max_coupling(const Eigen::MatrixXd& M);

}  // namespace pkm::dynamics
