#include "pkm/workspace/vsi_map.hpp"

#include <fmt/format.h>

#include <cmath>

#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/mechanism/vsi.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "pkm/stiffness/fixed.hpp"

namespace pkm::workspace {

namespace {

void validate(const mechanism::Machine& m, const VsiMapRequest& req) {
  const int n = static_cast<int>(m.task.size());
  require(req.outer >= 0 && req.outer < n && req.inner >= 0 && req.inner < n && req.outer != req.inner,
          "vsi map: the two grid coordinates must be two different task coordinates");
  require(req.task.size() == m.task.size(),
          fmt::format("vsi map: {} task values given, the machine has {}", req.task.size(), m.task.size()));
  require(!req.outer_values.empty() && !req.inner_values.empty(), "vsi map: empty grid");
  require(req.W_o.allFinite() && req.W_o.squaredNorm() > 0, "vsi map: the wrench must be finite and non-zero");
}

/// Per-thread state of a row: the solver data and the last configuration whose loops closed (the
/// warm start of the next column; a failed pose restarts from it).
struct RowState {
  mechanism::PoseData d, last, home;
  std::vector<double> task;
  bool any_closed = false;  ///< some column's loops closed in this row (last is not home)
};

/// Moves `to` to the configuration of `from` and nothing else: `to` keeps its own solver memory
/// (PoseData::work: the predictor's previous poses along the row). A plain copy (`to = from`,
/// deep since PoseData is a value) would also bring `from`'s memory, so that the next Newton
/// start after a failed pose differs and kappa moves in the last digits (2.2e-13 relative on an
/// Exechon map past its joint limits); the maps keep the numbers they have always printed.
void keep(const mechanism::PoseData& from, mechanism::PoseData& to) {
  to.pose = from.pose;
  to.head = from.head;
  to.p = from.p;
  to.R = from.R;
  to.q = from.q;  // same shapes: reuses the storage
}

}  // namespace

Map2D vsi_map_generic(const mechanism::Machine& m, const VsiMapRequest& req, const Progress& progress) {
  validate(m, req);
  Map2D map;
  map.outer = req.outer_values;
  map.inner = req.inner_values;
  sweep_rows<RowState>(
      map,
      [&](double outer_value, RowState& r) {
        if (r.task.empty()) {  // once per thread: the buffers
          mechanism::reset_to_home(m, r.d);
          mechanism::reset_to_home(m, r.last);
          mechanism::reset_to_home(m, r.home);
        }
        // every row starts from home, so rows do not depend on the order threads take them
        keep(r.home, r.d);
        keep(r.home, r.last);
        r.any_closed = false;
        r.task = req.task;
        r.task[static_cast<std::size_t>(req.outer)] = outer_value;
      },
      [&](RowState& r, std::size_t j, double& kappa) {
        r.task[static_cast<std::size_t>(req.inner)] = map.inner[j];
        PoseStatus s = mechanism::close_loops(m, r.task, r.d);
        // a warm start next to a singular or unreachable neighbour can fail where the path from
        // home does not, and one that closes the loops outside the joint limits may do so where
        // the path from home stops at a singularity: every pose that is not ok is tried again from
        // home and reported as the cold solve finds it (a single pose of `pkm stiffness` always
        // starts from home), except when its start was home already (nothing has closed in this
        // row yet): the retry would repeat the same computation.
        if (s != PoseStatus::ok && r.any_closed) {
          keep(r.home, r.d);
          s = mechanism::close_loops(m, r.task, r.d);
        }
        // the loops closed (ok, or outside the limits from home): the next pose's warm start
        if (s == PoseStatus::ok || s == PoseStatus::limit) {
          keep(r.d, r.last);
          r.any_closed = true;
        } else {
          keep(r.last, r.d);
        }
        if (s != PoseStatus::ok) return s;
        return mechanism::vsi(m, r.d, req.W_o, kappa);  // allocation-free
      },
      progress);
  return map;
}

Map2D vsi_map(const mechanism::Machine& m, const VsiMapRequest& req, const Progress& progress,
              const VsiMapAccelerator* accelerator) {
  validate(m, req);
  if (accelerator) {
    Map2D map;
    if (accelerator->vsi_map(m, req, map, progress)) return map;
  }
  return vsi_map_generic(m, req, progress);
}

}  // namespace pkm::workspace
