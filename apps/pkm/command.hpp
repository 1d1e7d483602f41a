#pragma once
// Subcommand registry of the pkm CLI: each cmd_<name>.cpp registers itself with a static
// Command object, so adding a subcommand touches no other file.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace pkm::cli {

using Setup = std::function<void(CLI::App& app)>;

/// Registers `setup`, called once with the top-level app to add a subcommand.
struct Command {
  explicit Command(Setup setup);
};

std::vector<Setup>& registry();

/// A study reproduced by `pkm reproduce NAME --out DIR`.
struct Study {
  std::string name;         ///< e.g. "seed000"
  std::string description;  ///< one line
  /// Runs the study into `out_dir`. `options` are the reproduce flags (e.g. "solid").
  std::function<void(const std::string& out_dir, const std::vector<std::string>& options)> run;
};
struct StudyRegistrar {
  explicit StudyRegistrar(Study s);
};
std::vector<Study>& studies();

}  // namespace pkm::cli
