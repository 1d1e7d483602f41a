#pragma once
// Up-front estimate of the memory and time of `pkm vsi-map`, and the refusal of a grid that
// would not fit in memory or would run for hours (before anything is computed or written).
#include <cstddef>

#include "vsi_maps.hpp"

namespace pkm::cli {

// ---- per-pose costs: the only place these constants live ----
// Time, seconds per pose on one core. The generic path (loop closure + limbs + K + VSI,
// src/workspace/vsi_map.cpp) costs a part per limb: its chain, wrench systems and compliance,
// and its block of the closure's normal equations, which are block-sparse by limb (factored
// limb by limb, the shared free coordinates on their Schur complement), so the whole is linear
// in the limb count:  t = limbs * kGenericSecondsPerPoseLimb  (an inertia map:
// kInertiaSecondsPerPoseLimb). Measured 2026-12-22 on this project's 2-core machine (idle) as
// the user time of `OMP_NUM_THREADS=1 pkm vsi-map --no-figures` over the machines' ranges, 200 x
// 200 poses: Stewart 6.3 us a pose (6 limbs, 1.04 us a limb), Tricept 4.5 (4, 1.13), 3PTT-2R 3.5
// (3, 1.17), 2-UPR-PRU 3.0 (3, 1.0); the Stewart with 94 passive UPS limbs more (100 limbs, 100
// x 100 poses): 90 us, 0.9 us a limb: linear. 2 us a limb is used (1.7x the dearest measured;
// cold starts and unreachable poses cost more, which no estimate from the grid alone can know).
// `pkm inertia-map` (the mass matrix per pose as well): Stewart 17 us (2.9 a limb), Tricept 10.5
// (2.6), 3PTT-2R 10.8 (3.6), the 100-limb Stewart 222 (2.2): 6 us a limb. (Before one limb walk a
// pose, 2026-12-21: 2.1 to 3.2 us a limb, 5 used; inertia 7.5 to 8.4, 12 used. Before the
// block-sparse closure: 30 us a limb and a term 1.2e-9 s n^3 in the n closure unknowns, 17 s
// for one pose of a 400-limb machine.) The dedicated 2-UPR-PRU kernel: 0.59 us (docs/speed.md,
// per-pose VSI, 1 thread; the mirrored path over a symmetric gamma grid is faster still).
inline constexpr double kGenericSecondsPerPoseLimb = 2e-6;
inline constexpr double kInertiaSecondsPerPoseLimb = 6e-6;
inline constexpr double kAcceleratedSecondsPerPose = 0.6e-6;
// Memory, bytes per pose of one map while it is written: the map (value 8 B + status 4 B,
// an enum of int), the CSV text (~45 B a line, held twice while the rows are joined); with
// figures, the figure's copy (value 8 B + status 1 B, kept for the side-by-side figure of all
// maps, so counted for every map) and PLplot's grid (8 B). Measured 2026-12-15: a 2001 x 2001
// 2-UPR-PRU map at z = 400 mm peaks at 265 MB RSS with or without figures (19 MB for 11 x 11),
// i.e. 61 B per pose with CSV lines of 27 B (many unreachable poses): the estimate is an upper
// bound, reached when every pose is ok (~45 B lines). See docs/bounded-resources.md.
inline constexpr double kMapBytesPerPose = 8 + 4 + 2 * 45;
inline constexpr double kFigureBytesPerPose = 8 + 1;  // per pose of every map
inline constexpr double kPlotBytesPerPose = 8;        // per pose of the map being drawn
inline constexpr double kWholeGridBytesPerPose = 2 * (8 + 1);  // per pose of every map: the npy/HDF5 grid and its copy

// ---- limits ----
inline constexpr double kMaxBytes = 2e9;       // refused outright: 2 GB
inline constexpr double kMaxSeconds = 3600.0;  // refused unless --force: 1 hour

struct MapEstimate {
  std::size_t outer = 0, inner = 0;    // grid points of a map
  double poses_per_map = 0, maps = 0;  // grid size
  double bytes = 0;                    // peak memory of the maps, B
  double seconds_per_pose = 0;         // on one core, s
  double seconds = 0;                  // wall time on `threads` cores, s
  int threads = 1;
  bool accelerated = false;            // the machine has a dedicated kernel
  bool figures = false;
  bool whole_grid = false;             // npy/HDF5 or a volume: the whole grid held at once
  bool volume_csv = false;             // a volume's single CSV: its text held at once
};

/// The estimate for `req` (its machine, grid, layers and figures) on the cores OpenMP will use;
/// `seconds_per_pose_limb`: the generic path's cost per limb and pose on one core.
MapEstimate estimate_vsi_maps(const VsiMapRequest& req, double seconds_per_pose_limb = kGenericSecondsPerPoseLimb);

/// Throws InvalidInput with the estimate when it exceeds kMaxBytes, or kMaxSeconds unless
/// `force`. `what` names the command in the message.
void check_map_budget(const MapEstimate& e, bool force, const char* what);

}  // namespace pkm::cli
