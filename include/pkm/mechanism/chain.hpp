#pragma once
/// \file The joints of a generic machine at the configuration of a PoseData (src/mechanism/
/// chain.cpp): sizing a PoseData at home, joint points and axes carried along each limb
/// (product of exponentials), the tool tip, the reference point and the actuator values.
#include <vector>

#include "pkm/mechanism/model.hpp"
#include "pkm/mechanism/pose.hpp"

namespace pkm::mechanism {

/// Current position of one joint: point and axes (base frame, mm and unit vectors), carried by
/// the motion of the joints before it in its limb.
struct JointFrame {
  Vec3 point = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();   ///< R, P, C axis; U first axis
  Vec3 axis2 = Vec3::UnitX();  ///< U second axis (moved by the first)
};

/// Sizes `d` for `m` and sets it to the home configuration (all joint values zero). Allocates:
/// once per PoseData, before a sweep (close_loops() does not allocate once `d` is sized).
void reset_to_home(const Machine& m, PoseData& d);

/// Joint j of limb i at the current configuration.
JointFrame joint_frame(const Machine& m, const PoseData& d, int limb, int joint);
/// Head joint j and the tool tip at the current configuration (platform pose and head values).
JointFrame head_joint_frame(const Machine& m, const PoseData& d, int joint);
Vec3 tool_tip(const Machine& m, const PoseData& d);

/// The machine's size (mm): the largest distance of a joint point from the platform origin at
/// home (1 only when there is none or it is not finite: no floor, so a machine scaled by s has
/// s times the size); the scale of the closure residual, the rank tests and the
/// small-displacement range.
double machine_size(const Machine& m);

/// The reference point o in B, mm.
Vec3 reference_point(const Machine& m, const PoseData& d);

/// Actuator values in limb order (limbs without an actuator skipped): offset + joint value,
/// internal units (mm or rad).
std::vector<double> actuator_values(const Machine& m, const PoseData& d);

}  // namespace pkm::mechanism
