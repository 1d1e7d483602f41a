#pragma once
/// \file Grids over two task coordinates and parallel sweeps with a status per pose.
#include <atomic>
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "pkm/core/error.hpp"
#include "pkm/core/interrupt.hpp"

namespace pkm::workspace {

/// A scalar over an outer x inner grid; value[i * inner.size() + j] is at (outer[i], inner[j]).
/// value is NaN wherever status is neither ok nor ill_conditioned (an ill-conditioned pose keeps
/// the linear model's value, flagged by its status).
struct Map2D {
  std::vector<double> outer, inner;
  std::vector<double> value;
  std::vector<PoseStatus> status;
  std::size_t size() const { return outer.size() * inner.size(); }
  std::size_t count(PoseStatus s) const;
};

/// Called now and then with (rows done, rows in all), from one thread.
using Progress = std::function<void(std::size_t, std::size_t)>;

/// Sizes map.value (0) and map.status (ok) for outer.size() x inner.size() poses, on huge pages
/// where the system offers them (fewer page faults on a large map).
void size_map(Map2D& map);

/// Evaluates a map row by row on all cores (OpenMP), for kernels that compute a whole row at
/// once (several columns per instruction): `eval_row(outer, Row&, double* value, PoseStatus*
/// status)` fills the row's inner.size() values and statuses (value NaN unless the status is ok
/// or ill_conditioned). Each thread owns one Row (its scratch), so the per-pose work does not
/// allocate. Polls pkm::interrupt_requested() once per row: once set, the remaining rows are
/// skipped and Interrupted is thrown after the threads join.
template <class Row, class EvalRow>
void sweep_whole_rows(Map2D& map, const EvalRow& eval_row, const Progress& progress = {}) {
  const std::size_t nr = map.outer.size(), nc = map.inner.size();
  size_map(map);
  std::atomic<std::size_t> done{0};
  const long n_rows = static_cast<long>(nr);
#pragma omp parallel
  {
    Row row;
#pragma omp for schedule(dynamic, 2)
    for (long i = 0; i < n_rows; ++i) {
      if (interrupt_requested()) continue;  // cannot leave an OpenMP loop early: skip the rest
      const auto r = static_cast<std::size_t>(i);
      eval_row(map.outer[r], row, map.value.data() + r * nc, map.status.data() + r * nc);
      const std::size_t d = ++done;
      if (progress && (d % 16 == 0 || d == nr)) {
#pragma omp critical(pkm_progress)
        progress(d, nr);
      }
    }
  }
  throw_if_interrupted();
}

/// The same, pose by pose: `prepare(outer, Row&)` computes the constants of a row once;
/// `eval(const Row&, j, double& value) -> PoseStatus` the pose at column j (inner[j]; the caller
/// may keep per-column constants).
template <class Row, class Prepare, class Eval>
void sweep_rows(Map2D& map, const Prepare& prepare, const Eval& eval, const Progress& progress = {}) {
  const std::size_t nc = map.inner.size();
  sweep_whole_rows<Row>(
      map,
      [&](double outer, Row& row, double* v, PoseStatus* s) {
        prepare(outer, row);
        for (std::size_t j = 0; j < nc; ++j) {
          double x = 0;
          s[j] = eval(row, j, x);
          v[j] = s[j] == PoseStatus::ok || s[j] == PoseStatus::ill_conditioned ? x
                                                                                : std::numeric_limits<double>::quiet_NaN();
        }
      },
      progress);
}

}  // namespace pkm::workspace
