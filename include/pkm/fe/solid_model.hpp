#pragma once
/// \file Solid model: every elastic segment a solid circular rod meshed with gmsh (10-node
/// tetrahedra, C3D10), its end faces coupled to the joints rigidly or distributing (RBE3-type).
#include <filesystem>
#include <string>
#include <vector>

#include "pkm/fe/deck.hpp"
#include "pkm/fe/model.hpp"
#include "pkm/stiffness/limb.hpp"

namespace pkm::fe {

struct SolidOptions {
  Mesh mesh = Mesh::medium;
  Coupling coupling = Coupling::distributing;
  std::string gmsh;            ///< executable; empty: $PKM_GMSH if set, else "gmsh" on PATH
  std::string job = "pkm_fe";  ///< mesh files are <job>_rod<k>.geo/.inp in the work folder
};

/// Element size of a mesh level, as a fraction of the rod's outer size (diameter, or a
/// rectangle's shorter side; a tube or box takes at most twice its wall).
double element_size_fraction(Mesh m);

struct SolidDeck {
  Deck deck;
  double mesh_seconds = 0;  ///< wall time of gmsh
};

/// Meshes each segment (its section must have a shape: circle, tube, rectangle or box) with
/// gmsh in `dir`, oriented by the segment's local frame, places it, and couples its end faces
/// to the joints (see model.hpp for the platform and joints). Throws InvalidInput for a
/// section given only by its properties (Section::Shape::general), ToolError (2) if gmsh is
/// missing, ToolError (3) if meshing fails.
SolidDeck solid_deck(const std::vector<stiffness::Limb>& limbs, const Vec3& o, const SolidOptions& opt,
                     const std::filesystem::path& dir);

}  // namespace pkm::fe
