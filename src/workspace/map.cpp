#include "pkm/workspace/map.hpp"

#include <algorithm>

namespace pkm::workspace {

std::size_t Map2D::count(PoseStatus s) const { return static_cast<std::size_t>(std::count(status.begin(), status.end(), s)); }

}  // namespace pkm::workspace
