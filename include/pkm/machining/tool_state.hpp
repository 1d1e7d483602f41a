#pragma once
/// \file The tool-tip motion on the surface and the head angles along the spiral
/// (docs/machining.md, "The benchmark": "5axis" th1 = psi + pi/2, th2 = atan(sag'(r)), the tool along the
/// surface normal; "3axis" th1 = th2 = 0). Everything is analytic in (psi, psi_dot, psi_ddot).
#include "pkm/machining/spiral_path.hpp"
#include "pkm/machining/surface.hpp"
#include "pkm/spatial/types.hpp"

namespace pkm::machining {

/// Head strategy along the path.
enum class ToolAxes { five_axis, three_axis };

/// Tool-tip kinematics and head angles at one sample. World frame on the table, z up.
struct ToolState {
  Vec3 p_tip = Vec3::Zero();                          ///< tool tip, mm (on the surface)
  Vec3 v_tip = Vec3::Zero();                          ///< mm/s
  Vec3 a_tip = Vec3::Zero();                          ///< mm/s^2
  Vec3 n = Vec3::UnitZ();                             ///< upward unit surface normal at the tip
  Vec3 tangent = Vec3::UnitX();                       ///< unit path direction d p_tip / d psi (in the tangent plane)
  Eigen::Vector2d th = Eigen::Vector2d::Zero();       ///< head angles (th1 = C, th2 = A), rad
  Eigen::Vector2d th_dot = Eigen::Vector2d::Zero();   ///< rad/s
  Eigen::Vector2d th_ddot = Eigen::Vector2d::Zero();  ///< rad/s^2
};

/// Tool state at one path sample: x = r cos psi, y = r sin psi, z = z0 - sag(r) and their time
/// derivatives by the chain rule; th2 = atan(sag'), th2_dot = sag'' r_dot / (1 + sag'^2), and
/// th2_ddot from sag'''. Throws InvalidInput if r exceeds the surface aperture.
ToolState tool_state(const EvenAsphere& surface, const SpiralLaw& law, const PathPoint& pt, ToolAxes axes);

}  // namespace pkm::machining
