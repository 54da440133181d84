#pragma once
// Each subcommand registers itself on the CLI11 app and runs from its callback.
#include <CLI/CLI.hpp>

namespace drumdem::cli {
// For every flag that names a file or folder: CLI11 takes "" as given, and "" names none (a
// `--resume ""` would otherwise run afresh, a `run ""` the built-in scene).
inline CLI::Validator a_path(const std::string& allowed = "a path") {
  return CLI::Validator(
      [allowed](std::string& s) {
        return s.empty() ? "\"\" names no file or folder (an unset shell variable?); allowed: " + allowed
                         : std::string();
      },
      "PATH", "a_path");
}

void add_collide(CLI::App& app);
void add_integrators(CLI::App& app);
void add_run(CLI::App& app);
void add_workprecision(CLI::App& app);
void add_stress(CLI::App& app);
void add_bench(CLI::App& app);
void add_sweep(CLI::App& app);
void add_verify(CLI::App& app);
void add_advise(CLI::App& app);
void add_restate(CLI::App& app);
}  // namespace drumdem::cli
