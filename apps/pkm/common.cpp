#include "common.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <unistd.h>

#include "pkm/core/error.hpp"

namespace pkm::cli {

namespace {
double to_number(const std::string& flag, const std::string& item) {
  std::string s = item;
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.erase(s.begin());
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  if (s.empty()) throw InvalidInput(fmt::format("{}: empty value in '{}'", flag, item));
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) throw InvalidInput(fmt::format("{}: '{}' is not a number", flag, s));
  if (!std::isfinite(v)) throw InvalidInput(fmt::format("{}: '{}' is not a finite number", flag, s));
  return v;
}
std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}
}  // namespace

std::vector<double> parse_list(const std::string& flag, const std::string& text, std::size_t n) {
  std::vector<double> v;
  for (const auto& item : split(text, ',')) v.push_back(to_number(flag, item));
  if (n > 0 && v.size() != n)
    throw InvalidInput(fmt::format("{}: expected {} comma-separated numbers, got {} in '{}'", flag, n, v.size(), text));
  return v;
}

Vec6 parse_wrench(const std::string& flag, const std::string& text) {
  const auto v = parse_list(flag, text, 6);
  Vec6 w;
  for (int i = 0; i < 6; ++i) w(i) = v[static_cast<std::size_t>(i)];
  if (w.cwiseAbs().maxCoeff() == 0)
    throw InvalidInput(fmt::format("{}: the wrench is zero; give Fx,Fy,Fz (N),Mx,My,Mz (N*mm)", flag));
  // the deformation (C W) and the VSI (1 / W^T C W) must be representable: a wrench of 1e-300 or
  // 1e308 would make them vanish or overflow in floating point (docs/machine-format.md, "Limits
  // on inputs")
  static const char* names[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  for (int i = 0; i < 6; ++i)
    if (w(i) != 0 && !(std::abs(w(i)) >= kMinWrench && std::abs(w(i)) <= kMaxWrench))
      throw InvalidInput(fmt::format("{}: {} = {:g} {} is outside the magnitudes pkm computes with, {:g} to {:g} (a "
                                     "deformation or VSI from it would vanish or overflow); rescale the wrench",
                                     flag, names[i], w(i), i < 3 ? "N" : "N*mm", kMinWrench, kMaxWrench));
  return w;
}

std::vector<double> parse_range(const std::string& flag, const std::string& text) {
  const auto parts = split(text, ':');
  if (parts.size() != 3) throw InvalidInput(fmt::format("{}: expected FROM:TO:N, got '{}'", flag, text));
  const double a = to_number(flag, parts[0]), b = to_number(flag, parts[1]);
  const double nd = to_number(flag, parts[2]);
  if (nd < 1 || nd != std::floor(nd) || nd > 1e5)
    throw InvalidInput(fmt::format("{}: N must be a whole number from 1 to 100000, got '{}'", flag, parts[2]));
  const auto n = static_cast<std::size_t>(nd);
  if (n == 1 && a != b) throw InvalidInput(fmt::format("{}: N = 1 needs FROM == TO, got '{}'", flag, text));
  if (n > 1 && !(b > a)) throw InvalidInput(fmt::format("{}: TO must be greater than FROM, got '{}'", flag, text));
  // TO - FROM must be a finite double too (-1e308:1e308:3 would give inf and NaN values)
  if (!std::isfinite(b - a))
    throw InvalidInput(fmt::format("{}: the span TO - FROM is too large for a double, got '{}'", flag, text));
  std::vector<double> v(n);
  // (b - a) * (i / (n - 1)), not (b - a) * i / (n - 1): the product overflows for spans near 1e308
  for (std::size_t i = 0; i < n; ++i) v[i] = n == 1 ? a : a + (b - a) * (static_cast<double>(i) / static_cast<double>(n - 1));
  return v;
}

double require_finite(const std::string& flag, double v) {
  if (!std::isfinite(v)) throw InvalidInput(fmt::format("{}: value must be a finite number", flag));
  return v;
}

bool stderr_is_tty() { return ::isatty(STDERR_FILENO) == 1; }

void require_folder_name(const std::string& out) {
  std::string ext = std::filesystem::path(out).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* e : {".csv", ".npy", ".h5", ".hdf5", ".png", ".json"})
    if (ext == e)
      throw InvalidInput(fmt::format("--out {}: give a folder (the command writes several files into it), not a "
                                     "{} file name",
                                     out, ext));
}

namespace {
bool glob_match(const char* p, const char* s) {
  if (*p == 0) return *s == 0;
  if (*p == '*') return glob_match(p + 1, s) || (*s != 0 && glob_match(p, s + 1));
  return *s == *p && glob_match(p + 1, s + 1);
}
}  // namespace

void remove_stale_outputs(const std::filesystem::path& final_dir, const std::filesystem::path& staged,
                          const std::vector<std::string>& patterns) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(final_dir, ec)) return;
  std::vector<std::string> removed;
  for (const auto& e : fs::directory_iterator(final_dir, ec)) {
    if (!e.is_regular_file(ec)) continue;
    const std::string name = e.path().filename().string();
    if (fs::exists(staged / name, ec)) continue;  // written again: replaced by the commit
    bool ours = false;
    for (const auto& p : patterns) ours = ours || glob_match(p.c_str(), name.c_str());
    if (ours && fs::remove(e.path(), ec)) removed.push_back(name);
  }
  if (removed.empty()) return;
  std::sort(removed.begin(), removed.end());
  std::string list;
  for (std::size_t k = 0; k < removed.size() && k < 6; ++k) list += (k ? ", " : "") + removed[k];
  if (removed.size() > 6) list += fmt::format(" and {} more", removed.size() - 6);
  fmt::print(stderr, "pkm: note: removed {} file{} of an earlier run from {} (not written by this one): {}\n",
             removed.size(), removed.size() == 1 ? "" : "s", final_dir.string(), list);
}

void print_matrix(const char* title, const Mat6& M) {
  fmt::print("{}\n", title);
  for (int i = 0; i < 6; ++i) {
    fmt::print("  ");
    for (int j = 0; j < 6; ++j) fmt::print("{:>13}", fmt_num(M(i, j)));
    fmt::print("\n");
  }
}

std::string fmt_num(double v) {
  if (v == 0) return "0";
  const double a = std::abs(v);
  if (a >= 1e-3 && a < 1e5) return fmt::format("{:.5g}", v);
  return fmt::format("{:.4e}", v);
}

}  // namespace pkm::cli
