#pragma once
/// \file Finite-element models of a machine at one pose, built from its stiffness limbs
/// (generic: any machine that gives `std::vector<stiffness::Limb>` can be checked).
///
/// Common to both models (fe-calculix note, "joint modelling that works"):
///  - the platform is rigid: one node at o whose DOFs 1..3 are the displacement of o (mm) and
///    one node whose DOFs 1..3 are the platform rotation (rad); loads on them are the wrench at
///    o (N on the first, N*mm on the second);
///  - every passive joint is a kinematic coupling at its own point, wherever it sits in the
///    limb's chain (Limb::joint_chain(): ground | springs | junction 0 | segment 1 | junction 1
///    | ... | junction n | platform): the body after it moves with the body before it plus one
///    free scalar rotation about each axis the joint frees and one free scalar translation
///    along each slide it frees; nothing else is free, so a locked actuator is rigid;
///  - an actuator spring (`Limb::springs`) is one more free scalar, the drive deflection along
///    the actuated twist, with a SPRING1 of stiffness k on it, placed between the ground and
///    the base joint (anything rigid in series gives the same limb compliance);
///  - whatever lies between joint centres and elastic segments is rigid; a limb with springs
///    and no segments is a rigid link (its springs and joints must span the six motions;
///    idle freedoms beyond six are allowed; InvalidInput naming the limb otherwise);
///  - load steps: six unit wrenches at o (1 N along x, y, z, 1 N*mm about x, y, z), which give
///    the six compliance columns, then the user's wrench.
#include <string>
#include <vector>

#include "pkm/fe/deck.hpp"
#include "pkm/stiffness/limb.hpp"

namespace pkm::fe {

/// Beam model: every elastic segment is a Timoshenko beam with the same section data as the
/// analytic model (A, Ix, Iy, J, shear areas Asx, Asy). CalculiX 2.20 has no exact Timoshenko
/// element: its U1 element gets the shear term with the wrong sign (a 400 mm, d = 100 cantilever
/// comes out 10.6 % too stiff with k = 1), so each segment is written as
///   U1 (start -> middle) | shear jump | U1 (middle -> end),
/// with the U1 elements made shear-rigid (k = 1e8: exact Euler-Bernoulli for end loads) and the
/// shear flexibility L/(G Asx), L/(G Asy) as two SPRING1 springs on an auxiliary node whose
/// DOFs 1, 2 are the jump along the section's x, y axes. The torsion constant enters through
/// the element's G' = G J / (Ix + Iy) (ccx uses G (I11 + I22)). With no load between the ends
/// this is exact: the FE compliance equals the strain-energy compliance to solver round-off.
Deck beam_deck(const std::vector<stiffness::Limb>& limbs, const Vec3& o);

/// Face coupling of the solid rods to their joints.
enum class Coupling {
  rigid,        ///< every end-face node moves with the joint body (kinematic coupling)
  distributing  ///< RBE3-type: mean translation and least-squares rotation of the face
};
enum class Mesh { coarse, medium, fine };

const char* to_string(Coupling c);
const char* to_string(Mesh m);
/// Parses "rigid"/"distributing" and "coarse"/"medium"/"fine"; InvalidInput otherwise.
Coupling parse_coupling(const std::string& s);
Mesh parse_mesh(const std::string& s);

/// The six unit wrenches at o followed by `W_o`, and their step names.
std::vector<Vec6> check_wrenches(const Vec6& W_o);
/// Adds one load step per wrench (force on the platform translation node, moment on the
/// rotation node), with OP=NEW so loads never carry over between steps.
void add_wrench_steps(Deck& d, const std::vector<Vec6>& wrenches);

}  // namespace pkm::fe
