#include "pkm/fe/solid_model.hpp"

#include "pkm/core/error.hpp"

namespace pkm::fe {

double element_size_fraction(Mesh m) { return m == Mesh::coarse ? 0.5 : m == Mesh::medium ? 0.25 : 0.125; }

SolidDeck solid_deck(const std::vector<stiffness::Limb>&, const Vec3&, const SolidOptions&, const std::filesystem::path&) {
  throw InvalidInput("fe: the solid model is not available yet");
}

}  // namespace pkm::fe
