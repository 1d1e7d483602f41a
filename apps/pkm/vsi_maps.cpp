#include "vsi_maps.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "common.hpp"
#include "machine_args.hpp"
#include "pkm/core/interrupt.hpp"
#include "pkm/core/units.hpp"
#include "pkm/io/grid.hpp"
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

namespace {

/// The grid's axis `t` of machine m: values converted to file units, last-bit noise rounded off.
io::GridAxis axis(const mechanism::Machine& m, int t, const std::vector<double>& values) {
  io::GridAxis a;
  const auto tu = static_cast<std::size_t>(t);
  a.name = m.task[tu].name;
  a.unit = task_unit(m, tu);
  const double s = task_scale(m, tu);
  for (double v : values) a.values.push_back(io::round_significant(v / s));
  return a;
}

io::GridField vsi_field() {
  io::GridField f;
  f.name = "vsi";
  f.unit = "1/(N*mm)";
  f.description = "virtual-work stiffness index kappa = 1/(W^T C W) at o (seed 000, eq. 28); NaN where status is not "
                  "ok or ill-conditioned";
  return f;
}

/// Up to `n` layer indices spread evenly over 0..nl-1, ends included.
std::vector<std::size_t> spread(std::size_t nl, std::size_t n) {
  std::vector<std::size_t> v;
  if (nl <= n) {
    for (std::size_t k = 0; k < nl; ++k) v.push_back(k);
    return v;
  }
  for (std::size_t k = 0; k < n; ++k) v.push_back((k * (nl - 1) + (n - 1) / 2) / (n - 1));
  return v;
}

}  // namespace

// long-function: one loop over the layers that computes each layer's map and writes its CSV,
// figure and summary row, then the whole-grid forms from the same maps; left whole in issue 15.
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
  require(!req.volume || layered, "vsi map: a volume needs its third coordinate");
  const std::vector<double> layers = layered ? req.layer_values : std::vector<double>{0.0};
  const std::size_t nl = layers.size();
  // the whole grid (layers first) for the binary forms and a volume's single CSV
  const bool whole = req.formats.npy || req.formats.hdf5 || (req.volume && req.formats.csv);
  io::GridData grid;
  if (whole) {
    if (layered) grid.axes.push_back(axis(m, req.layer, layers));
    grid.axes.push_back(axis(m, req.outer, req.outer_values));
    grid.axes.push_back(axis(m, req.inner, req.inner_values));
    grid.fields.push_back(vsi_field());
    grid.fields[0].name = req.prefix;
    const std::size_t n = grid.size();
    grid.fields[0].values.reserve(n);
    grid.status.reserve(n);
    grid.attributes = req.attributes;
  }
  // a volume draws up to six of its layers side by side (vsi_slices.png)
  const auto drawn = req.volume ? spread(nl, 6) : std::vector<std::size_t>{};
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
    // one pass: the counts per status and the extremes over the ok poses
    std::size_t counts[5] = {0, 0, 0, 0, 0}, at_max = 0;
    s.vsi_min = INFINITY;
    s.vsi_max = -INFINITY;
    for (std::size_t k = 0; k < map.size(); ++k) {
      const auto c = static_cast<std::size_t>(map.status[k]);
      ++counts[c < 5 ? c : 1];
      if (map.status[k] == PoseStatus::ok) {
        s.vsi_min = std::min(s.vsi_min, map.value[k]);
        if (map.value[k] > s.vsi_max) {
          s.vsi_max = map.value[k];
          at_max = k;
        }
      }
    }
    s.ok = counts[0];
    s.unreachable = counts[1];
    s.singular = counts[2];
    s.ill_conditioned = counts[3];
    s.limit = counts[4];
    if (s.ok > 0) {
      s.outer_at_max = map.outer[at_max / map.inner.size()] / sx;
      s.inner_at_max = map.inner[at_max % map.inner.size()] / sy;
    }
    if (s.ok == 0) s.vsi_min = s.vsi_max = std::nan("");
    io::GridData layer_grid;
    if (!req.volume && req.formats.csv) {
      layer_grid.axes = {axis(m, req.outer, req.outer_values), axis(m, req.inner, req.inner_values)};
      layer_grid.fields.push_back(vsi_field());
      std::swap(layer_grid.fields[0].values, map.value);  // lent to the CSV writer, no copy
      layer_grid.status.reserve(map.status.size());
      for (auto c : map.status) layer_grid.status.push_back(static_cast<std::uint8_t>(c));
      s.csv = base + ".csv";
      io::write_grid_csv(out.path(s.csv), layer_grid);
      std::swap(layer_grid.fields[0].values, map.value);
    }
    if (whole) {
      auto& v = grid.fields[0].values;
      if (nl == 1 && !req.figures && !maps_out) {
        v = std::move(map.value);  // nothing else needs the map's values
        map.value.clear();
      } else {
        v.insert(v.end(), map.value.begin(), map.value.end());
      }
      grid.status.reserve(grid.status.size() + map.status.size());
      for (auto c : map.status) grid.status.push_back(static_cast<std::uint8_t>(c));
    }
    const bool draw = req.figures && (!req.volume || std::find(drawn.begin(), drawn.end(), il) != drawn.end());
    if (draw) {
      // the title names what the map holds fixed (the other task coordinates)
      std::vector<std::string> fixed;
      for (std::size_t t = 0; t < m.task.size(); ++t)
        if (static_cast<int>(t) != req.outer && static_cast<int>(t) != req.inner && static_cast<int>(t) != req.layer)
          fixed.push_back(fmt::format("{} = {:g} {}", m.task[t].name, w.task[t] / task_scale(m, t), task_unit(m, t)));
      std::string title = layered ? layer_text : m.name;
      for (const auto& f : fixed) title += ", " + f;
      auto p = panel(map, title + req.title, sx, sy);
      if (!req.volume) plot::heatmaps(out.path(base + ".png").string(), std::vector<plot::HeatmapPanel>{p}, st);
      panels.push_back(std::move(p));
    }
    summaries.push_back(s);
    if (maps_out) maps_out->push_back(std::move(map));
  }
  if (req.figures && req.volume) plot::heatmaps(out.path(req.prefix + "_slices.png").string(), panels, st);
  else if (req.figures && nl > 1) plot::heatmaps(out.path(req.prefix + "_all.png").string(), panels, st);
  if (whole) {
    io::Formats f = req.formats;
    f.csv = req.volume && req.formats.csv;  // the layers of the 2-UPR-PRU form have their own CSV files
    io::write_grid(out.folder(), grid, f, req.prefix, req.prefix, req.prefix == "vsi" ? "status" : req.prefix + "_status");
  }
  return summaries;
}

}  // namespace pkm::cli
