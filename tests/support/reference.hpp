#pragma once
// Loads the published reference numbers copied into tests/data/.
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace pkm::test {

inline nlohmann::json load_reference(const std::string& name) {
  std::ifstream f(std::string(PKM_TEST_DATA_DIR) + "/" + name);
  if (!f) throw std::runtime_error("missing test data file " + name);
  return nlohmann::json::parse(f);
}

template <typename M>
M matrix_from_json(const nlohmann::json& j) {
  M m;
  for (int i = 0; i < m.rows(); ++i)
    for (int k = 0; k < m.cols(); ++k) m(i, k) = m.cols() == 1 ? j.at(i).get<double>() : j.at(i).at(k).get<double>();
  return m;
}

}  // namespace pkm::test
