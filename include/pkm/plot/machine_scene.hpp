#pragma once
/// \file The drawing of a generic machine (mechanism::Machine) at one configuration, as a plot::
/// Scene: what `pkm machine check --png` draws.
#include <string>
#include <vector>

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

/// The travel of every P joint and C slide of `m`, in limb and joint order.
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
