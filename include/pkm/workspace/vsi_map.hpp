#pragma once
/// \file VSI maps of any machine over two of its task coordinates, the others fixed: loop
/// closure warm-started along each row (one PoseData per thread), the limbs, the stiffness and
/// kappa = 1 / (W^T C W) (seed 000, eq. 28) per pose, with a status per pose.
#include <vector>

#include "pkm/mechanism/model.hpp"
#include "pkm/spatial/types.hpp"
#include "pkm/workspace/map.hpp"

namespace pkm::workspace {

/// A map over task coordinates `outer` x `inner` (indices into Machine::task), internal units.
struct VsiMapRequest {
  int outer = -1, inner = -1;
  std::vector<double> outer_values, inner_values;  ///< mm or rad
  std::vector<double> task;  ///< every task value (mm or rad); the outer/inner entries are ignored
  Vec6 W_o = Vec6::Zero();   ///< wrench at o: N, N*mm (base axes)
};

/// A dedicated kernel that computes some maps of one machine faster with the same numbers
/// (equality with the generic path is a test). Lives with its machine (machines/<name>/).
class VsiMapAccelerator {
 public:
  virtual ~VsiMapAccelerator() = default;
  /// Fills `map` and returns true when it handles `req` for `m`; false leaves `map` untouched.
  virtual bool vsi_map(const mechanism::Machine& m, const VsiMapRequest& req, Map2D& map,
                       const Progress& progress) const = 0;
};

/// The map (Map2D::outer = req.outer_values, inner = req.inner_values). Uses all cores;
/// `accelerator`, when given and willing, computes instead. Throws InvalidInput on a bad request.
Map2D vsi_map(const mechanism::Machine& m, const VsiMapRequest& req, const Progress& progress = {},
              const VsiMapAccelerator* accelerator = nullptr);

/// The generic path alone (for tests and benchmarks against an accelerator).
Map2D vsi_map_generic(const mechanism::Machine& m, const VsiMapRequest& req, const Progress& progress = {});


}  // namespace pkm::workspace
