// io layer: outputs (result writers, above what they report; README layer table)
#include "pkm/io/output.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstring>
#include <fstream>
#include <limits>

#include "pkm/core/error.hpp"

namespace fs = std::filesystem;

namespace pkm::io {

namespace {
constexpr const char* kTmpTag = ".pkm-tmp-";

std::string unique_suffix() {
  static int counter = 0;
  return fmt::format("{}{}-{}", kTmpTag, ::getpid(), counter++);
}
void write_file(const fs::path& p, const std::string& content) {
  std::ofstream f(p, std::ios::binary);
  if (!f) throw InvalidInput(fmt::format("cannot write {}: check the folder exists and is writable", p.string()));
  f << content;
  f.close();
  if (!f) throw InvalidInput(fmt::format("writing {} failed (disk full?)", p.string()));
}

/// True if process `pid` exists (kill(pid, 0) succeeds or is refused for permission).
bool process_alive(long pid) {
  if (pid <= 0 || pid > static_cast<long>(std::numeric_limits<pid_t>::max())) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}
}  // namespace

int remove_stale_temporaries(const fs::path& path, double min_age_s) {
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const std::string prefix = "." + path.filename().string() + kTmpTag;
  std::error_code ec;
  fs::directory_iterator it(parent, ec), end;
  if (ec) return 0;
  std::vector<fs::path> stale;
  const auto now = fs::file_time_type::clock::now();
  for (; it != end; it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    // <pid>-<n> after the prefix
    long pid = 0;
    const char* b = name.c_str() + prefix.size();
    const auto [p, err] = std::from_chars(b, name.c_str() + name.size(), pid);
    if (err != std::errc() || *p != '-') continue;
    if (pid == static_cast<long>(::getpid()) || process_alive(pid)) continue;
    const auto t = fs::last_write_time(it->path(), ec);
    if (ec) continue;
    if (std::chrono::duration<double>(now - t).count() < min_age_s) continue;
    stale.push_back(it->path());
  }
  int n = 0;
  for (const auto& p : stale)
    if (fs::remove_all(p, ec) > 0 && !ec) ++n;
  return n;
}

void atomic_write(const fs::path& path, const std::string& content) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + unique_suffix());
  try {
    write_file(tmp, content);
    fs::rename(tmp, path);
  } catch (const fs::filesystem_error& e) {
    fs::remove(tmp, ec);
    throw InvalidInput(fmt::format("cannot write {}: {}", path.string(), e.code().message()));
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
}

AtomicFile::AtomicFile(fs::path path) : path_(std::move(path)) {
  if (path_.empty() || !path_.has_filename()) throw InvalidInput(fmt::format("the output file name '{}' is empty", path_.string()));
  std::error_code ec;
  if (path_.has_parent_path()) fs::create_directories(path_.parent_path(), ec);
  remove_stale_temporaries(path_);
  tmp_ = path_.parent_path() / ("." + path_.filename().string() + unique_suffix());
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) throw InvalidInput(fmt::format("cannot write {}: {}", path_.string(), std::strerror(errno)));
}

AtomicFile::~AtomicFile() {
  if (f_) std::fclose(f_);
  std::error_code ec;
  if (!tmp_.empty()) fs::remove(tmp_, ec);
}

void AtomicFile::write(std::string_view text) {
  if (!f_) throw InvalidInput(fmt::format("writing {}: the file is already closed", path_.string()));
  if (std::fwrite(text.data(), 1, text.size(), f_) != text.size())
    throw InvalidInput(fmt::format("writing {} failed (disk full?): {}", path_.string(), std::strerror(errno)));
}

void AtomicFile::rewrite(std::size_t offset, std::string_view text) {
  if (!f_) throw InvalidInput(fmt::format("writing {}: the file is already closed", path_.string()));
  if (std::fseek(f_, static_cast<long>(offset), SEEK_SET) != 0 ||
      std::fwrite(text.data(), 1, text.size(), f_) != text.size() || std::fseek(f_, 0, SEEK_END) != 0)
    throw InvalidInput(fmt::format("writing {} failed: {}", path_.string(), std::strerror(errno)));
}

const fs::path& AtomicFile::hand_over() {
  if (f_) std::fclose(f_);
  f_ = nullptr;
  handed_over_ = true;
  return tmp_;
}

void AtomicFile::commit() {
  if (!f_ && !handed_over_) throw InvalidInput(fmt::format("writing {}: the file is already closed", path_.string()));
  const bool ok = !f_ || std::fflush(f_) == 0;
  const bool closed = !f_ || std::fclose(f_) == 0;
  f_ = nullptr;
  handed_over_ = false;
  if (!ok || !closed) throw InvalidInput(fmt::format("writing {} failed (disk full?)", path_.string()));
  std::error_code ec;
  fs::rename(tmp_, path_, ec);
  if (ec) throw InvalidInput(fmt::format("cannot write {}: {}", path_.string(), ec.message()));
  tmp_.clear();
}

StagedDir::StagedDir(fs::path final_dir) : final_(std::move(final_dir)) {
  if (final_.empty()) throw InvalidInput("the output folder name is empty");
  fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw InvalidInput(fmt::format("cannot create the folder {}: {}", parent.string(), ec.message()));
  if (fs::exists(final_) && !fs::is_directory(final_))
    throw InvalidInput(fmt::format("--out {} exists and is not a folder", final_.string()));
  remove_stale_temporaries(final_);
  staging_ = parent / ("." + final_.filename().string() + unique_suffix());
  fs::create_directories(staging_, ec);
  if (ec) throw InvalidInput(fmt::format("cannot create a staging folder in {}: {}", parent.string(), ec.message()));
}

StagedDir::~StagedDir() {
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
}

fs::path StagedDir::path(const std::string& name) {
  fs::path p = staging_ / name;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  return p;
}

void StagedDir::write(const std::string& name, const std::string& content) { write_file(path(name), content); }

std::vector<fs::path> StagedDir::commit() {
  std::vector<fs::path> out;
  std::error_code ec;
  fs::create_directories(final_, ec);
  if (ec) throw InvalidInput(fmt::format("cannot create {}: {}", final_.string(), ec.message()));
  std::vector<fs::path> staged;
  for (const auto& e : fs::recursive_directory_iterator(staging_))
    if (e.is_regular_file()) staged.push_back(e.path());
  for (const auto& src : staged) {
    const fs::path rel = fs::relative(src, staging_);
    const fs::path dst = final_ / rel;
    fs::create_directories(dst.parent_path(), ec);
    fs::rename(src, dst, ec);
    if (ec) {  // another filesystem: copy then remove
      fs::copy_file(src, dst, fs::copy_options::overwrite_existing, ec);
      if (ec) throw InvalidInput(fmt::format("cannot move {} into {}: {}", rel.string(), final_.string(), ec.message()));
    }
    out.push_back(dst);
  }
  committed_ = true;
  fs::remove_all(staging_, ec);
  staging_.clear();
  return out;
}

}  // namespace pkm::io
