#include "pkm/io/csv.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace pkm::io {

std::string map_csv(const workspace::Map2D& map, const std::string& outer_name, const std::string& inner_name,
                    const std::string& value_name, double coord_scale) {
  return map_csv(map, outer_name, inner_name, value_name, coord_scale, coord_scale);
}

std::string map_csv(const workspace::Map2D& map, const std::string& outer_name, const std::string& inner_name,
                    const std::string& value_name, double outer_scale, double inner_scale) {
  const std::size_t nr = map.outer.size(), nc = map.inner.size();
  // the coordinates repeat along rows and columns: format each once
  std::vector<std::string> xs(nr), ys(nc);
  for (std::size_t i = 0; i < nr; ++i) xs[i] = fmt::format("{:.10g},", map.outer[i] * outer_scale);
  for (std::size_t j = 0; j < nc; ++j) ys[j] = fmt::format("{:.10g},", map.inner[j] * inner_scale);
  std::vector<std::string> rows(nr);
  const long n = static_cast<long>(nr);
#pragma omp parallel for schedule(dynamic, 8)
  for (long ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    fmt::memory_buffer b;
    b.reserve(nc * 40);
    const std::string& x = xs[i];
    for (std::size_t j = 0; j < nc; ++j) {
      const std::size_t k = i * nc + j;
      b.append(x.data(), x.data() + x.size());
      b.append(ys[j].data(), ys[j].data() + ys[j].size());
      if (map.status[k] == PoseStatus::ok) {
        fmt::format_to(std::back_inserter(b), "{:.10g},ok\n", map.value[k]);
      } else if (map.status[k] == PoseStatus::ill_conditioned && std::isfinite(map.value[k])) {
        // the value is kept, flagged by the status
        fmt::format_to(std::back_inserter(b), "{:.10g},ill-conditioned\n", map.value[k]);
      } else {
        const char* st = to_string(map.status[k]);
        b.push_back(',');
        b.append(st, st + std::strlen(st));
        b.push_back('\n');
      }
    }
    rows[i].assign(b.data(), b.size());
  }
  std::size_t total = 64;
  for (const auto& r : rows) total += r.size();
  std::string out;
  out.reserve(total);
  out += fmt::format("{},{},{},status\n", outer_name, inner_name, value_name);
  for (const auto& r : rows) out += r;
  return out;
}

}  // namespace pkm::io
