#include "pkm/io/output.hpp"

#include <fmt/format.h>
#include <fstream>
#include <unistd.h>

#include "pkm/core/error.hpp"

namespace fs = std::filesystem;

namespace pkm::io {

namespace {
std::string unique_suffix() {
  static int counter = 0;
  return fmt::format(".pkm-tmp-{}-{}", ::getpid(), counter++);
}
void write_file(const fs::path& p, const std::string& content) {
  std::ofstream f(p, std::ios::binary);
  if (!f) throw InvalidInput(fmt::format("cannot write {}: check the folder exists and is writable", p.string()));
  f << content;
  f.close();
  if (!f) throw InvalidInput(fmt::format("writing {} failed (disk full?)", p.string()));
}
}  // namespace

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

StagedDir::StagedDir(fs::path final_dir) : final_(std::move(final_dir)) {
  if (final_.empty()) throw InvalidInput("the output folder name is empty");
  fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw InvalidInput(fmt::format("cannot create the folder {}: {}", parent.string(), ec.message()));
  if (fs::exists(final_) && !fs::is_directory(final_))
    throw InvalidInput(fmt::format("--out {} exists and is not a folder", final_.string()));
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
