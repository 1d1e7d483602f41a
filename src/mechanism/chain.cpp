// Product of exponentials along a limb or the head: joint motions, frames, twists; the sizing
// of PoseData and the quantities read off a configuration (o, actuator values).
#include "pkm/mechanism/chain.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "pkm/beam/segment.hpp"
#include "pkm/core/error.hpp"
#include "work.hpp"

namespace pkm::mechanism {

Motion joint_motion(const Joint& J, const double* v) {
  switch (J.type) {
    case JointType::R: return rotation_about(J.axis, J.at, v[0]);
    case JointType::P: return Motion{Mat3::Identity(), J.axis * v[0]};
    case JointType::U: return rotation_about(J.axis, J.at, v[0]) * rotation_about(J.axis2, J.at, v[1]);
    case JointType::C: return rotation_about(J.axis, J.at, v[0]) * Motion{Mat3::Identity(), J.axis * v[1]};
    case JointType::S: {
      const Mat3 Rs = exp_so3(Vec3(v[0], v[1], v[2]));
      return Motion{Rs, J.at - Rs * J.at};
    }
  }
  return Motion{};
}

JointFrame frame_of(const Joint& J, const Motion& G, const double* v) {
  JointFrame f;
  f.point = G(J.at);
  switch (J.type) {
    case JointType::S:
      f.axis = G.R.col(2);
      f.axis2 = G.R.col(0);
      break;
    case JointType::U:
      f.axis = G.R * J.axis;
      // the second axis is moved by the first rotation
      f.axis2 = G.R * (Eigen::AngleAxisd(v[0], J.axis) * J.axis2);
      break;
    default:
      f.axis = G.R * J.axis;
      f.axis2 = G.R * J.axis2;
  }
  return f;
}

void frame_and_motion(const Joint& J, const Motion& G, const double* v, JointFrame& f, Motion& M) {
  f.point = G(J.at);
  switch (J.type) {
    case JointType::R:
      f.axis = G.R * J.axis;
      f.axis2 = G.R * J.axis2;
      M = rotation_about(J.axis, J.at, v[0]);
      return;
    case JointType::P:
      f.axis = G.R * J.axis;
      f.axis2 = G.R * J.axis2;
      M = Motion{Mat3::Identity(), J.axis * v[0]};
      return;
    case JointType::U: {
      const Motion M1 = rotation_about(J.axis, J.at, v[0]);
      f.axis = G.R * J.axis;
      // the second axis is moved by the first rotation
      f.axis2 = G.R * (M1.R * J.axis2);
      M = M1 * rotation_about(J.axis2, J.at, v[1]);
      return;
    }
    case JointType::C:
      f.axis = G.R * J.axis;
      f.axis2 = G.R * J.axis2;
      M = rotation_about(J.axis, J.at, v[0]) * Motion{Mat3::Identity(), J.axis * v[1]};
      return;
    case JointType::S: {
      f.axis = G.R.col(2);
      f.axis2 = G.R.col(0);
      const Mat3 Rs = exp_so3(Vec3(v[0], v[1], v[2]));
      M = Motion{Rs, J.at - Rs * J.at};
      return;
    }
  }
}

double machine_length(const Machine& m) {
  const Vec3 p0 = m.home.head<3>();
  double L = 0.0;
  for (const auto& limb : m.limbs)
    for (const auto& J : limb.joints)
      if (J.has_point()) L = std::max(L, (J.at - p0).norm());
  // (no floor of 1 mm: a machine of 1 um would be scaled as one of 1 mm, its rotations counted
  // 1000 times too little in the closure residual and the rank tests)
  return L > 0 && std::isfinite(L) ? L : 1.0;
}

double machine_size(const Machine& m) { return machine_length(m); }

int twist_rank(const LimbTwists& S) {
  if (S.cols() == 0) return 0;
  const Eigen::JacobiSVD<LimbTwists> svd(S);
  const auto& s = svd.singularValues();
  int r = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) > kRankTol * s(0)) ++r;
  return r;
}

