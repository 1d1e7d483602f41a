#include "pkm/core/error.hpp"

namespace pkm {

const char* to_string(PoseStatus s) {
  switch (s) {
    case PoseStatus::ok: return "ok";
    case PoseStatus::unreachable: return "unreachable";
    case PoseStatus::singular: return "singular";
    case PoseStatus::ill_conditioned: return "ill-conditioned";
    case PoseStatus::limit: return "limit";
  }
  return "unknown";
}

}  // namespace pkm
