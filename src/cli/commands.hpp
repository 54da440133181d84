#pragma once
// Each subcommand registers itself on the CLI11 app and runs from its callback.
#include <CLI/CLI.hpp>

namespace drumdem::cli {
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
