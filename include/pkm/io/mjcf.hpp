#pragma once
/// \file Any format-1 machine with masses as a MuJoCo model (MJCF text): for MuJoCo's `simulate`
/// viewer and as the independent multibody check of pkm's dynamics (tests/mujoco).
///
/// The MJCF is a tree plus loop-closing equality constraints, written at home (qpos0 = home, so
/// every joint value of MuJoCo is pkm's):
/// - world = B, gravity the file's (m/s^2), SI units (m, kg, kg m^2);
/// - each limb a chain of bodies from the world, one per joint, named `<limb>/<joint>`: the link
///   after that joint, its frame B's at home. An R joint is a hinge, P a slide, U two hinges
///   `<joint>_1`, `<joint>_2` (the second axis turned by the first), S a ball, C a hinge
///   `<joint>_r` and a slide `<joint>_s` on one axis. Its `body` is the body's inertial
///   (`fullinertia` in B's axes at home);
/// - `platform`: a free body (free joint `platform`) with the platform's body; each limb's last
///   link is welded to it (`weld` equality, relative pose that of home);
/// - the head joints' links as children of the platform, named `head/<joint>`; site `tool` at the
///   tool tip (at o without a head);
/// - a motor per actuator (named as the joint, gear 1: N on a slide, N m on a hinge), the drive
///   inertias as joint `armature`.
/// A body without mass, or a point mass, gets the small isotropic `point_inertia` (and a massless
/// link `point_mass`) that MuJoCo needs to compile; no contacts, damping or friction; visual
/// geoms only (spheres at the joints, capsules along the links), never colliding.
/// io layer: outputs (result writers, above what they report; README layer table)
#include <string>
#include <vector>

#include "pkm/mechanism/model.hpp"

namespace pkm::io {

struct MjcfOptions {
  double point_inertia = 1e-9;  ///< kg m^2 (> 0): principal inertia given to point masses and massless links
  double point_mass = 1e-9;     ///< kg (> 0): mass given to massless links
  double timestep = 1e-3;       ///< s, the viewer's integrator step
  bool visuals = true;          ///< spheres at the joints and capsules along the links
  /// Task values (internal units, Machine::task order) of a pose written as the keyframe
  /// `reference` (MuJoCo's qpos there, loops closed by pkm); empty: none.
  std::vector<double> keyframe;
};

/// MJCF text of `m`. Throws InvalidInput (machine without masses, bad options) and PoseError when
/// the keyframe's pose does not close (unreachable, singular, outside a joint's limits).
std::string to_mjcf(const mechanism::Machine& m, const MjcfOptions& opt = {});

/// MuJoCo's names of the joints that carry limb freedom f of joint `j` (for tests and users):
/// "<joint>" (R, P, S), "<joint>_1"/"_2" (U), "<joint>_r"/"_s" (C).
std::string mjcf_joint_name(const mechanism::Joint& j, int freedom);
/// The body name of limb joint j: "<limb>/<joint>"; of head joint j: "head/<joint>".
std::string mjcf_body_name(const std::string& limb, const mechanism::Joint& j);

}  // namespace pkm::io
