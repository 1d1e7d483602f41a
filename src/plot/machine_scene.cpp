#include "pkm/plot/machine_scene.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/pose.hpp"

namespace pkm::plot {

namespace {

using mechanism::Joint;
using mechanism::JointType;
using mechanism::Machine;
using mechanism::PoseData;

// Index of joint j's first value in the limb's PoseData::q row.
std::size_t first_value(const mechanism::Limb& L, std::size_t j) {
  std::size_t col = 0;
  for (std::size_t k = 0; k < j; ++k) col += static_cast<std::size_t>(mechanism::freedoms(L.joints[k].type));
  return col;
}

std::size_t slide_value(const Joint& J) { return detail::slide_value_index(J.type); }

// The task vectors sampled over the ranges: home, each ranged coordinate at its two ends (the
// others at home), and the corners of all ranged coordinates (at most 2^6); none without ranges.
std::vector<std::vector<double>> range_samples(const Machine& m) {
  std::vector<double> home(m.task.size(), 0.0);
  std::vector<std::size_t> ranged;
  for (std::size_t i = 0; i < m.task.size(); ++i) {
    const auto& c = m.task[i];
    if (c.pose_index >= 0) home[i] = m.home(c.pose_index);
    if (c.pose_index >= 0 && c.has_range) ranged.push_back(i);  // head joints do not move the limbs
  }
  if (ranged.empty()) return {};
  std::vector<std::vector<double>> out{home};
  for (std::size_t i : ranged)
    for (double v : {m.task[i].min, m.task[i].max}) {
      auto t = home;
      t[i] = v;
      out.push_back(t);
    }
  if (ranged.size() >= 2)
    for (std::size_t mask = 0; mask < (std::size_t{1} << ranged.size()); ++mask) {
      auto t = home;
      for (std::size_t b = 0; b < ranged.size(); ++b)
        t[ranged[b]] = (mask >> b) & 1 ? m.task[ranged[b]].max : m.task[ranged[b]].min;
      out.push_back(t);
    }
  return out;
}

}  // namespace

std::vector<SlideTravel> slide_travels(const Machine& m) {
  std::vector<SlideTravel> out;
  for (std::size_t i = 0; i < m.limbs.size(); ++i)
    for (std::size_t j = 0; j < m.limbs[i].joints.size(); ++j) {
      const auto& J = m.limbs[i].joints[j];
      if (J.type != JointType::P && J.type != JointType::C) continue;
      SlideTravel t;
      t.limb = static_cast<int>(i);
      t.joint = static_cast<int>(j);
      t.min = INFINITY;
      t.max = -INFINITY;
      if (const auto lim = detail::slide_limits(J)) {
        t.min = (*lim)[0], t.max = (*lim)[1], t.source = "limits";
      }
      out.push_back(t);
    }
  // the rest from the values the joints take over the ranges
  const bool need = std::any_of(out.begin(), out.end(), [](const SlideTravel& t) { return t.source.empty(); });
  if (need && !m.task.empty()) {
    PoseData d;
    for (const auto& task : range_samples(m)) {
      mechanism::reset_to_home(m, d);
      if (mechanism::close_loops(m, task, d) == PoseStatus::unreachable) continue;
      for (auto& t : out) {
        if (t.source == "limits") continue;
        const auto& L = m.limbs[static_cast<std::size_t>(t.limb)];
        const auto& J = L.joints[static_cast<std::size_t>(t.joint)];
        const double q = d.q[static_cast<std::size_t>(t.limb)][first_value(L, static_cast<std::size_t>(t.joint)) + slide_value(J)];
        if (!std::isfinite(q)) continue;
        t.min = std::min(t.min, q), t.max = std::max(t.max, q), t.source = "ranges";
      }
    }
  }
  const double size = mechanism::machine_size(m);
  for (auto& t : out) {
    if (t.source.empty()) t.min = -0.25 * size, t.max = 0.25 * size, t.source = "size";
    // a joint that does not move over the ranges: a short rail, so that it still shows
    if (t.max - t.min < 0.02 * size) {
      const double c = 0.5 * (t.min + t.max);
      t.min = c - 0.01 * size, t.max = c + 0.01 * size;
    }
  }
  return out;
}

// long-function: one pass over the limbs that places rails, joints, links and outlines into one
// scene with their shared scale; left whole in issue 15.
Scene machine_scene(const Machine& m, const PoseData& d, const std::string& title) {
  Scene s;
  s.title = title;
  const double g = m.gravity.norm();
  s.up = g > 0 && std::isfinite(g) ? Vec3(-m.gravity / g) : Vec3::UnitZ();
  const Vec3 o = mechanism::reference_point(m, d);
  const auto travels = slide_travels(m);
  const double size = mechanism::machine_size(m);
  std::vector<Vec3> base, platform;
  std::vector<std::pair<JointType, mechanism::JointFrame>> axes;  // R, U, C axes, drawn short
  static constexpr std::array<int, 8> kLimbColours{2, 3, 4, 5, 6, 7, 8, 1};
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const auto& L = m.limbs[i];
    const int li = static_cast<int>(i);
    ScenePolyline line;
    line.colour = kLimbColours[i % kLimbColours.size()];
    line.width = 3;
    line.label = L.name;
    // the platform point of the limb (a segment end fixed to the platform), if any
    std::optional<Vec3> platform_point;
    for (const auto& seg : L.segments) {
      if (seg.to.joint < 0) platform_point = d.p + d.R * seg.to.platform_point;
      if (seg.from.joint < 0 && !platform_point) platform_point = d.p + d.R * seg.from.platform_point;
    }
    std::optional<Vec3> base_point;
    for (std::size_t j = 0; j < L.joints.size(); ++j) {
      const auto& J = L.joints[j];
      const int ji = static_cast<int>(j);
      const auto f = mechanism::joint_frame(m, d, li, ji);
      if (J.has_point()) {
        line.points.push_back(f.point);
        if (j == 0) base_point = f.point;
        axes.push_back({J.type, f});
        s.markers.push_back({f.point, mechanism::to_string(J.type), line.colour, J.actuated ? J.name + " (act.)" : J.name});
      }
      if (J.type != JointType::P && J.type != JointType::C) continue;
      // the rail: the slider's locus over the travel, along the joint's current axis
      const auto tr = std::find_if(travels.begin(), travels.end(),
                                   [&](const SlideTravel& t) { return t.limb == li && t.joint == ji; });
      const double q = d.q[i][first_value(L, j) + slide_value(J)];
      const Vec3 axis = f.axis.normalized();
      Vec3 slider;
      if (J.type == JointType::C) {
        slider = f.point + q * axis;
      } else {
        slider = platform_point.value_or(d.p);
        for (std::size_t k = j + 1; k < L.joints.size(); ++k)
          if (L.joints[k].has_point()) {
            slider = mechanism::joint_frame(m, d, li, static_cast<int>(k)).point;
            break;
          }
      }
      const double lo = std::min(tr->min, q), hi = std::max(tr->max, q);
      SceneRail r;
      r.from = slider + (lo - q) * axis;
      r.to = slider + (hi - q) * axis;
      r.slider = slider;
      r.colour = line.colour;
      s.rails.push_back(r);
      if (J.type == JointType::P) {
        s.markers.push_back({slider, "P", line.colour, J.actuated ? J.name + " (act.)" : J.name});
        // a limb that starts on a rail is fixed to the base by the rail: its end nearer O
        if (j == 0) base_point = r.from.norm() <= r.to.norm() ? r.from : r.to;
      }
    }
    if (platform_point) line.points.push_back(*platform_point);
    if (base_point) base.push_back(*base_point);
    if (!line.points.empty()) platform.push_back(line.points.back());
    if (!line.points.empty()) s.lines.push_back(std::move(line));
  }
  auto outline = [&](std::vector<Vec3> pts, int colour, const std::string& label) {
    if (pts.size() < 2) return;
    Vec3 c = Vec3::Zero();
    for (const auto& p : pts) c += p;
    c /= static_cast<double>(pts.size());
    // order around the centre (in the best-fit plane) so the outline does not cross itself
    Mat3 cov = Mat3::Zero();
    for (const auto& p : pts) cov += (p - c) * (p - c).transpose();
    const Eigen::SelfAdjointEigenSolver<Mat3> es(cov);
    const Vec3 e1 = es.eigenvectors().col(2), e2 = es.eigenvectors().col(1);
    std::sort(pts.begin(), pts.end(), [&](const Vec3& a, const Vec3& b) {
      return std::atan2((a - c).dot(e2), (a - c).dot(e1)) < std::atan2((b - c).dot(e2), (b - c).dot(e1));
    });
    pts.push_back(pts.front());
    s.lines.push_back({pts, colour, 2.5, label, pts.size() >= 4});
  };
  outline(base, kBaseColour, "base (fixed)");
  outline(platform, kPlatformColour, "platform (moving)");
  double scale = 0;
  for (const auto& p : base) scale = std::max(scale, (p - o).norm());
  if (scale == 0) scale = size;
  scale = std::max(20.0, 0.2 * scale);
  // the rotation axes of R, C and U joints as short thin lines through their points (U: both)
  for (const auto& [type, f] : axes) {
    if (type == JointType::S) continue;
    const double h = 0.35 * scale;
    s.lines.push_back({{f.point - h * f.axis, f.point + h * f.axis}, 10, 1.0, "joint axis"});
    if (type == JointType::U) s.lines.push_back({{f.point - h * f.axis2, f.point + h * f.axis2}, 10, 1.0, "joint axis"});
  }
  s.frames.push_back({Vec3::Zero(), Mat3::Identity(), scale, "B"});
  s.frames.push_back({d.p, d.R, 0.8 * scale, "P"});
  s.markers.push_back({o, "o", 10, "o"});
  if (m.head.present()) {
    ScenePolyline h;
    h.colour = 9;
    h.width = 3;
    h.label = "head";
    h.points.push_back(d.p);
    for (std::size_t j = 0; j < m.head.joints.size(); ++j) {
      const auto f = mechanism::head_joint_frame(m, d, static_cast<int>(j));
      h.points.push_back(f.point);
      s.markers.push_back({f.point, mechanism::to_string(m.head.joints[j].type), 9, m.head.joints[j].name});
    }
    const Vec3 tip = mechanism::tool_tip(m, d);
    h.points.push_back(tip);
    s.markers.push_back({tip, "tool", 9, "tool"});
    s.lines.push_back(std::move(h));
  }
  if (std::any_of(s.markers.begin(), s.markers.end(),
                  [](const SceneMarker& k) { return k.label.find("(act.)") != std::string::npos; }))
    s.legend_notes.push_back("(act.) actuated");
  std::string travel_note;
  if (!travels.empty()) {
    const auto& src = travels.front().source;
    const bool same = std::all_of(travels.begin(), travels.end(), [&](const SlideTravel& t) { return t.source == src; });
    travel_note = same ? (src == "limits"   ? "; rails: the joints' limits"
                          : src == "ranges" ? "; rails: travel over the task ranges"
                                            : "; rails: +-25 % of the machine's size")
                       : "; rails: the joints' limits or travel over the task ranges";
  }
  int k = 0;
  s.up.cwiseAbs().maxCoeff(&k);
  s.notes.push_back(fmt::format("up the page: {}{} (gravity {:g}, {:g}, {:g} m/s^2){}", s.up[k] > 0 ? "+" : "-", "xyz"[k],
                                m.gravity.x() / 1000, m.gravity.y() / 1000, m.gravity.z() / 1000, travel_note));
  return s;
}

}  // namespace pkm::plot
