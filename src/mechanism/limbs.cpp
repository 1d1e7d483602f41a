// The limbs handed to the stiffness engine at the current configuration: wrench basis about O
// (actuation wrench first, then the constraint wrenches), beam segments, the passive joints per
// junction of the chain (each at its own point), springs.
#include "pkm/mechanism/limbs.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <fmt/format.h>

#include "pkm/core/error.hpp"
#include "wrench_system.hpp"

namespace pkm::mechanism {

namespace {

bool angular_freedom(JointType t, int k) { return !(t == JointType::P || (t == JointType::C && k == 1)); }

/// The end of a segment, as a joint index: platform points after every joint.
int end_index(const SegmentEnd& e, int nj) { return e.joint >= 0 ? e.joint : nj; }

/// The link a segment moves with, numbered by the joint before it: the link after its nearer
/// end joint (the `from` joint for a segment drawn from base to platform), the platform link
/// (nj) for a segment between platform points. Junction k of the chain holds the joints j
/// with link(segment k-1) <= j < link(segment k).
int segment_link(const Segment& sg, int nj) {
  return std::min(std::min(end_index(sg.from, nj), end_index(sg.to, nj)) + 1, nj);
}

/// The passive freedoms of joint j at the current configuration, at its own point.
stiffness::JointRotations joint_freedoms(const Joint& J, const LimbState& s, int j) {
  stiffness::JointRotations jr;
  jr.type = to_string(J.type);
  jr.point = s.frames[static_cast<std::size_t>(j)].point;
  for (int k = 0; k < freedoms(J.type); ++k) {
    const Vec6 t = s.T.col(s.col[static_cast<std::size_t>(j)] + k);
    if (angular_freedom(J.type, k))
      jr.axes.push_back(t.tail<3>());
    else
      jr.slides.push_back(t.head<3>());
  }
  return jr;
}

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
    const int nj = static_cast<int>(L.joints.size());
    std::stable_sort(segs.begin(), segs.end(), [nj](const Segment* a, const Segment* b) {
      return segment_link(*a, nj) < segment_link(*b, nj);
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

    // passive joints per junction of the chain (for the FE model), each at its own point
    out_limb.junctions.resize(segs.size() + 1);
    for (int j = 0, k = 0; j < nj; ++j) {
      while (k < static_cast<int>(segs.size()) && segment_link(*segs[static_cast<std::size_t>(k)], nj) <= j) ++k;
      if (j == L.actuated) continue;  // a locked drive is rigid (its spring is in `springs`)
      out_limb.junctions[static_cast<std::size_t>(k)].push_back(
          joint_freedoms(L.joints[static_cast<std::size_t>(j)], s, j));
    }

    // lumped actuator spring
    if (L.actuated >= 0 && L.joints[static_cast<std::size_t>(L.actuated)].stiffness > 0)
      out_limb.springs.push_back({s.T.col(s.actuated_col), L.joints[static_cast<std::size_t>(L.actuated)].stiffness});

    // the limb must be able to carry every wrench of its basis
    const auto nw = out_limb.W_O.cols();
    bool regular = !out_limb.segments.empty() || !out_limb.springs.empty();
    if (regular) {
      // with unit diagonal first (a unit force and a unit couple of the basis have compliances
      // in ratio ~1/length^2: against the largest diagonal entry, a 1 um machine's forces would
      // count as uncarried)
      Eigen::MatrixXd C = stiffness::limb_compliance(out_limb);
      const Eigen::VectorXd dg = C.diagonal().cwiseAbs().cwiseSqrt();
      regular = (dg.array() > 0).all() && dg.allFinite();
      if (regular) {
        C = dg.cwiseInverse().asDiagonal() * C * dg.cwiseInverse().asDiagonal();
        const Eigen::LDLT<Eigen::MatrixXd> ldlt(C);
        regular = ldlt.info() == Eigen::Success;
        for (Eigen::Index k = 0; regular && k < nw; ++k) regular = ldlt.vectorD()(k) > 1e-12;
      }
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
