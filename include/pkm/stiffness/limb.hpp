#pragma once
/// \file A limb as the stiffness engine sees it at one pose: the wrenches it can carry,
/// its elastic beam segments and its passive joints.
#include <string>
#include <vector>

#include "pkm/beam/segment.hpp"
#include "pkm/spatial/screw.hpp"

namespace pkm::stiffness {

/// The passive freedoms of one joint (or of several joints sharing one point): the rotation
/// axes it frees (0..3) through `point`, and the translations it frees (passive P or C joints;
/// a translation has no point). A locked actuator is not a joint here: it is rigid and carries
/// its actuation force.
struct JointRotations {
  std::string type;          ///< "U", "R", "S", "UP", ... (documentation only)
  Vec3 point = Vec3::Zero();  ///< joint centre, world frame, mm
  std::vector<Vec3> axes;     ///< unit rotation axes it frees, world frame
  std::vector<Vec3> slides;   ///< unit translation directions it frees, world frame
};

/// A lumped spring in series with a limb's actuator: the drive deflects along the unit twist
/// `twist_O` (about O) by f / k, f the actuator force (N) or torque (N*mm) in that limb.
struct ActuatorSpring {
  Vec6 twist_O = Vec6::Zero();  ///< unit twist of the actuated joint about O ([v; w], mm and rad per unit)
  double k = 0;                 ///< stiffness, N/mm (prismatic) or N*mm/rad (revolute); > 0
};

/// The passive joints at one junction of a limb's chain, each with its own point.
using Junction = std::vector<JointRotations>;

/// One limb at one pose (generic, allocates: for single evaluations, tests and FE decks).
///
/// Its chain, base to platform: ground | actuator springs | junction 0 | segments[0] |
/// junction 1 | segments[1] | ... | junction n | platform (n = segments.size()). Junction k
/// holds the passive joints between segments[k-1] and segments[k]; without segments the one
/// junction holds every passive joint of the limb (a rigid link with springs).
struct Limb {
  std::string name;
  /// Wrench basis about O (6 x k, unit wrenches in N and N*mm): the actuation and constraint
  /// wrenches the limb transmits to the platform, in the machine's own (documented) order.
  spatial::ScrewSet W_O;
  std::vector<beam::Segment> segments;  ///< elastic segments in series, base to platform
  /// Passive joints per junction: empty, or segments.size() + 1 junctions (see joint_chain()).
  std::vector<Junction> junctions;
  /// Short form for a limb whose passive joints all sit at its two ends (one point each):
  /// used only when `junctions` is empty.
  JointRotations base_joint;  ///< passive joint where the limb meets the base
  JointRotations tip_joint;   ///< passive joint where the limb meets the platform
  /// Lumped actuator springs (0 or 1): add (w_i . xi)(w_j . xi) / k to the limb compliance.
  std::vector<ActuatorSpring> springs;

  /// The junctions of the chain: `junctions` when given (InvalidInput unless it has
  /// segments.size() + 1 entries), else {base_joint}, {}, ..., {tip_joint} (without segments
  /// one junction {base_joint, tip_joint}).
  std::vector<Junction> joint_chain() const;

  /// Twists of every passive freedom (per joint: rotations, then slides), about O (6 x n).
  Eigen::Matrix<double, 6, Eigen::Dynamic> passive_twists() const;
};

/// k x k compliance of the limb in the basis W_O by strain energy, summed over its segments,
/// plus the actuator springs' terms.
Eigen::MatrixXd limb_compliance(const Limb& limb);

/// The basis-free wrench system of the limb: the wrenches reciprocal to its passive joints,
/// computed numerically (seed-000 note 10). Same span as W_O for a well-described limb.
spatial::ScrewSet basis_from_joints(const Limb& limb);

}  // namespace pkm::stiffness