namespace {
/// True when the columns of S are certainly independent, so twist_rank(S) would count them all:
/// with L the Cholesky factor of the Gram matrix S^T S, sigma_min(S)^2 >= 1 / |L^-1|_F^2, and
/// sigma_max(S) <= |S|_F; the test asks sigma_min > 1e-6 |S|_F, 1000 times the rank tolerance,
/// which covers the rounding of the Gram matrix. Inconclusive (false) otherwise: then the SVD decides.
bool clearly_independent(const LimbTwists& S) {
  const Eigen::Index n = S.cols();
  if (n == 0 || n > 6) return false;
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  const Small G = S.transpose() * S;
  const Eigen::LLT<Small> llt(G);
  if (llt.info() != Eigen::Success) return false;
  Small Linv = Small::Identity(n, n);
  llt.matrixL().solveInPlace(Linv);
  return 1.0 > 1e-12 * G.trace() * Linv.squaredNorm();
}
}  // namespace

void limb_ranks(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& T, int actuated_col, const Vec3& c,
                double L, int& rank_all, int& rank_passive) {
  LimbTwists S(6, T.cols());
  for (Eigen::Index k = 0; k < T.cols(); ++k) S.col(k) = rank_column(T.col(k), c, L);
  if (clearly_independent(S)) {
    // every subset of independent columns is independent
    rank_all = static_cast<int>(S.cols());
    rank_passive = actuated_col < 0 ? rank_all : rank_all - 1;
    return;
  }
  rank_all = twist_rank(S);
  if (actuated_col < 0) {
    rank_passive = rank_all;
    return;
  }
  LimbTwists P(6, T.cols() - 1);
  for (Eigen::Index k = 0, c2 = 0; k < T.cols(); ++k)
    if (k != actuated_col) P.col(c2++) = S.col(k);
  rank_passive = twist_rank(P);
}

namespace {
/// LimbReach of limb L (`task`: which pose coordinates are task coordinates; p_home the platform
/// origin at home).
void limb_reach(const Limb& L, const std::array<bool, 6>& task, const Vec3& p_home, LimbReach& r) {
  r = LimbReach{};
  std::size_t first = 0;
  while (first < L.joints.size() && L.joints[first].type == JointType::P) ++first;
  if (first == L.joints.size()) return;
  for (std::size_t j = first; j < L.joints.size(); ++j)
    if (L.joints[j].type != JointType::R && L.joints[j].type != JointType::U && L.joints[j].type != JointType::S)
      return;
  r.whole_pose = std::all_of(task.begin(), task.end(), [](bool b) { return b; });
  int compared = r.whole_pose ? 3 : 0;
  for (int k = 0; k < 3; ++k) {
    r.axis[static_cast<std::size_t>(k)] = task[static_cast<std::size_t>(k)];
    if (!r.whole_pose && task[static_cast<std::size_t>(k)]) ++compared;
  }
  if (compared == 0) return;
  // the slides' axes as compared (projected on the known axes), made orthonormal: a direction
  // kept when anything of it is left (a spurious one from rounding only widens the set, and
  // so weakens the bound, never wrongly refuses)
  for (std::size_t j = 0; j < first; ++j) {
    Vec3 a = L.joints[j].axis;
    if (!r.whole_pose)
      for (int k = 0; k < 3; ++k)
        if (!r.axis[static_cast<std::size_t>(k)]) a(k) = 0;
    for (int q = 0; q < r.n_span; ++q)
      a -= r.span[static_cast<std::size_t>(q)].dot(a) * r.span[static_cast<std::size_t>(q)];
    if (!(a.squaredNorm() > 0)) continue;
    if (r.n_span + 1 >= compared) return;  // the slides cover everything compared: no bound
    r.span[static_cast<std::size_t>(r.n_span++)] = a.normalized();
  }
  r.first = static_cast<int>(first);
  r.base = L.joints[first].at;
  r.end_home = r.whole_pose ? L.joints.back().at : p_home;
  auto link = [&](const Vec3& a, const Vec3& b) {
    const double l = (b - a).norm();
    r.sum += l;
    r.longest = std::max(r.longest, l);
  };
  for (std::size_t j = first; j + 1 < L.joints.size(); ++j) link(L.joints[j].at, L.joints[j + 1].at);
  if (!r.whole_pose) link(L.joints.back().at, p_home);
  r.bounded = std::isfinite(r.sum);
}

/// The ranks of every limb's joint twists at home (d.q at home), into w's limb layouts.
void home_ranks(const Machine& m, const PoseData& d, PoseData::Work& w) {
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    LimbLayout& lay = w.limbs[i];
    Eigen::Matrix<double, 6, Eigen::Dynamic> T(6, lay.freedoms);
    int c = 0;
    walk_limb(m.limbs[i], d.q[i].data(), [&](int, const Joint& J, const Motion& G, const JointFrame& f, const double*) {
      joint_twists(J, G, f, T.middleCols(c, freedoms(J.type)));
      c += freedoms(J.type);
    });
    limb_ranks(T, lay.actuated_col, w.p_home, w.L, lay.rank_all, lay.rank_passive);
  }
}
}  // namespace

