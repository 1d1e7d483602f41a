#pragma once
/// \file The 3PTT-2R machine written as a MuJoCo model (MJCF text), to open it in MuJoCo's
/// `simulate` viewer or to cross-check pkm's dynamics with a real multibody engine
/// (tests/mujoco, docs/mujoco-check.md).
///
/// The MJCF is a tree plus loop-closing equality constraints:
/// - world = the table, z up, gravity = model.gravity;
/// - `saddle<i>` (i = 1..3): slide joint `s<i>` along e_z on screw i, point mass on the screw
///   axis at R_s u_i; joint value = saddle height s_i (m);
/// - `leg<i>a`, `leg<i>b`: the two links of leg i, children of the saddle at its joint centres
///   B_i -+ (w/2) t_i, each on a Hooke joint made of two hinges: `leg<i><a|b>_alpha` about t_i
///   (fixed in the saddle), then `leg<i><a|b>_beta` about the link-fixed axis
///   cos(alpha) u_i - sin(alpha) e_z; the joint values are pkm's HookeAngles alpha, beta
///   (rad, see kinematics.hpp). Link frame z = n_i (platform -> saddle), COM at -L/2 on z;
/// - `platform`: a free body (free joint `platform`, qpos = p in m and a quaternion), point mass
///   at p; each link is closed to it by a `connect` equality at the platform-side Hooke centre
///   A_i -+ (w/2) t_i (six constraints, 18 rows, which also keep the platform from rotating);
/// - `H1` on hinge `C` about e_z through p (value th1), `H2` on hinge `A` about R1 e_x at
///   p + R1 d2 (value th2); site `tip` at the tool tip;
/// - motors `F1`, `F2`, `F3` (N, on the slides) and `T_C`, `T_A` (N m, on the head hinges),
///   gear 1, unlimited.
/// Masses, COMs and inertias are the model's (converted to SI: m, kg, kg m^2, m/s^2); the
/// point-mass bodies get the small isotropic `point_inertia` MuJoCo needs (it does not act: the
/// saddles and the platform only translate). The drives' reflected inertias become joint
/// `armature` (0 by default). No contacts (contype = conaffinity = 0), no damping, no friction;
/// geoms are visual only (`inertiafromgeom="false"`).
///
/// MuJoCo computes the second anchor of each `connect` at qpos0, so the model is written
/// assembled at the reference task position `reference`; every joint's `ref` is set so that
/// MuJoCo's joint values equal pkm's coordinates at any pose. qpos layout (nq = 24, nv = 23):
/// [s1, leg1a alpha beta, leg1b alpha beta, s2, ..., s3, ..., platform x y z qw qx qy qz, C, A].
#include <string>

#include "pkm/machines/ptt3_2r/kinematics.hpp"
#include "pkm/machines/ptt3_2r/model.hpp"

namespace pkm::machines::ptt3_2r {

/// Options of to_mjcf().
struct MjcfOptions {
  /// Task position [x y z th1 th2] (mm, rad) at which the model is assembled (MuJoCo's qpos0).
  Vec5 reference = (Vec5() << 0.0, 0.0, 500.0, 0.0, 0.0).finished();
  /// Principal inertia given to the point-mass bodies (saddles, platform), kg m^2 (> 1e-15).
  double point_inertia = 1e-6;
  /// Add visual geoms (table, screws, saddles, links, platform, head). They carry no mass and
  /// never collide.
  bool visuals = true;
  /// Integrator time step written in <option>, s (only for simulation in the viewer).
  double timestep = 1e-3;
  /// Time constant of MuJoCo's soft loop closures (connect solref = "timeconst 1"), s; at least
  /// 2 timestep. Only affects simulation: the check uses efc_J and efc_pos, not the softness.
  /// 4 ms keeps a gravity-compensated pose within 0.1 mm over 2 s (MuJoCo's default 20 ms: 0.6 mm).
  double constraint_timeconst = 4e-3;
  /// The <mujoco model="..."> name.
  std::string name = "3ptt-2r";
};

/// MJCF text of the machine `m` (validated first) assembled at `opt.reference`, in SI units
/// (lengths m, masses kg, inertias kg m^2). Throws InvalidInput for a bad model or options and
/// PoseError when the reference pose is not reachable. Numbers are written with 17 significant
/// digits, so the assembly at qpos0 is exact to rounding.
std::string to_mjcf(const Model& m, const MjcfOptions& opt = {});

}  // namespace pkm::machines::ptt3_2r
