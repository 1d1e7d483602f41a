#pragma once
// Private helper of the deck builders: the small rigid motion of a body as a linear function
// of independent DOFs, and the equations that attach a node (or a face, distributing) to it.
#include <string>
#include <vector>

#include "pkm/fe/deck.hpp"
#include "pkm/stiffness/limb.hpp"

namespace pkm::fe::detail {

/// A scalar rotation unknown q (DOF `dof` of node `node`, rad) about `axis` through `point`.
struct RotationTerm {
  int node = 0;
  int dof = 0;
  Vec3 axis = Vec3::UnitX();
  Vec3 point = Vec3::Zero();
};

/// Motion of a rigid body: displacement of a point x
///   u(x) = u_T + sum_j q_j axis_j x (x - point_j)   (u_T: DOFs 1..3 of `translation_node`
///                                                     at `translation_point`; none if 0)
///   phi  = sum_j q_j axis_j.
struct Motion {
  int translation_node = 0;
  Vec3 translation_point = Vec3::Zero();
  std::vector<RotationTerm> rotations;
};

/// The platform: translation node at o, rotation node (DOFs 1..3 = rotations about x, y, z).
Motion platform_motion(const Deck& d, const Vec3& o);

/// Motion `body` followed by a passive joint: adds one free scalar rotation per joint axis on
/// a new joint node (unused DOFs of it are fixed). Validates the axes (unit, independent).
Motion through_joint(Deck& d, const Motion& body, const stiffness::JointRotations& joint, const std::string& where);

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
