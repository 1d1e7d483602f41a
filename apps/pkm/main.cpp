// pkm: design analysis of parallel and hybrid kinematic machine tools. One CLI, one library;
// each subcommand lives in its own cmd_<name>.cpp and registers itself.
#include <fmt/format.h>

#include <csignal>
#include <cstdio>
#include <filesystem>

#include "command.hpp"
#include "pkm/core/error.hpp"
#include "pkm/core/interrupt.hpp"
#include "pkm/io/text.hpp"

namespace pkm::cli {

std::vector<Setup>& registry() {
  static std::vector<Setup> r;
  return r;
}
Command::Command(Setup setup) { registry().push_back(std::move(setup)); }

std::vector<Study>& studies() {
  static std::vector<Study> s;
  return s;
}
StudyRegistrar::StudyRegistrar(Study s) { studies().push_back(std::move(s)); }

}  // namespace pkm::cli

int main(int argc, char** argv) {
  CLI::App app{
      "pkm: design analysis of parallel and hybrid kinematic machine tools.\n"
      "Units: mm, deg, N, N*mm unless a flag says otherwise. Exit codes: 0 ok, 2 invalid input,\n"
      "3 pose unreachable, singular or outside a joint limit (or a solver failure), 4 fe-check disagrees beyond\n"
      "--tolerance, 130 interrupted (SIGINT; no output written)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "pkm " PKM_VERSION);
  for (auto& setup : pkm::cli::registry()) setup(app);
  // every name and path pkm takes is UTF-8 text (it ends up in messages and JSON)
  for (int i = 1; i < argc; ++i)
    if (!pkm::io::is_utf8(argv[i])) {
      fmt::print(stderr, "pkm: error: argument {} ('{}') is not UTF-8 text; pkm takes names and paths in UTF-8\n", i,
                 pkm::io::printable(argv[i]));
      return 2;
    }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // (CLI11's own words, with the prefix every other error of pkm has)
    fmt::print(stderr, "pkm: error: {}\nRun with --help for more information.\n", e.what());
    return 2;
  } catch (const pkm::InvalidInput& e) {
    fmt::print(stderr, "pkm: error: {}\n", e.what());
    return 2;
  } catch (const pkm::PoseError& e) {
    fmt::print(stderr, "pkm: error ({}): {}\n", pkm::to_string(e.status()), e.what());
    return 3;
  } catch (const pkm::ToolError& e) {
    fmt::print(stderr, "pkm: error: {}\n", e.what());
    return e.exit_code();
  } catch (const pkm::Interrupted&) {
    const int sig = pkm::interrupt_signal() ? pkm::interrupt_signal() : SIGINT;
    fmt::print(stderr, "pkm: interrupted ({}); no output written\n", sig == SIGTERM ? "SIGTERM" : "SIGINT");
    return 128 + sig;
  } catch (const std::filesystem::filesystem_error& e) {
    // a path the user gave that the system refuses (a symlink loop, a name too long, no
    // permission): invalid input, named with the system's reason
    fmt::print(stderr, "pkm: error: cannot use the path '{}': {}\n", pkm::io::printable(e.path1().string()),
               e.code().message());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "pkm: internal error: {}\n", e.what());
    return 1;
  }
  return 0;
}
