#pragma once
// A fresh scratch folder for a test that writes files (FE decks, meshes, solver output):
// <tmp>/pkm_test_<area>_<pid>/<name>, emptied first, so parallel test programs never share one.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace pkm::test {

inline std::filesystem::path work_dir(const std::string& area, const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("pkm_test_" + area + "_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(p);
  return p;
}

}  // namespace pkm::test
