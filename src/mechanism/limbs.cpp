// The limbs handed to the stiffness engine at the current configuration: wrench basis about O
// (actuation wrench first, then the constraint wrenches), beam segments, end joints, springs.
#include <Eigen/Cholesky>
#include <algorithm>
#include <fmt/format.h>

#include "pkm/core/error.hpp"
#include "pkm/mechanism/pose.hpp"
#include "wrench_system.hpp"

namespace pkm::mechanism {

namespace {

bool angular_freedom(JointType t, int k) { return !(t == JointType::P || (t == JointType::C && k == 1)); }

/// Adds the passive rotational freedoms of joints [j0, j1) whose point is `point` to `jr`.
void add_rotations(const Limb& L, const LimbState& s, int j0, int j1, double tol, stiffness::JointRotations& jr) {
  for (int j = j0; j < j1; ++j) {
    const Joint& J = L.joints[static_cast<std::size_t>(j)];
    if (j == L.actuated || !J.has_point()) continue;
    if ((s.frames[static_cast<std::size_t>(j)].point - jr.point).norm() > tol) continue;  // not representable
    bool any = false;
    for (int k = 0; k < freedoms(J.type); ++k)
      if (angular_freedom(J.type, k)) {
        jr.axes.push_back(s.T.col(s.col[static_cast<std::size_t>(j)] + k).tail<3>());
        any = true;
      }
    if (any) jr.type += to_string(J.type);
  }
}

/// Index used to order segments from the base: the `from` joint, platform points last.
int segment_order(const SegmentEnd& e) { return e.joint >= 0 ? e.joint : 1 << 20; }

}  // namespace

std::vector<stiffness::Limb> stiffness_limbs(const Machine& m, const PoseData& d) {
  require(d.work && d.q.size() == m.limbs.size(), "stiffness_limbs: PoseData is not sized for this machine");
  if (d.status != PoseStatus::ok) throw PoseError(d.status, d.message);
  const double Lm = d.work->L;
  const Vec3 c = d.p;
  std::vector<stiffness::Limb> out;
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const Limb& L = m.limbs[i];
    const LimbLayout& home = d.work->limbs[i];
    LimbState s;
    limb_state(m, static_cast<int>(i), d.q[i].data(), c, Lm, s);
    if (s.rank_all != home.rank_all)
      throw PoseError(PoseStatus::singular,
                      fmt::format("limb {}: its joint twists have rank {} at this pose and {} at home (singular pose)",
                                  L.name, s.rank_all, home.rank_all));
    if (!s.actuation_ok)
      throw PoseError(PoseStatus::singular,
                      fmt::format("limb {}: the actuated joint {} moves within the span of its passive joints (no "
                                  "actuation wrench: singular pose)",
                                  L.name, L.joints[static_cast<std::size_t>(L.actuated)].name));
    const int n_act = s.n_act;
    const auto n_constraint = s.W_O.cols() - n_act;
    stiffness::Limb out_limb;
    out_limb.name = L.name;
    out_limb.W_O = s.W_O;
    if (out_limb.W_O.cols() == 0) continue;  // transmits nothing (six free passive freedoms)

    // segments, base to platform
    std::vector<const Segment*> segs;
    for (const auto& sg : L.segments) segs.push_back(&sg);
    std::stable_sort(segs.begin(), segs.end(), [](const Segment* a, const Segment* b) {
      return segment_order(a->from) < segment_order(b->from);
    });
    auto end_point = [&](const SegmentEnd& e) {
      return e.joint >= 0 ? s.frames[static_cast<std::size_t>(e.joint)].point : Vec3(d.p + d.R * e.platform_point);
    };
    for (const Segment* sg : segs) {
      beam::Segment b;
      b.p0 = end_point(sg->from);
      b.p1 = end_point(sg->to);
      require((b.p1 - b.p0).norm() > 1e-9 * Lm,
              fmt::format("limb {}: a segment{} has zero length at this pose", L.name,
                          sg->place.str().empty() ? "" : " (" + sg->place.str() + ")"));
      b.x_hint = sg->oriented() ? section_y(*sg, s, Mat3(d.R * d.work->R_home.transpose()))
                                : Vec3((b.p1 - b.p0).normalized().unitOrthogonal());
      b.section = sg->section;
      b.material = sg->material;
      out_limb.segments.push_back(b);
    }

    // passive freedoms at the ends (for the FE model)
    const int nj = static_cast<int>(L.joints.size());
    const double tol = 1e-9 * Lm;
    int base_end = -1, tip_begin = nj;  // base group: joints [0, base_end]; tip group: [tip_begin, nj)
    if (!segs.empty()) {
      base_end = segs.front()->from.joint;
      tip_begin = segs.back()->to.joint >= 0 ? segs.back()->to.joint : nj;
    } else {
      base_end = L.actuated >= 0 ? L.actuated - 1 : nj - 1;
      tip_begin = L.actuated >= 0 ? L.actuated + 1 : nj;
    }
    auto first_point = [&](int j0, int j1) {
      for (int j = j0; j < j1; ++j)
        if (L.joints[static_cast<std::size_t>(j)].has_point()) return j;
      return -1;
    };
    if (base_end >= 0) {
      const int jp = segs.empty() ? first_point(0, base_end + 1) : base_end;
      if (jp >= 0) {
        out_limb.base_joint.point = s.frames[static_cast<std::size_t>(jp)].point;
        add_rotations(L, s, 0, base_end + 1, tol, out_limb.base_joint);
      }
    }
    if (tip_begin < nj) {
      const int jp = first_point(tip_begin, nj);
      if (jp >= 0) {
        out_limb.tip_joint.point = s.frames[static_cast<std::size_t>(jp)].point;
        add_rotations(L, s, tip_begin, nj, tol, out_limb.tip_joint);
      }
    }
    for (int j = 0; j < nj; ++j) {
      const Joint& J = L.joints[static_cast<std::size_t>(j)];
      if (j == L.actuated) continue;
      for (int k = 0; k < freedoms(J.type); ++k)
        if (!angular_freedom(J.type, k))
          out_limb.base_joint.slides.push_back(s.T.col(s.col[static_cast<std::size_t>(j)] + k).head<3>());
    }

    // lumped actuator spring
    if (L.actuated >= 0 && L.joints[static_cast<std::size_t>(L.actuated)].stiffness > 0)
      out_limb.springs.push_back({s.T.col(s.actuated_col), L.joints[static_cast<std::size_t>(L.actuated)].stiffness});

    // the limb must be able to carry every wrench of its basis
    const auto nw = out_limb.W_O.cols();
    bool regular = !out_limb.segments.empty() || !out_limb.springs.empty();
    if (regular) {
      const Eigen::MatrixXd C = stiffness::limb_compliance(out_limb);
      const Eigen::LDLT<Eigen::MatrixXd> ldlt(C);
      regular = ldlt.info() == Eigen::Success;
      for (Eigen::Index k = 0; regular && k < nw; ++k)
        regular = ldlt.vectorD()(k) > 1e-12 * C.diagonal().cwiseAbs().maxCoeff();
    }
    if (!regular)
      throw InvalidInput(fmt::format(
          "limb {}{}: its compliance over its {} wrenches ({} actuation, {} constraint) is singular: {} elastic "
          "segment(s) and {} actuator spring(s) cannot carry them all (a constraint wrench needs a segment)",
          L.name, L.place.str().empty() ? "" : " (" + L.place.str() + ")", nw, n_act, n_constraint,
          out_limb.segments.size(), out_limb.springs.size()));
    out.push_back(std::move(out_limb));
  }
  return out;
}

}  // namespace pkm::mechanism
