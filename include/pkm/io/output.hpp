#pragma once
/// \file Writing results without ever leaving a half-written file behind.
/// io layer: outputs (result writers, above what they report; README layer table)
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace pkm::io {

/// Writes `content` to `path` through a temporary file in the same folder and a rename, so
/// the file either appears complete or not at all. Creates parent folders. Throws InvalidInput
/// if the folder cannot be written.
void atomic_write(const std::filesystem::path& path, const std::string& content);

/// A file written piece by piece (bounded memory) through a temporary file in the same folder,
/// renamed onto `path` only by commit(): the file appears complete or not at all. Destroyed
/// without commit() (an error, an exception, an interruption), the temporary file is removed.
/// A process killed outright (SIGKILL) leaves its hidden temporary `.<name>.pkm-tmp-<pid>-<n>`;
/// the next AtomicFile or StagedDir for the same name removes it (remove_stale_temporaries).
class AtomicFile {
 public:
  /// Creates parent folders and opens the temporary file. Throws InvalidInput if it cannot.
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends `text`. Throws InvalidInput if the write fails (disk full).
  void write(std::string_view text);
  /// Overwrites bytes at `offset` (inside what is written) and goes back to the end: a header
  /// whose counts are known only at the end (a .npy shape). Throws InvalidInput on failure.
  void rewrite(std::size_t offset, std::string_view text);
  /// Closes the stream and leaves the temporary file to a library that writes it by name (HDF5);
  /// commit() still renames it, the destructor still removes it. Returns its path.
  const std::filesystem::path& hand_over();
  /// Flushes, closes and renames the temporary file onto the path. Throws InvalidInput on failure.
  void commit();

 private:
  std::filesystem::path path_, tmp_;
  std::FILE* f_ = nullptr;
  bool handed_over_ = false;
};

/// Removes the hidden temporaries `.<name>.pkm-tmp-<pid>-<n>` (files or folders) beside `path`
/// left by pkm processes that no longer run (SIGKILL, power loss) and last modified more than
/// `min_age_s` seconds ago. Temporaries of running processes are kept. Returns how many it removed.
int remove_stale_temporaries(const std::filesystem::path& path, double min_age_s = 60.0);

/// A set of output files written into a hidden staging folder beside `final_dir` and moved into
/// `final_dir` only by commit(). If the object is destroyed without commit() (an error, an
/// exception), the staging folder and everything in it are removed, and `final_dir` is left
/// as it was. An interrupted run (pkm::Interrupted) unwinds through the destructor likewise; a
/// killed one (SIGKILL) leaves the hidden staging folder but `final_dir` untouched, and the next
/// StagedDir for the same `final_dir` removes such stale folders (remove_stale_temporaries).
class StagedDir {
 public:
  explicit StagedDir(std::filesystem::path final_dir);
  ~StagedDir();
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;

  /// Path inside the staging folder for output `name` (may contain sub-folders).
  std::filesystem::path path(const std::string& name);
  /// The staging folder itself (files written into it are moved by commit()).
  const std::filesystem::path& folder() const { return staging_; }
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
