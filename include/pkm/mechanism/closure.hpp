#pragma once
/// \file Loop closure of a generic machine (src/mechanism/closure.cpp): the task coordinates in,
/// every joint value and the platform pose out (in a PoseData), with a status per pose: Newton on
/// the closure equations with continuation from the start configuration, then the joint-limit
/// and wrench-rank tests.
#include <vector>

#include "pkm/core/error.hpp"
#include "pkm/mechanism/model.hpp"
#include "pkm/mechanism/pose.hpp"

namespace pkm::mechanism {

/// Options of the loop-closure solver.
struct ClosureOptions {
  int max_iterations = 40;        ///< Newton iterations per continuation step
  /// closure residual, mm (rotations scaled by the machine's size L): this value, kept within
  /// 16 eps and 1e-13 of the coordinates' size (L plus the platform origin's distance from O), so
  /// 1e-11 mm itself between about 100 mm and 2.8 m and relative outside (a machine of any scale)
  double tolerance = 1e-11;
  int max_halvings = 12;          ///< continuation step halvings before a pose is unreachable
  /// a pose that a limb of R, U and S joints cannot span by its link lengths (beyond them by
  /// 1e-6 of the machine length) is unreachable at once, without the continuation (the same
  /// status: the loops cannot close there); false: the continuation decides every pose
  bool reach_check = true;
};

/// Solves the loop closure for the task coordinates `task` (internal units, Machine::task
/// order, size m.task.size()), starting from the configuration in `d` (home after
/// reset_to_home(), or a neighbouring pose: warm start). Continuation from the start keeps the
/// assembly branch connected to it. Sets d.status / d.message: unreachable when the limbs cannot
/// meet the platform (Newton fails even with small steps); limit when the loops close but a
/// joint is outside its `limits` (the message names the joint, its value and its limits);
/// singular when a limb's wrench system loses rank, or when the loops close only where the
/// closure loses rank (a limb at full stretch or fold: a boundary singularity). Sizes `d` by
/// reset_to_home() when it is not sized for `m`; does not allocate once it is (a failed pose
/// formats its message). Never throws on a bad pose (throws InvalidInput on a wrong size or
/// non-finite).
PoseStatus close_loops(const Machine& m, const std::vector<double>& task, PoseData& d,
                       const ClosureOptions& opt = {});

/// Same, from home, throwing PoseError (status and a message naming the pose) unless ok.
PoseData solve_pose(const Machine& m, const std::vector<double>& task, const ClosureOptions& opt = {});

}  // namespace pkm::mechanism
