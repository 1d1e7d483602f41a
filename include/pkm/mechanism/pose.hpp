#pragma once
/// \file The per-pose data of a generic machine: PoseData, a plain value (src/mechanism/
/// pose.cpp). The algorithms over it have one header each:
///   chain.hpp     reset_to_home(), joint frames, tool tip, reference point, actuator values
///   closure.hpp   close_loops(), solve_pose(): task coordinates -> PoseData
///   limbs.hpp     stiffness_limbs(): PoseData -> the limbs of stiffness::evaluate()
///   vsi.hpp       vsi(): the allocation-free kappa of a closed pose (maps, sweeps)
///   mobility.hpp  mobility(): the mobility check of a Machine
///   rates.hpp     velocity_map(), acceleration_bias()
///
/// The path of one evaluation: Machine (constant) -> close_loops(task) fills PoseData ->
/// stiffness_limbs() -> stiffness::evaluate() at reference_point(). Maps call the same
/// functions with one PoseData per thread, warm-started from the neighbouring pose.
#include <memory>
#include <string>
#include <vector>

#include "pkm/core/error.hpp"
#include "pkm/spatial/types.hpp"

namespace pkm::mechanism {

/// Per-pose workspace, sized from one Machine by reset_to_home() (chain.hpp). One per thread in
/// sweeps; close_loops() does not allocate once the data is sized. A plain value: a copy owns
/// its own buffers (changing one leaves the other as it was), and copy-assigning between two
/// PoseData sized for the same machine reuses the storage (no allocation).
struct PoseData {
  PoseStatus status = PoseStatus::ok;
  std::string message;           ///< empty when ok; otherwise what failed, naming the limb/joint
  Vec6 pose = Vec6::Zero();      ///< the six pose coordinates: mm, mm, mm, rad, rad, rad
  std::vector<double> head;      ///< head joint values (rad or mm), in Head::joints order
  Vec3 p = Vec3::Zero();         ///< platform origin in B, mm
  Mat3 R = Mat3::Identity();     ///< platform rotation (columns: P's axes in B)
  int iterations = 0;            ///< Newton iterations of the last close_loops()
  /// Linearisations (walks of every limb) of the last close_loops(): along a map row one a pose
  /// once the predictor has its history, when the Newton step certainly closes the loops.
  int walks = 0;

  /// Joint freedoms of every limb, limb-major, joint by joint: R, P one value (rad, mm);
  /// U two (rad); C two (rad, then mm); S three (a rotation vector of the joint's own rotation,
  /// rad: the rotation is exp([s]) applied about the joint point).
  std::vector<std::vector<double>> q;

  /// Implementation buffers (joint frames, Jacobian, solver workspace and its warm-start
  /// memory), defined in src/mechanism/work.hpp and sized by reset_to_home().
  struct Work;
  /// The owner of a Work: copies it deeply, moves it cheaply; empty until reset_to_home().
  class Buffers {
   public:
    Buffers() noexcept;
    explicit Buffers(std::unique_ptr<Work> w) noexcept;
    ~Buffers();
    Buffers(const Buffers& o);
    Buffers& operator=(const Buffers& o);  ///< same sizes: no allocation
    Buffers(Buffers&& o) noexcept;
    Buffers& operator=(Buffers&& o) noexcept;
    explicit operator bool() const noexcept { return w_ != nullptr; }
    Work& operator*() const noexcept { return *w_; }
    Work* operator->() const noexcept { return w_.get(); }

   private:
    std::unique_ptr<Work> w_;
  };
  Buffers work;
};

}  // namespace pkm::mechanism
