#pragma once
/// \file Per-pose data of a generic machine and the algorithms over it: loop closure, joint
/// points and axes at the current configuration, actuator values, the limbs handed to the
/// stiffness engine, and the mobility check.
///
/// The path of one evaluation: Machine (constant) -> close_loops(task) fills PoseData ->
/// stiffness_limbs() -> stiffness::evaluate() at reference_point(). Maps call the same
/// functions with one PoseData per thread, warm-started from the neighbouring pose.
#include <memory>
#include <string>
#include <vector>

#include "pkm/core/error.hpp"
#include "pkm/mechanism/model.hpp"
#include "pkm/stiffness/limb.hpp"

namespace pkm::mechanism {

/// Current position of one joint: point and axes (base frame, mm and unit vectors), carried by
/// the motion of the joints before it in its limb.
struct JointFrame {
  Vec3 point = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();   ///< R, P, C axis; U first axis
  Vec3 axis2 = Vec3::UnitX();  ///< U second axis (moved by the first)
};

/// Per-pose workspace, sized from one Machine by reset_to_home(). One per thread in sweeps;
/// close_loops() does not allocate once the data is sized.
struct PoseData {
  PoseStatus status = PoseStatus::ok;
  std::string message;           ///< empty when ok; otherwise what failed, naming the limb/joint
  Vec6 pose = Vec6::Zero();      ///< the six pose coordinates: mm, mm, mm, rad, rad, rad
  std::vector<double> head;      ///< head joint values (rad or mm), in Head::joints order
  Vec3 p = Vec3::Zero();         ///< platform origin in B, mm
  Mat3 R = Mat3::Identity();     ///< platform rotation (columns: P's axes in B)
  int iterations = 0;            ///< Newton iterations of the last close_loops()

  /// Joint freedoms of every limb, limb-major, joint by joint: R, P one value (rad, mm);
  /// U two (rad); C two (rad, then mm); S three (a rotation vector of the joint's own rotation,
  /// rad: the rotation is exp([s]) applied about the joint point).
  std::vector<std::vector<double>> q;
  /// Implementation buffers (joint frames, Jacobian, solver workspace), sized by reset_to_home().
  struct Work;
  std::shared_ptr<Work> work;
};

/// Options of the loop-closure solver.
struct ClosureOptions {
  int max_iterations = 40;        ///< Newton iterations per continuation step
  double tolerance = 1e-11;       ///< closure residual, mm (rotations scaled by a machine length)
  int max_halvings = 12;          ///< continuation step halvings before a pose is unreachable
};

/// Sizes `d` for `m` and sets it to the home configuration (all joint values zero).
void reset_to_home(const Machine& m, PoseData& d);

/// Solves the loop closure for the task coordinates `task` (internal units, Machine::task
/// order, size m.task.size()), starting from the configuration in `d` (home after
/// reset_to_home(), or a neighbouring pose: warm start). Continuation from the start keeps the
/// assembly branch connected to it. Sets d.status / d.message: unreachable when the limbs cannot
/// meet the platform (Newton fails even with small steps); limit when the loops close but a
/// joint is outside its `limits` (the message names the joint, its value and its limits);
/// singular when a limb's wrench system loses rank, or when the loops close only where the
/// closure loses rank (a limb at full stretch or fold: a boundary singularity). Never throws on
/// a bad pose (throws InvalidInput on a wrong size or non-finite).
PoseStatus close_loops(const Machine& m, const std::vector<double>& task, PoseData& d,
                       const ClosureOptions& opt = {});

/// Same, from home, throwing PoseError (status and a message naming the pose) unless ok.
PoseData solve_pose(const Machine& m, const std::vector<double>& task, const ClosureOptions& opt = {});

/// Joint j of limb i at the current configuration.
JointFrame joint_frame(const Machine& m, const PoseData& d, int limb, int joint);
/// Head joint j and the tool tip at the current configuration (platform pose and head values).
JointFrame head_joint_frame(const Machine& m, const PoseData& d, int joint);
Vec3 tool_tip(const Machine& m, const PoseData& d);

/// The machine's size (mm): the largest distance of a joint point from the platform origin at
/// home, at least 1 mm (the scale of the closure residual and of the small-displacement range).
double machine_size(const Machine& m);

/// The reference point o in B, mm.
Vec3 reference_point(const Machine& m, const PoseData& d);

/// Actuator values in limb order (limbs without an actuator skipped): offset + joint value,
/// internal units (mm or rad).
std::vector<double> actuator_values(const Machine& m, const PoseData& d);

/// The limbs as the stiffness engine sees them at the current configuration: wrench basis
/// about O (the actuation wrench first, scaled so its reciprocal product with the actuated
/// joint's unit twist is 1, so its magnitude is the actuator force in N or torque in N*mm;
/// then the constraint wrenches, each scaled to a unit force, or a unit couple when it has no
/// force), the segments at the current configuration, the passive freedoms at each end (for the
/// FE model) and the actuator spring. Throws PoseError (singular) when a wrench system loses
/// rank against home, and InvalidInput when a limb's compliance is singular by construction.
std::vector<stiffness::Limb> stiffness_limbs(const Machine& m, const PoseData& d);

/// The mobility check of the format: 6 - rank(all constraint wrenches at home) must equal the
/// number of parallel task coordinates and of actuated joints.
struct Mobility {
  int constraint_rank = 0;  ///< rank of all limbs' constraint wrenches at home
  int mobility = 0;         ///< 6 - constraint_rank
  int task = 0;             ///< parallel-part task coordinates
  int actuators = 0;        ///< actuated limb joints
  bool ok() const { return mobility == task && mobility == actuators; }
};
Mobility mobility(const Machine& m);

/// The task coordinates must parametrise the motion the limbs allow at home: the counts of the
/// mobility check can agree while a task coordinate is one the limbs fix (a Tricept-like machine
/// with task [x, y, z, a, c] whose central leg blocks c). `d` is the home configuration and
/// `limbs` its stiffness_limbs(); the test is the rank (SVD, relative 1e-8) of the task
/// coordinates' rates over the platform twists the limbs leave free. Throws InvalidInput naming
/// the coordinates, prefixed with `what` (the machine's origin); no test when the angles are
/// degenerate at home or the counts differ (the mobility check reports those).
void check_task_coordinates(const Machine& m, const PoseData& d, const std::vector<stiffness::Limb>& limbs,
                            const std::string& what);

}  // namespace pkm::mechanism
