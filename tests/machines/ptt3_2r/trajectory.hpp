#pragma once
// A smooth test trajectory of the 3PTT-2R in task space with exact derivatives, and tolerances.
#include <cmath>

#include "pkm/machines/ptt3_2r/kinematics.hpp"
#include "support/tolerances.hpp"

namespace pkm::test::ptt {

using machines::ptt3_2r::Vec5;

/// x(t) = c + a sin(w t + phi) per coordinate (mm, rad); covers most of the r <= 250 mm disc,
/// a full C turn range and +-0.7 rad of A.
struct Trajectory {
  Vec5 c, a, w, phi;
  Trajectory() {
    c << 20, -30, 600, 0.3, 0.1;
    a << 150, 120, 80, 2.5, 0.7;
    w << 1.3, 0.9, 2.1, 0.7, 1.7;
    phi << 0.2, 1.1, -0.4, 0.0, 0.3;
  }
  Vec5 x(double t) const { return c + a.cwiseProduct((w * t + phi).array().sin().matrix()); }
  Vec5 xd(double t) const {
    return a.cwiseProduct(w).cwiseProduct((w * t + phi).array().cos().matrix());
  }
  Vec5 xdd(double t) const {
    return -a.cwiseProduct(w).cwiseProduct(w).cwiseProduct((w * t + phi).array().sin().matrix());
  }
  /// Tool-tip force (N), smooth in t.
  Eigen::Vector3d F(double t) const { return {12 * std::cos(0.8 * t), -8 * std::sin(1.4 * t), 27.5 + 3 * std::sin(t)}; }
};

// PttTol: support/tolerances.hpp.

}  // namespace pkm::test::ptt
