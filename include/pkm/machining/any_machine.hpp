#pragma once
/// \file The seed-001 machining benchmark on any format-1 machine with masses: the tool path
/// (tool-tip motion and tool direction) mapped to task coordinates by a generic inverse of the
/// hybrid kinematics (Newton on the tool tip and the tool direction, min-norm where the machine
/// has more freedoms than the tool needs), then the generic inverse dynamics along it.
///
/// The tool of a machine: its tip is the head's `tool` point (at o without a head); its direction
/// points from the last head R joint's point toward the tip (without a head, or when the two
/// coincide, along -z of B at home), carried by the tool link.
/// The target direction along the path: u = Rz(th1) Rx(th2) (-e_z) with the benchmark's head angles
/// (docs/machining.md: 5-axis along the surface normal, into the part; 3-axis -e_z). With
/// `orient` false (a machine whose tool cannot turn) only the tip is followed.
#include <functional>
#include <string>
#include <vector>

#include "pkm/dynamics/machine.hpp"
#include "pkm/machining/cases.hpp"
#include "pkm/machining/spiral_path.hpp"
#include "pkm/machining/tool_state.hpp"
#include "pkm/mechanism/pose.hpp"

namespace pkm::machining {

/// The tool direction at home (unit, B).
Vec3 tool_direction_home(const mechanism::Machine& m);

/// The tool motion to follow at one instant (mm, s; u unit).
struct ToolTarget {
  Vec3 p = Vec3::Zero(), v = Vec3::Zero(), a = Vec3::Zero();   ///< tip position, velocity, acceleration
  Vec3 u = -Vec3::UnitZ(), w = Vec3::Zero(), al = Vec3::Zero(); ///< direction, its angular velocity and acceleration
  bool orient = true;                                          ///< follow the direction too
  /// Where the tool leaves a freedom undetermined (a 2R head's spin at A = 0, a hexapod's sixth
  /// freedom), the values and rates to keep: per task coordinate, used where `prefer` is set
  /// (the case's head angles for the first two head joints); elsewhere the nearest solution.
  std::vector<bool> prefer;
  Eigen::VectorXd pref_x, pref_xd, pref_xdd;
};
/// The benchmark's target from a tool state (th = the head angles of its law), shifted by `origin`.
ToolTarget target_of(const ToolState& ts, const Vec3& origin, bool orient);

/// The task state (x mm/rad, x_dot, x_ddot) that puts the machine's tool on `t`, by Newton from
/// the configuration in `d` and the task values in `x` (warm start; updated). Returns ok, or the
/// status with `message` (unreachable when Newton does not converge: the tool pose is outside the
/// workspace; the closure's status otherwise). Uses `ws` (sized by dynamics::reset); `u_home` is
/// tool_direction_home(m), computed once by the caller.
PoseStatus tool_inverse(const mechanism::Machine& m, const dynamics::MachineModel& model, const Vec3& u_home, const ToolTarget& t,
                        mechanism::PoseData& d, dynamics::Workspace& ws, std::vector<double>& x,
                        Eigen::VectorXd& x_dot, Eigen::VectorXd& x_ddot, std::string& message);

/// One sample of the run (library units).
struct AnySample {
  PathPoint path;
  ToolState tool_state;                 ///< the case's tool state (tip, normal, head law)
  ToolTarget tool;
  CuttingForce force;                   ///< the workpiece's force on the tool tip, N
  std::vector<double> x;                ///< task coordinates (mm, rad)
  Eigen::VectorXd x_dot, x_ddot;        ///< their rates
  Eigen::VectorXd q, q_dot, q_ddot;     ///< actuator values (offset applied), rates, accelerations
  dynamics::Efforts tau;                ///< efforts (N, N*mm) and their parts
  double coupling = 0;                  ///< largest normalised off-diagonal entry of M_q (actuator coordinates, seed 001)
  Eigen::MatrixXd coupling_matrix;      ///< |M_q,ij| / sqrt(M_q,ii M_q,jj)
  Eigen::VectorXd cross_force;          ///< sum_{j != i} M_q,ij q_ddot_j (N, N*mm): what axis i feels from the others
  double energy = 0;                    ///< T + U, N*mm
  double power_actuators = 0, power_tool = 0, energy_rate = 0, power_residual = 0;  ///< N*mm/s
};

/// Runs the case on any machine with masses, the surface moved by `origin` (mm, B). `orient`:
/// follow the tool direction (the 5-axis or 3-axis law of the case) or the tip only. Throws
/// PoseError at the first sample the machine cannot follow (time, tool tip, reason) and
/// InvalidInput for a machine without masses.
std::vector<AnySample> simulate_any(const mechanism::Machine& m, const MachiningCase& mc, const Vec3& origin, bool orient,
                                    const std::function<void(double)>& progress = {});

}  // namespace pkm::machining
