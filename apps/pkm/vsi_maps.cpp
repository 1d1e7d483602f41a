#include "vsi_maps.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "common.hpp"
#include "machine_args.hpp"
#include "pkm/core/interrupt.hpp"
#include "pkm/core/units.hpp"
#include "pkm/io/csv.hpp"
#include "pkm/plot/heatmap.hpp"
#include "pkm/workspace/vsi_map.hpp"

namespace pkm::cli {

std::string z_label(double z) { return fmt::format("{:g}", z); }

namespace {

/// PLplot text of a task coordinate's name: Greek for the usual angle names.
std::string plot_name(const std::string& n) {
  static const std::pair<const char*, const char*> greek[] = {
      {"alpha", "#ga"}, {"beta", "#gb"}, {"gamma", "#gg"}, {"theta", "#gh"}, {"phi", "#gf"}, {"psi", "#gq"}};
  for (const auto& [name, code] : greek)
    if (n == name) return code;
  return n;
}

plot::HeatmapPanel panel(const workspace::Map2D& m, const std::string& title, double sx, double sy) {
  plot::HeatmapPanel p;
  p.title = title;
  for (double b : m.outer) p.x.push_back(b / sx);
  for (double g : m.inner) p.y.push_back(g / sy);
  p.value = m.value;
  p.status.reserve(m.status.size());
  for (auto s : m.status) p.status.push_back(static_cast<std::uint8_t>(s));
  return p;
}

}  // namespace

std::vector<VsiMapSummary> write_vsi_maps(io::StagedDir& out, const VsiMapRequest& req,
                                          std::vector<workspace::Map2D>* maps_out) {
  require(req.machine != nullptr, "vsi map: no machine");
  const auto& m = req.machine->machine;
  const auto io_ = static_cast<std::size_t>(req.outer), ii = static_cast<std::size_t>(req.inner);
  const double sx = task_scale(m, io_), sy = task_scale(m, ii);
  const std::string xname = m.task[io_].name, yname = m.task[ii].name;
  plot::HeatmapStyle st;
  st.x_label = fmt::format("{} ({})", plot_name(xname), task_unit(m, io_));
  st.y_label = fmt::format("{} ({})", plot_name(yname), task_unit(m, ii));
  st.value_label = "VSI (1/(N mm))";

  std::vector<VsiMapSummary> summaries;
  std::vector<plot::HeatmapPanel> panels;
  const bool tty = stderr_is_tty();
  const bool layered = req.layer >= 0;
  const std::vector<double> layers = layered ? req.layer_values : std::vector<double>{0.0};
  const std::size_t nl = layers.size();
  for (std::size_t il = 0; il < nl; ++il) {
    throw_if_interrupted();
    workspace::VsiMapRequest w;
    w.outer = req.outer;
    w.inner = req.inner;
    w.outer_values = req.outer_values;
    w.inner_values = req.inner_values;
    w.task = req.task;
    w.W_o = req.wrench;
    std::string layer_text, base = req.prefix;
    double layer_file = 0;
    if (layered) {
      const auto il_ = static_cast<std::size_t>(req.layer);
      w.task[il_] = layers[il];
      layer_file = layers[il] / task_scale(m, il_);
      layer_text = fmt::format("{} = {} {}", m.task[il_].name, z_label(layer_file), task_unit(m, il_));
      base = fmt::format("{}_{}{}", req.prefix, m.task[il_].name, z_label(layer_file));
    }
    const auto t0 = std::chrono::steady_clock::now();
    workspace::Progress progress;
    if (tty)
      progress = [&](std::size_t done, std::size_t total) {
        const int width = 40;
        const int fill = static_cast<int>(width * done / total);
        fmt::print(stderr, "\rvsi-map {} ({}/{}) [{}{}] {:3d}%", layer_text, il + 1, nl, std::string(fill, '#'),
                   std::string(width - fill, ' '), static_cast<int>(100 * done / total));
      };
    auto map = workspace::vsi_map(m, w, progress, req.machine->accelerator.get());
    if (tty) fmt::print(stderr, "\n");
    VsiMapSummary s;
    s.layer = layer_file;
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    s.ok = map.count(PoseStatus::ok);
    s.unreachable = map.count(PoseStatus::unreachable);
    s.singular = map.count(PoseStatus::singular);
    s.ill_conditioned = map.count(PoseStatus::ill_conditioned);
    s.limit = map.count(PoseStatus::limit);
    s.vsi_min = INFINITY;
    s.vsi_max = -INFINITY;
    for (std::size_t k = 0; k < map.size(); ++k)
      if (map.status[k] == PoseStatus::ok) {
        s.vsi_min = std::min(s.vsi_min, map.value[k]);
        if (map.value[k] > s.vsi_max) {
          s.vsi_max = map.value[k];
          s.outer_at_max = map.outer[k / map.inner.size()] / sx;
          s.inner_at_max = map.inner[k % map.inner.size()] / sy;
        }
      }
    if (s.ok == 0) s.vsi_min = s.vsi_max = std::nan("");
    s.csv = base + ".csv";
    out.write(s.csv, io::map_csv(map, fmt::format("{}_{}", xname, task_unit(m, io_)),
                                 fmt::format("{}_{}", yname, task_unit(m, ii)), "vsi", 1.0 / sx, 1.0 / sy));
    if (req.figures) {
      // the title names what the map holds fixed (the other task coordinates)
      std::vector<std::string> fixed;
      for (std::size_t t = 0; t < m.task.size(); ++t)
        if (static_cast<int>(t) != req.outer && static_cast<int>(t) != req.inner && static_cast<int>(t) != req.layer)
          fixed.push_back(fmt::format("{} = {:g} {}", m.task[t].name, w.task[t] / task_scale(m, t), task_unit(m, t)));
      std::string title = layered ? layer_text : m.name;
      for (const auto& f : fixed) title += ", " + f;
      auto p = panel(map, title + req.title, sx, sy);
      plot::heatmaps(out.path(base + ".png").string(), std::vector<plot::HeatmapPanel>{p}, st);
      panels.push_back(std::move(p));
    }
    summaries.push_back(s);
    if (maps_out) maps_out->push_back(std::move(map));
  }
  if (req.figures && nl > 1) plot::heatmaps(out.path(req.prefix + "_all.png").string(), panels, st);
  return summaries;
}

}  // namespace pkm::cli