void reset_to_home(const Machine& m, PoseData& d) {
  require(!m.limbs.empty(), "machine " + m.name + ": no limbs");
  auto w = std::make_unique<PoseData::Work>();
  w->L = machine_length(m);
  std::array<bool, 6> task{};
  for (const auto& t : m.task)
    if (t.pose_index >= 0) task[static_cast<std::size_t>(t.pose_index)] = true;
  w->n_free = 0;
  for (int k = 0; k < 6; ++k)
    if (!task[static_cast<std::size_t>(k)]) w->free_index[static_cast<std::size_t>(w->n_free++)] = k;
  d.q.assign(m.limbs.size(), {});
  w->limbs.resize(m.limbs.size());
  int off = 0, joint_off = 0, segment_off = 0;
  w->segment_H.clear();
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const Limb& L = m.limbs[i];
    LimbLayout& lay = w->limbs[i];
    lay.offset = off;
    lay.joint_offset = joint_off;
    joint_off += static_cast<int>(L.joints.size());
    lay.segment_offset = segment_off;
    segment_off += static_cast<int>(L.segments.size());
    for (const auto& sg : L.segments) w->segment_H.push_back(beam::section_compliance(sg.section, sg.material));
    lay.freedoms = 0;
    for (std::size_t j = 0; j < L.joints.size(); ++j) {
      if (static_cast<int>(j) == L.actuated) lay.actuated_col = lay.freedoms;
      lay.freedoms += freedoms(L.joints[j].type);
    }
    require(lay.freedoms <= kMaxLimbFreedoms,
            fmt::format("limb {}: {} joint freedoms, at most {} are supported", L.name, lay.freedoms, kMaxLimbFreedoms));
    d.q[i].assign(static_cast<std::size_t>(lay.freedoms), 0.0);
    off += lay.freedoms;
  }
  w->n_theta = off;
  w->n_unknown = w->n_free + off;
  w->n_eq = 6 * static_cast<int>(m.limbs.size());
  w->p_home = m.home.head<3>();
  w->R_home = platform_rotation(m, m.home.tail<3>());
  w->theta = Eigen::VectorXd::Zero(off);
  w->T.setZero(6, off);
  w->Jt.setZero(6, off);
  w->F.setZero(6, w->n_free);
  w->S.setZero(w->n_free, w->n_free);
  w->Lb.resize(m.limbs.size());
  w->Xb.resize(m.limbs.size());
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    w->Lb[i].setZero(w->limbs[i].freedoms, w->limbs[i].freedoms);
    w->Xb[i].setZero(w->limbs[i].freedoms, w->n_free);
  }
  w->frames.assign(static_cast<std::size_t>(joint_off), JointFrame{});
  w->link_R.assign(static_cast<std::size_t>(joint_off), Mat3::Identity());
  w->wrenches.assign(m.limbs.size(), WrenchBasis{});
  w->solved = false;
  w->e.setZero(w->n_eq);
  w->g.setZero(w->n_unknown);
  w->dx.setZero(w->n_unknown);
  w->colscale.setOnes(w->n_unknown);
  w->limb_residual.setZero(static_cast<Eigen::Index>(m.limbs.size()));
  w->limb_p.assign(m.limbs.size(), Vec3::Zero());
  w->unit_scale.setOnes(w->n_unknown);
  for (int k = 0; k < w->n_free; ++k)
    if (w->free_index[static_cast<std::size_t>(k)] >= 3) w->unit_scale(k) = w->L;
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    int c = w->n_free + w->limbs[i].offset;
    for (const auto& J : m.limbs[i].joints) {
      const bool angular[5][3] = {{true}, {false}, {true, true}, {true, true, true}, {true, false}};
      for (int k = 0; k < freedoms(J.type); ++k, ++c)
        if (angular[static_cast<int>(J.type)][k]) w->unit_scale(c) = w->L;
    }
  }
  w->theta_start = w->theta;
  w->theta_acc = w->theta;
  w->task_start.setZero(static_cast<Eigen::Index>(m.task.size()));
  for (int k = 0; k < PoseData::Work::kHistory; ++k) {
    w->theta_hist[static_cast<std::size_t>(k)] = w->theta;
    w->task_hist[static_cast<std::size_t>(k)] = w->task_start;
  }

  home_ranks(m, d, *w);
  for (std::size_t i = 0; i < m.limbs.size(); ++i) limb_reach(m.limbs[i], task, w->p_home, w->limbs[i].reach);

  d.status = PoseStatus::ok;
  d.message.clear();
  d.pose = m.home;
  d.p = w->p_home;
  d.R = w->R_home;
  d.iterations = 0;
  d.head.assign(m.head.joints.size(), 0.0);
  d.work = PoseData::Buffers(std::move(w));
}

