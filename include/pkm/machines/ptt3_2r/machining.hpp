#pragma once
/// \file The seed-001 machining simulation on the dedicated 3PTT-2R model: tool path -> head
/// kinematics -> platform state -> inverse kinematics -> inverse dynamics with its split, the
/// joint-space coupling and the power balance, at every sample of the path. The commands run the
/// generic path (machining/any_machine.hpp) and present its samples of a machine with the
/// 3PTT-2R's layout in this file's Sample and Summary (the seed-001 outputs); simulate() is the
/// dedicated reference the tests hold the generic path to.
///
/// Platform state from the head (docs/machining.md, "The benchmark"): tip = p + R1 d2 + R2 d_tip with
/// R1 = Rz(th1), R2 = R1 Rx(th2), so with e1 = R1 d2, e2 = R2 d_tip, w1 = th1_dot e_z,
/// w2 = w1 + th2_dot a (a = R1 e_x):
///   p       = tip - e1 - e2
///   p_dot   = v_tip - w1 x e1 - w2 x e2
///   p_ddot  = a_tip - (al1 x e1 + w1 x (w1 x e1)) - (al2 x e2 + w2 x (w2 x e2)),
///   al1 = th1_ddot e_z, al2 = al1 + th2_ddot a + th2_dot (w1 x a).
/// Power balance (an independent check of the dynamics): tau . q_dot + F . v_tip = d(T + U)/dt,
/// with d(T + U)/dt by second-order finite differences of the sampled energy.
#include <functional>
#include <vector>

#include "pkm/machines/ptt3_2r/dynamics.hpp"
#include "pkm/machining/cases.hpp"

namespace pkm::machines::ptt3_2r {

/// Everything computed at one path sample (library units: mm, s, rad, N, N*mm, N*mm/s).
struct Sample {
  machining::PathPoint path;
  machining::ToolState tool;
  machining::CuttingForce force;    ///< force of the workpiece on the tool tip, N
  Vec5 x, x_dot, x_ddot;            ///< task state [p, th1, th2] and its rates
  Vec5 q, q_dot, q_ddot;            ///< actuators [s1 s2 s3 (mm), th1 th2 (rad)] and rates
  Effort tau;                       ///< efforts [F1 F2 F3 (N), T_C T_A (N*mm)] and their split
  Mat5 coupling = Mat5::Zero();     ///< |M_ij| / sqrt(M_ii M_jj)
  Vec5 cross_force = Vec5::Zero();  ///< sum_{j != i} M_ij q_ddot_j (N; N*mm)
  double energy = 0;              ///< T + U, N*mm
  double power_actuators = 0;     ///< tau . q_dot, N*mm/s
  double power_tool = 0;          ///< F . v_tip, N*mm/s
  double energy_rate = 0;         ///< d(T + U)/dt by finite differences, N*mm/s
  double power_residual = 0;      ///< power_actuators + power_tool - energy_rate, N*mm/s
};

/// Runs the case on the machine. `progress` (optional) is called with the finished fraction.
/// Throws PoseError (time, position and the machine's message) at the first sample that is
/// unreachable or singular, InvalidInput for invalid parameters.
std::vector<Sample> simulate(const Model& model, const machining::MachiningCase& mc,
                             const std::function<void(double)>& progress = {});

/// Platform task state (x, x_dot, x_ddot: mm, rad and rates) that puts the tool tip on `ts`.
void platform_state(const Model& model, const machining::ToolState& ts, Vec5& x, Vec5& x_dot, Vec5& x_ddot);

/// Figures of merit of a run (library units unless the name says otherwise).
struct Summary {
  double duration = 0;  ///< s
  std::size_t samples = 0;
  Vec5 effort_min, effort_max;                                                ///< [N x3, N*mm x2]
  Vec5 gravity_max_abs, inertial_max_abs, coriolis_max_abs, cutting_max_abs;  ///< per axis
  Vec5 q_min, q_max, q_dot_max_abs;
  Vec3 p_min, p_max;  ///< platform box, mm
  /// Path sums over the screw rows: sum |part| / sum |tau - G| (L1 over time and screws).
  double inertial_share = 0, coriolis_share = 0, cutting_share = 0;
  double coriolis_share_peak = 0;              ///< max_t |C q_dot|_1 / max_t |tau - G|_1 over the screw rows
  Mat5 coupling_max = Mat5::Zero();            ///< max over time of each normalised entry
  double coupling_max_offdiag = 0;             ///< largest off-diagonal entry of coupling_max
  int coupling_max_i = 0, coupling_max_j = 0;
  Vec5 cross_force_max_abs;                       ///< N; N*mm
  double peak_power = 0;                          ///< max_t |tau . q_dot|, N*mm/s
  double peak_axis_power = 0;                     ///< max_t max_i |tau_i q_dot_i|, N*mm/s
  double residual_max_abs = 0, residual_rms = 0;  ///< power balance, N*mm/s
  double tool_energy = 0;                         ///< integral of F . v_tip dt, N*mm (negative: work done by cutting)
};

Summary summarize(const std::vector<Sample>& samples);

/// Axis names in q order: "s1", "s2", "s3", "C", "A"; effort names "F1", "F2", "F3", "T_C", "T_A".
const char* axis_name(int i);
const char* effort_name(int i);

}  // namespace pkm::machines::ptt3_2r
