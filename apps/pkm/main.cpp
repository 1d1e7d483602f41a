// pkm: design analysis of parallel and hybrid kinematic machine tools. One CLI, one library;
// each subcommand lives in its own cmd_<name>.cpp and registers itself.
#include <fmt/format.h>

#include <csignal>
#include <cstdio>

#include "command.hpp"
#include "pkm/core/error.hpp"
#include "pkm/core/interrupt.hpp"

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
      "3 pose unreachable or singular (or a solver failure), 4 fe-check: the FE and analytic models\n"
      "disagree beyond --tolerance, 130 interrupted (SIGINT; no output written)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "pkm 0.1.0");
  for (auto& setup : pkm::cli::registry()) setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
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
  } catch (const std::exception& e) {
    fmt::print(stderr, "pkm: internal error: {}\n", e.what());
    return 1;
  }
  return 0;
}
