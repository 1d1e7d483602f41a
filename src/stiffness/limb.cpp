#include "pkm/stiffness/limb.hpp"

#include <cmath>
#include <string>

#include "pkm/core/error.hpp"

namespace pkm::stiffness {

std::vector<Junction> Limb::joint_chain() const {
  if (!junctions.empty()) {
    require(junctions.size() == segments.size() + 1,
            "limb " + name + ": " + std::to_string(junctions.size()) + " joint junctions for " +
                std::to_string(segments.size()) + " segments (expected one more junction than segments)");
    return junctions;
  }
  std::vector<Junction> chain(segments.size() + 1);
  chain.front().push_back(base_joint);
  chain.back().push_back(tip_joint);
  return chain;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> Limb::passive_twists() const {
  const auto chain = joint_chain();
  Eigen::Index n = 0;
  for (const auto& junction : chain)
    for (const auto& j : junction) n += static_cast<Eigen::Index>(j.axes.size() + j.slides.size());
  Eigen::Matrix<double, 6, Eigen::Dynamic> T(6, n);
  Eigen::Index c = 0;
  for (const auto& junction : chain)
    for (const auto& j : junction) {
      for (const auto& a : j.axes) T.col(c++) = spatial::revolute_twist(a, j.point);
      for (const auto& a : j.slides) T.col(c++) = spatial::prismatic_twist(a);
    }
  return T;
}

Eigen::MatrixXd limb_compliance(const Limb& limb) {
  require(!limb.segments.empty() || !limb.springs.empty(), "limb " + limb.name + " has no elastic segment");
  const Eigen::MatrixXd W = limb.W_O;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(W.cols(), W.cols());
  for (const auto& seg : limb.segments) {
    C += beam::segment_compliance(seg, W);
  }
  // (w_i . xi)(w_j . xi) / k: the drive's deflection under the actuator force
  for (const auto& sp : limb.springs) {
    require(sp.k > 0 && std::isfinite(sp.k), "limb " + limb.name + ": actuator stiffness must be positive");
    const Eigen::VectorXd a = W.transpose() * sp.twist_O;
    C += a * a.transpose() / sp.k;
  }
  return C;
}

spatial::ScrewSet basis_from_joints(const Limb& limb) {
  return spatial::reciprocal_wrenches(limb.passive_twists());
}

}  // namespace pkm::stiffness
