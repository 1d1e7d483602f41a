#include "pkm/io/grid.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>

#include "pkm/core/error.hpp"
#include "pkm/io/hdf5.hpp"
#include "pkm/io/npy.hpp"

namespace pkm::io {

std::size_t GridData::size() const {
  if (axes.empty()) return 0;
  std::size_t n = 1;
  for (const auto& a : axes) n *= a.values.size();
  return n;
}

void GridData::check() const {
  require(!axes.empty() && axes.size() <= 3, fmt::format("grid: {} axes (1 to 3 supported)", axes.size()));
  const std::size_t n = size();
  for (const auto& f : fields)
    require(f.values.size() == n, fmt::format("grid: field '{}' has {} values for {} points", f.name, f.values.size(), n));
  require(status.size() == n, fmt::format("grid: {} statuses for {} points", status.size(), n));
  std::set<std::string> names{"status"};
  const auto name_ok = [&](const std::string& s) {
    require(!s.empty() && s.find_first_of("/\\\0") == std::string::npos && s != "." && s != "..",
            fmt::format("grid: '{}' cannot name an output file or dataset", s));
    require(names.insert(s).second, fmt::format("grid: the name '{}' is used twice (axes, fields and status)", s));
  };
  for (const auto& a : axes) name_ok(a.name);
  for (const auto& f : fields) name_ok(f.name);
}

Formats parse_formats(const std::string& text) {
  Formats f{false, false, false};
  std::set<std::string> seen;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string t = text.substr(start, end - start);
    if (t == "csv") f.csv = true;
    else if (t == "npy") f.npy = true;
    else if (t == "hdf5" || t == "h5") f.hdf5 = true;
    else
      throw InvalidInput(fmt::format("--format: '{}' is not a format: give csv, npy or hdf5, or a list such as npy,hdf5", t));
    if (!seen.insert(t).second) throw InvalidInput(fmt::format("--format: '{}' is given twice", t));
    start = end + 1;
  }
  return f;
}

double round_significant(double v, int digits) {
  if (!std::isfinite(v) || v == 0) return v;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  double r = v;
  std::from_chars(buf, buf + std::strlen(buf), r);
  return r;
}

namespace {

/// Shortest round-trip text of v into p (at most 24 characters); nothing for NaN.
inline char* put(char* p, double v) {
  if (std::isnan(v)) return p;
  return std::to_chars(p, p + 32, v).ptr;
}

}  // namespace

void append_shortest(std::string& out, double v) {
  char buf[32];
  out.append(buf, put(buf, v));
}

std::vector<std::string> grid_csv_blocks(const GridData& g) {
  g.check();
  std::string head;
  for (const auto& a : g.axes) head += fmt::format("{}_{},", a.name, a.unit);
  for (const auto& f : g.fields) head += f.name + ",";
  head += "status\n";
  // the coordinates repeat: format each once, with its comma
  std::vector<std::vector<std::string>> coord(g.axes.size());
  for (std::size_t k = 0; k < g.axes.size(); ++k)
    for (double v : g.axes[k].values) {
      std::string s;
      append_shortest(s, v);
      s += ',';
      coord[k].push_back(std::move(s));
    }
  static const char* const kStatus[] = {"ok\n", "unreachable\n", "singular\n", "ill-conditioned\n", "limit\n"};
  const std::size_t n = g.size(), nf = g.fields.size();
  const std::size_t last = g.axes.back().values.size();
  const std::size_t mid = g.axes.size() >= 2 ? g.axes[g.axes.size() - 2].values.size() : 1;
  constexpr std::size_t kBlock = 4096;
  const std::size_t nb = (n + kBlock - 1) / kBlock;
  std::vector<std::string> blocks(nb + 1);
  blocks[0] = std::move(head);
  const long nbl = static_cast<long>(nb);
  std::size_t row_bytes = 8;
  for (const auto& c : coord) row_bytes += c.empty() ? 0 : c.front().size() + 8;
  row_bytes += nf * 25 + 16;
#pragma omp parallel for schedule(dynamic, 4)
  for (long b = 0; b < nbl; ++b) {
    const std::size_t k0 = static_cast<std::size_t>(b) * kBlock, k1 = std::min(n, k0 + kBlock);
    std::string& s = blocks[static_cast<std::size_t>(b) + 1];
    s.resize((k1 - k0) * row_bytes + 64);
    char* p = s.data();
    for (std::size_t k = k0; k < k1; ++k) {
      // coordinates of point k (C order, the last axis fastest)
      std::size_t idx[3] = {0, 0, 0};
      const std::size_t na = g.axes.size();
      idx[na - 1] = k % last;
      if (na >= 2) idx[na - 2] = (k / last) % mid;
      if (na == 3) idx[0] = k / (last * mid);
      for (std::size_t a = 0; a < na; ++a) {
        const std::string& c = coord[a][idx[a]];
        std::memcpy(p, c.data(), c.size());
        p += c.size();
      }
      for (std::size_t f = 0; f < nf; ++f) {
        p = put(p, g.fields[f].values[k]);
        *p++ = ',';
      }
      const std::uint8_t st = g.status[k];
      const char* t = st < 5 ? kStatus[st] : "unknown\n";
      const std::size_t tl = std::strlen(t);
      std::memcpy(p, t, tl);
      p += tl;
    }
    s.resize(static_cast<std::size_t>(p - s.data()));
  }
  return blocks;
}

