// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include "pkm/io/machine_file.hpp"

#include "yaml_reader.hpp"

namespace pkm::io {

std::string machine_type(const std::string& path) {
  detail::YamlReader r(path);
  const std::string t = r.text(r.root(), "", "machine");
  r.finish();
  return t;
}

}  // namespace pkm::io