JointFrame joint_frame(const Machine& m, const PoseData& d, int limb, int joint) {
  require(limb >= 0 && static_cast<std::size_t>(limb) < m.limbs.size() && static_cast<std::size_t>(limb) < d.q.size(),
          fmt::format("joint_frame: limb index {} out of range", limb));
  const Limb& L = m.limbs[static_cast<std::size_t>(limb)];
  require(joint >= 0 && static_cast<std::size_t>(joint) < L.joints.size(),
          fmt::format("joint_frame: joint index {} out of range in limb {}", joint, L.name));
  JointFrame out;
  walk_limb(L, d.q[static_cast<std::size_t>(limb)].data(),
            [&](int j, const Joint&, const Motion&, const JointFrame& f, const double*) {
              if (j == joint) out = f;
            });
  return out;
}

namespace {
/// The motion of the platform from home: T(p, R) T_home^-1.
Motion platform_motion(const Machine& m, const PoseData& d) {
  Motion M;
  M.R = d.R * platform_rotation(m, m.home.tail<3>()).transpose();
  M.t = d.p - M.R * m.home.head<3>();
  return M;
}
}  // namespace

JointFrame head_joint_frame(const Machine& m, const PoseData& d, int joint) {
  require(joint >= 0 && static_cast<std::size_t>(joint) < m.head.joints.size() &&
              static_cast<std::size_t>(joint) < d.head.size(),
          fmt::format("head_joint_frame: joint index {} out of range", joint));
  Motion G = platform_motion(m, d);
  for (int j = 0; j < joint; ++j)
    G = G * joint_motion(m.head.joints[static_cast<std::size_t>(j)], &d.head[static_cast<std::size_t>(j)]);
  const Joint& J = m.head.joints[static_cast<std::size_t>(joint)];
  return frame_of(J, G, &d.head[static_cast<std::size_t>(joint)]);
}

Vec3 tool_tip(const Machine& m, const PoseData& d) {
  require(d.head.size() == m.head.joints.size(), "tool_tip: PoseData is not sized for this machine");
  Motion G = platform_motion(m, d);
  for (std::size_t j = 0; j < m.head.joints.size(); ++j) G = G * joint_motion(m.head.joints[j], &d.head[j]);
  return G(m.head.tool);
}

Vec3 reference_point(const Machine& m, const PoseData& d) { return d.p + d.R * m.point; }

std::vector<double> actuator_values(const Machine& m, const PoseData& d) {
  std::vector<double> out;
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const Limb& L = m.limbs[i];
    if (L.actuated < 0) continue;
    int col = 0;
    for (int j = 0; j < L.actuated; ++j) col += freedoms(L.joints[static_cast<std::size_t>(j)].type);
    out.push_back(L.joints[static_cast<std::size_t>(L.actuated)].offset + d.q.at(i).at(static_cast<std::size_t>(col)));
  }
  return out;
}

}  // namespace pkm::mechanism
