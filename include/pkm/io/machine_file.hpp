#pragma once
/// \file Machine files (YAML): what kind a file is. The loaders live with what they load:
/// format 1 in io/machine_format1.hpp, the dedicated files with their machines
/// (machines/<name>/file.hpp); machines/registry.hpp dispatches `--machine`.
/// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include <string>

namespace pkm::io {

/// The `machine:` key of a dedicated machine file. Throws InvalidInput if unreadable.
std::string machine_type(const std::string& path);

}  // namespace pkm::io
