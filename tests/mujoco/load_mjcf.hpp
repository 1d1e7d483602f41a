#pragma once
// Compiles MJCF text with MuJoCo (through a temporary file: MuJoCo 2.2 reads models from files),
// with dense constraint Jacobians. Throws std::runtime_error with MuJoCo's message and the text.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace pkm::test {

inline mjModel* load_mjcf(const std::string& xml) {
  static std::atomic<int> counter{0};
  const auto path = std::filesystem::path(::testing::TempDir()) /
                    ("pkm_mjcf_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".xml");
  {
    std::ofstream f(path);
    f << xml;
  }
  char err[2000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  std::filesystem::remove(path);
  if (!m) throw std::runtime_error(std::string("mj_loadXML failed: ") + err + "\n" + xml);
  m->opt.jacobian = mjJAC_DENSE;  // efc_J dense nefc x nv
  return m;
}

}  // namespace pkm::test
