#pragma once
// Private helper of the deck builders: the small rigid motion of a body as a linear function
// of independent DOFs, and the equations that attach a node (or a face, distributing) to it.
#include <string>
#include <vector>

#include "pkm/fe/deck.hpp"
#include "pkm/stiffness/limb.hpp"

namespace pkm::fe::detail {

/// A free scalar unknown q (DOF `dof` of node `node`) that moves a body along a twist: a
/// rotation `axis` (rad per unit q) about a line through `point` (mm) plus a translation
/// `slide` (mm per unit q). A revolute freedom has slide = 0, a prismatic one axis = 0.
struct FreeTerm {
  int node = 0;
  int dof = 0;
  Vec3 axis = Vec3::Zero();
  Vec3 point = Vec3::Zero();
  Vec3 slide = Vec3::Zero();

  /// The term's twist about the world origin O, [v; w] per unit q.
  Vec6 twist_O() const;
};

/// The term moving a body along the twist xi_O = [v; w] about O (any pitch): the axis w, a
/// point on the screw axis and the pitch translation (w . v / |w|^2) w, or slide v if w = 0.
FreeTerm twist_term(int node, int dof, const Vec6& xi_O);

/// Motion of a rigid body: displacement of a point x
///   u(x) = u_T + sum_j q_j (axis_j x (x - point_j) + slide_j)   (u_T: DOFs 1..3 of
///                                         `translation_node` at `translation_point`; none if 0)
///   phi  = sum_j q_j axis_j.
struct Motion {
  int translation_node = 0;
  Vec3 translation_point = Vec3::Zero();
  std::vector<FreeTerm> terms;
};

/// The platform: translation node at o, rotation node (DOFs 1..3 = rotations about x, y, z).
Motion platform_motion(const Deck& d, const Vec3& o);

/// Motion `body` followed by a passive joint: adds one free scalar rotation per joint axis on
/// a new joint node (DOFs 1..3) and one free scalar translation per slide direction on a new
/// slide node (DOFs 1..3, mm); unused DOFs of them are fixed. Validates the axes and slides
/// (non-zero, finite, independent; at most 3 of each).
Motion through_joint(Deck& d, const Motion& body, const stiffness::JointRotations& joint, const std::string& where);

/// Motion `body` followed by every joint of a junction (through_joint per joint, each at its
/// own point); `where` names the limb, the joints are named by their place in the chain.
Motion through_junction(Deck& d, const Motion& body, const stiffness::Junction& junction, const std::string& where,
                        std::size_t index, std::size_t segments);

/// "at the base", "between segments k and k + 1" (1-based) or "at the platform".
std::string junction_name(std::size_t index, std::size_t segments);

/// Motion `body` followed by the limb's actuator springs: per spring a new node whose DOF 1 is
/// the drive deflection delta (mm or rad, along the unit twist `twist_O`) with a SPRING1 of
/// stiffness k on it (DOFs 2, 3 fixed). Its strain energy k delta^2 / 2 with delta = (w . xi)/k
/// gives the analytic term (w_i . xi)(w_j . xi) / k. Validates k > 0 and the twist.
Motion through_springs(Deck& d, const Motion& body, const stiffness::Limb& limb);

/// Closes a limb without elastic segments: the body moved by `base` (ground + springs + joints)
/// is the body moved by `tip` (platform + joints), a rigid link. The limb's own free DOFs (the
/// terms `base` and `tip` add to ground and `platform`; M = [base twists, -tip twists]) must
/// span the six motions. Six of them (chosen by column-pivoted QR of the scaled M) become the
/// dependent side of one equation each, q_dep = M_dep^-1 (V_O - M_rest q_rest), V_O the
/// platform twist about O; the rest (idle freedoms, as the spin of an S-S leg) stay free
/// unknowns held by the carriers of their joint nodes. InvalidInput naming the limb when they
/// free fewer than six motions.
void attach_rigid_limb(Deck& d, const Motion& base, const Motion& tip, const Motion& platform, const std::string& where);

/// A free rigid body with its own translation node at c and rotation node.
Motion free_body(Deck& d, const Vec3& c);

/// Equations making the translations of `node` (DOFs 1..3) follow `m` rigidly.
void attach_translations(Deck& d, int node, const Motion& m);
/// Equations making the rotations of a beam node (DOFs 4..6) equal the body's rotation.
void attach_rotations(Deck& d, int node, const Motion& m);

/// Distributing (RBE3-type) coupling of face nodes to the motion `m`: the weighted mean
/// translation of the face equals u(c) and the weighted least-squares rotation of the face
/// about c equals phi. Six equations; the face nodes stay free to warp.
void attach_distributing(Deck& d, const std::vector<int>& face_nodes, const std::vector<double>& weights, const Vec3& c,
                         const Motion& m);

}  // namespace pkm::fe::detail
