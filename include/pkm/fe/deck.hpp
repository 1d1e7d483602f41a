#pragma once
/// \file A CalculiX (ccx 2.20) input deck held as data: nodes, elements, fixed DOFs, linear
/// multi-point constraints (*EQUATION) and load steps. The deck is kept in memory after it is
/// written so that every equation can be evaluated on the solved displacements
/// (fe/results.hpp: constraint_residual).
///
/// DOF numbering is CalculiX's: 1..3 translations (mm), 4..6 rotations (rad) of beam nodes.
/// Nodes that carry no element can be used as "scalar" unknowns: the platform rotation node
/// and the joint nodes use their DOFs 1..3 for rotations (rad), so that a *CLOAD on them is a
/// moment (N*mm) (fe-calculix note: "one node whose three DOFs are its rotations").
#include <string>
#include <vector>

#include "pkm/spatial/types.hpp"

namespace pkm::fe {

/// One term c * u(node, dof) of a linear constraint sum_i c_i u_i = 0.
struct Term {
  int node = 0;
  int dof = 0;
  double coef = 0;
};

/// sum_i c_i u_i = 0; the first term is the dependent DOF (coefficient 1 by construction).
struct Equation {
  std::vector<Term> terms;
};

/// A concentrated load on one DOF (N, or N*mm on a rotation DOF).
struct Load {
  int node = 0;
  int dof = 0;
  double value = 0;
};

/// Cross-section of a CalculiX U1 beam element (*BEAM SECTION, SECTION=GENERAL).
/// I11 is the second moment for bending in the plane (beam axis, e2), I22 in the plane
/// (beam axis, e3 = axis x e2); torsion is G (I11 + I22) (ccx e_c3d_u1.f).
struct BeamSection {
  double A = 0, I11 = 0, I22 = 0;  ///< mm^2, mm^4
  double shear_factor = 1;         ///< ccx's k (the deck writer sets it to 1e8: see beam_model.hpp)
  Vec3 e2 = Vec3::UnitX();         ///< section's 1-direction, world frame
  double E = 0, nu = 0;            ///< elastic constants of this element set (MPa, -)
};

/// Two-node U1 beam element between nodes n1 and n2 with section `section` (index).
struct BeamElement {
  int n1 = 0, n2 = 0;
  int section = 0;
};

/// Linear spring from one DOF of a node to ground (SPRING1), stiffness k (N/mm).
struct GroundSpring {
  int node = 0;
  int dof = 0;
  double k = 0;
};

/// Solid elements of one type and material (e.g. C3D20R, C3D10), connectivity in ccx order.
struct SolidBlock {
  std::string type;
  std::vector<std::vector<int>> elements;
  double E = 0, nu = 0;
};

struct Deck {
  std::string title;
  std::vector<Vec3> nodes;  ///< node id = index + 1, world frame, mm
  std::vector<BeamSection> sections;
  std::vector<BeamElement> beams;
  std::vector<GroundSpring> springs;
  std::vector<SolidBlock> solids;
  std::vector<std::pair<int, int>> fixed;  ///< (node, dof) held at zero
  std::vector<Equation> equations;
  std::vector<std::string> step_names;
  std::vector<std::vector<Load>> steps;
  std::vector<int> print_nodes;  ///< nodes printed to the .dat file (every node in an equation)
  int platform_translation_node = 0;  ///< its DOFs 1..3: displacement of o (mm)
  int platform_rotation_node = 0;     ///< its DOFs 1..3: platform rotation (rad)
  bool write_frd = false;             ///< also *NODE FILE U (solid models: viewable in cgx/ParaView)

  /// Adds a node, returns its id.
  int add_node(const Vec3& x);

  /// Adds sum_i c_i u_i = 0 after cleaning it (the silent-ccx pitfall of the fe-calculix
  /// note): terms on the same DOF are merged, and every coefficient below
  /// drop_relative * max_i |c_i| is dropped (round-off of rotated coordinates, e.g. 1e-13 mm
  /// lever arms, otherwise reaches ccx as tiny coefficients that it does not honour). The
  /// first term must be the dependent DOF with coefficient 1. An equation left with one term
  /// becomes a fixed DOF.
  void add_equation(std::vector<Term> terms);

  std::size_t element_count() const;

  /// Gives every node that belongs to no element a "carrier": a U1 beam to its own fixed
  /// anchor node with E = 1e-9 MPa (stiffness about 1e-14 of the machine's), and fixes the DOFs
  /// of such nodes that no equation uses. Without it ccx 2.20 silently drops the loads on a
  /// free node whose DOF is the independent side of an equation with a dependent beam
  /// rotation (a tip rotation tied to the platform rotation node): the solution is zero and
  /// still satisfies every equation. Call after all equations are added.
  void add_carriers();
  std::size_t carrier_count = 0;  ///< carrier elements (excluded from element_count())
};


/// Relative coefficient tolerance of Deck::add_equation.
inline constexpr double drop_relative = 1e-10;

/// The deck as CalculiX input text (*HEADING ... last *END STEP), numbers with as many digits as fit ccx's 20-character fields.
std::string to_inp(const Deck& deck);

}  // namespace pkm::fe
