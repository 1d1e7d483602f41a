#pragma once
/// \file The drawing of a generic machine (mechanism::Machine) at one configuration, as a plot::
/// Scene: what `pkm machine check --png` draws.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "pkm/mechanism/model.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/plot/scene.hpp"

namespace pkm::plot {

/// The travel of one sliding freedom (a P joint, or the slide of a C joint), mm, as a change of
/// the joint value from home (PoseData::q), and where it came from.
struct SlideTravel {
  int limb = 0, joint = 0;  ///< indices into Machine::limbs and Limb::joints
  double min = 0, max = 0;  ///< mm, joint value (from home), min <= max
  /// "limits" (the joint's own `limits`), "ranges" (the values the joint takes over the task
  /// ranges: every coordinate with a range at its ends and at the corners, the others at home) or
  /// "size" (no limits, no range: +-25 % of the machine's size about home).
  std::string source;
};

namespace detail {
/// Index of a sliding joint's slide among its values: P 0, C 1 (angle, then slide).
inline std::size_t slide_value_index(mechanism::JointType t) { return t == mechanism::JointType::C ? 1 : 0; }

/// The joint's own travel from the file's `limits`, as joint values from home (mm): a joint type
/// whose `limits` member has `present`, `min[2]` and `max[2]` (P: on the reported value, the
/// offset applied for an actuated joint; C: index 1, the slide from home) gives them; a joint
/// type without that member (mechanism::Joint before the joint limits) gives nothing. A template
/// so that it compiles with and without the member.
template <class J>
std::optional<std::array<double, 2>> slide_limits(const J& joint) {
  if constexpr (requires { joint.limits.present; joint.limits.min[1]; joint.limits.max[1]; }) {
    if (joint.limits.present) {
      const std::size_t k = slide_value_index(joint.type);
      const double off = joint.type == mechanism::JointType::P && joint.actuated ? joint.offset : 0.0;
      return std::array<double, 2>{joint.limits.min[k] - off, joint.limits.max[k] - off};
    }
  }
  return std::nullopt;
}
}  // namespace detail

/// The travel of every P joint and C slide of `m`, in limb and joint order: the joint's own
/// `limits` (detail::slide_limits) when it has them, else the values over the task ranges, else
/// +-25 % of the machine's size.
std::vector<SlideTravel> slide_travels(const mechanism::Machine& m);

/// The scene of `m` at the configuration in `d` (sized by reset_to_home, closed or at home):
///  - each limb a polyline through its joint points (and its platform point), colour by limb
///    (blue, orange, green, red, purple, brown, pink, black, cycling), labelled with its name;
///  - the base (colour kBaseColour, dark grey, "base (fixed)") through the first fixed point of
///    each limb — the first joint's point, or for a limb that starts with a P joint the end of its
///    rail nearer the base origin — and the platform (kPlatformColour, gold, "platform (moving)")
///    through each limb's last point, both filled translucent;
///  - every P joint as its rail: a SceneRail along the joint's current axis through the slider,
///    the point the joint carries (the next joint's point, or the limb's platform point, or the
///    platform origin), over the travel of slide_travels() (always including the current value),
///    with a "P" marker at the slider; every C joint as a rail through its point along its axis
///    over the travel of its slide, the slider at the point moved by the current slide;
///  - markers for the joints with points (R, U, S, C), o, the head joints and the tool tip; thin
///    grey lines along the R, C and U axes ("joint axis");
///  - the frames B (at the origin) and P (the platform), and Scene::up = -gravity (normalised;
///    +z when the machine has no gravity), with a note saying so.
Scene machine_scene(const mechanism::Machine& m, const mechanism::PoseData& d, const std::string& title);

}  // namespace pkm::plot
