// io layer: outputs (result writers, above what they report; README layer table)
#include "pkm/io/grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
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

namespace {

/// What every CSV row of a grid needs, formatted once: the header, each coordinate's text with
/// its comma, and a bound on the bytes of a row.
struct CsvLayout {
  std::string head;
  std::vector<std::vector<std::string>> coord;
  std::size_t row_bytes = 0;
};

CsvLayout csv_layout(const GridData& g) {
  CsvLayout L;
  for (const auto& a : g.axes) L.head += fmt::format("{}_{},", a.name, a.unit);
  for (const auto& f : g.fields) L.head += f.name + ",";
  L.head += "status\n";
  L.coord.resize(g.axes.size());
  for (std::size_t k = 0; k < g.axes.size(); ++k) {
    std::size_t longest = 0;
    for (double v : g.axes[k].values) {
      std::string s;
      append_shortest(s, v);
      s += ',';
      longest = std::max(longest, s.size());
      L.coord[k].push_back(std::move(s));
    }
    L.row_bytes += longest;
  }
  L.row_bytes += g.fields.size() * 25 + 17;  // a double is at most 24 characters; "ill-conditioned\n"
  return L;
}

/// Rows k0..k1-1 of `g` into `p` (room for (k1 - k0) * row_bytes); returns the end.
char* csv_rows(const GridData& g, const CsvLayout& L, std::size_t k0, std::size_t k1, char* p) {
  static const char* const kStatus[] = {"ok\n", "unreachable\n", "singular\n", "ill-conditioned\n", "limit\n"};
  static const std::size_t kLen[] = {3, 12, 9, 16, 6};
  const std::size_t na = g.axes.size(), nf = g.fields.size();
  const std::size_t last = g.axes.back().values.size();
  const std::size_t mid = na >= 2 ? g.axes[na - 2].values.size() : 1;
  for (std::size_t k = k0; k < k1; ++k) {
    // coordinates of point k (C order, the last axis fastest)
    std::size_t idx[3] = {0, 0, 0};
    idx[na - 1] = k % last;
    if (na >= 2) idx[na - 2] = (k / last) % mid;
    if (na == 3) idx[0] = k / (last * mid);
    for (std::size_t a = 0; a < na; ++a) {
      const std::string& c = L.coord[a][idx[a]];
      std::memcpy(p, c.data(), c.size());
      p += c.size();
    }
    for (std::size_t f = 0; f < nf; ++f) {
      p = put(p, g.fields[f].values[k]);
      *p++ = ',';
    }
    const std::uint8_t st = g.status[k];
    if (st < 5) {
      std::memcpy(p, kStatus[st], kLen[st]);
      p += kLen[st];
    } else {
      std::memcpy(p, "unknown\n", 8);
      p += 8;
    }
  }
  return p;
}

constexpr std::size_t kCsvBlock = 4096;  // rows formatted by one thread at a time

}  // namespace

std::vector<std::string> grid_csv_blocks(const GridData& g) {
  g.check();
  const CsvLayout L = csv_layout(g);
  const std::size_t n = g.size(), nb = (n + kCsvBlock - 1) / kCsvBlock;
  std::vector<std::string> blocks(nb + 1);
  blocks[0] = L.head;
#pragma omp parallel for schedule(dynamic, 4)
  for (long b = 0; b < static_cast<long>(nb); ++b) {
    const std::size_t k0 = static_cast<std::size_t>(b) * kCsvBlock, k1 = std::min(n, k0 + kCsvBlock);
    std::string& s = blocks[static_cast<std::size_t>(b) + 1];
    s.resize((k1 - k0) * L.row_bytes);
    s.resize(static_cast<std::size_t>(csv_rows(g, L, k0, k1, s.data()) - s.data()));
  }
  return blocks;
}

void write_grid_csv(const std::filesystem::path& path, const GridData& g) {
  g.check();
  const CsvLayout L = csv_layout(g);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw InvalidInput(fmt::format("cannot write {}: check the folder exists and is writable", path.string()));
  bool ok = std::fwrite(L.head.data(), 1, L.head.size(), f) == L.head.size();
  // batches of blocks formatted in parallel into buffers reused for the whole file (no fresh
  // memory per block), then written in order
  const std::size_t n = g.size(), nb = (n + kCsvBlock - 1) / kCsvBlock;
  const std::size_t slots = std::min<std::size_t>(nb, 8);
  const std::size_t cap = kCsvBlock * L.row_bytes;
  std::unique_ptr<char[]> buf(new char[slots * cap]);
  std::vector<std::size_t> len(slots);
  for (std::size_t b0 = 0; b0 < nb && ok; b0 += slots) {
    const std::size_t nbatch = std::min(slots, nb - b0);
#pragma omp parallel for schedule(dynamic, 1)
    for (long s = 0; s < static_cast<long>(nbatch); ++s) {
      const std::size_t k0 = (b0 + static_cast<std::size_t>(s)) * kCsvBlock, k1 = std::min(n, k0 + kCsvBlock);
      char* start = buf.get() + static_cast<std::size_t>(s) * cap;
      len[static_cast<std::size_t>(s)] = static_cast<std::size_t>(csv_rows(g, L, k0, k1, start) - start);
    }
    for (std::size_t s = 0; s < nbatch && ok; ++s) ok = std::fwrite(buf.get() + s * cap, 1, len[s], f) == len[s];
  }
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) throw InvalidInput(fmt::format("cannot write {} (disk full?)", path.string()));
}

namespace {

std::vector<std::size_t> shape_of(const GridData& g) {
  std::vector<std::size_t> s;
  for (const auto& a : g.axes) s.push_back(a.values.size());
  return s;
}


}  // namespace

void write_grid_npy(const std::filesystem::path& dir, const GridData& g, const std::string& status_name,
                    const std::string& suffix) {
  g.check();
  const auto shape = shape_of(g);
  for (const auto& a : g.axes) write_npy(dir / (a.name + ".npy"), a.values.data(), a.values.size(), {a.values.size()});
  for (const auto& f : g.fields) write_npy(dir / (f.name + suffix + ".npy"), f.values.data(), f.values.size(), shape);
  write_npy(dir / (status_name + suffix + ".npy"), g.status.data(), g.status.size(), shape);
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
