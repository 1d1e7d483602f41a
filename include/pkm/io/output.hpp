#pragma once
/// \file Writing results without ever leaving a half-written file behind.
#include <filesystem>
#include <string>
#include <vector>

namespace pkm::io {

/// Writes `content` to `path` through a temporary file in the same folder and a rename, so
/// the file either appears complete or not at all. Creates parent folders. Throws InvalidInput
/// if the folder cannot be written.
void atomic_write(const std::filesystem::path& path, const std::string& content);

/// A set of output files written into a hidden staging folder beside `final_dir` and moved into
/// `final_dir` only by commit(). If the object is destroyed without commit() (an error, an
/// exception), the staging folder and everything in it are removed, and `final_dir` is left
/// as it was.
class StagedDir {
 public:
  explicit StagedDir(std::filesystem::path final_dir);
  ~StagedDir();
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;

  /// Path inside the staging folder for output `name` (may contain sub-folders).
  std::filesystem::path path(const std::string& name);
  /// Writes a text file into the staging folder.
  void write(const std::string& name, const std::string& content);
  /// Moves every staged file into final_dir (created if needed), replacing files of the
  /// same name. Returns the final paths.
  std::vector<std::filesystem::path> commit();
  const std::filesystem::path& final_dir() const { return final_; }

 private:
  std::filesystem::path final_, staging_;
  bool committed_ = false;
};

}  // namespace pkm::io