void write_grid_csv(const std::filesystem::path& path, const GridData& g) {
  const auto blocks = grid_csv_blocks(g);
  std::ofstream f(path, std::ios::binary);
  if (!f) throw InvalidInput(fmt::format("cannot write {}: check the folder exists and is writable", path.string()));
  for (const auto& b : blocks) f.write(b.data(), static_cast<std::streamsize>(b.size()));
  f.close();
  if (!f) throw InvalidInput(fmt::format("cannot write {} (disk full?)", path.string()));
}

namespace {

std::vector<std::size_t> shape_of(const GridData& g) {
  std::vector<std::size_t> s;
  for (const auto& a : g.axes) s.push_back(a.values.size());
  return s;
}

void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw InvalidInput(fmt::format("cannot write {}: check the folder exists and is writable", path.string()));
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  f.close();
  if (!f) throw InvalidInput(fmt::format("cannot write {} (disk full?)", path.string()));
}

}  // namespace

void write_grid_npy(const std::filesystem::path& dir, const GridData& g, const std::string& status_name,
                    const std::string& suffix) {
  g.check();
  const auto shape = shape_of(g);
  for (const auto& a : g.axes)
    write_bytes(dir / (a.name + ".npy"), npy_bytes(a.values.data(), a.values.size(), {a.values.size()}));
  for (const auto& f : g.fields)
    write_bytes(dir / (f.name + suffix + ".npy"), npy_bytes(f.values.data(), f.values.size(), shape));
  write_bytes(dir / (status_name + suffix + ".npy"), npy_bytes(g.status.data(), g.status.size(), shape));
}

void write_grid_hdf5(const std::filesystem::path& path, const GridData& g) {
  g.check();
  const auto shape = shape_of(g);
  Hdf5File h(path);
  std::string axes;
  for (const auto& a : g.axes) {
    h.dataset(a.name, a.values.data(), {a.values.size()});
    h.attribute(a.name, "units", a.unit);
    h.attribute(a.name, "description", "grid coordinate (task coordinate " + a.name + ")");
    axes += (axes.empty() ? "" : ",") + a.name;
  }
  for (const auto& f : g.fields) {
    h.dataset(f.name, f.values.data(), shape);
    h.attribute(f.name, "units", f.unit);
    if (!f.description.empty()) h.attribute(f.name, "description", f.description);
    h.attribute(f.name, "axes", axes);
  }
  h.dataset("status", g.status.data(), shape);
  h.attribute("status", "units", "1");
  h.attribute("status", "codes", "0 ok, 1 unreachable, 2 singular, 3 ill-conditioned, 4 limit");
  h.attribute("status", "axes", axes);
  h.attribute("/", "axes", axes);
  for (const auto& [k, v] : g.attributes) h.attribute("/", k, v);
  h.close();
}

std::vector<std::string> write_grid(const std::filesystem::path& dir, const GridData& g, const Formats& f,
                                    const std::string& csv_stem, const std::string& h5_stem,
                                    const std::string& status_name, const std::string& suffix) {
  std::vector<std::string> names;
  if (f.csv) {
    write_grid_csv(dir / (csv_stem + ".csv"), g);
    names.push_back(csv_stem + ".csv");
  }
  if (f.npy) {
    write_grid_npy(dir, g, status_name, suffix);
    for (const auto& a : g.axes) names.push_back(a.name + ".npy");
    for (const auto& x : g.fields) names.push_back(x.name + suffix + ".npy");
    names.push_back(status_name + suffix + ".npy");
  }
  if (f.hdf5) {
    write_grid_hdf5(dir / (h5_stem + ".h5"), g);
    names.push_back(h5_stem + ".h5");
  }
  return names;
}

}  // namespace pkm::io
