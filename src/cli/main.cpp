// drumdem: the command line. Exit status: 0 success, 2 bad input (nothing written),
// 3 numerical breakdown during a run, 4 an output file could not be written (earlier output intact;
// docs/reliability.md), 128 + signal (130 SIGINT, 143 SIGTERM, 129 SIGHUP) for a run stopped by that
// signal after writing its checkpoint (docs/checkpoint.md), 1 anything else.
#include <CLI/CLI.hpp>
#include <omp.h>

#include <filesystem>
#include <iostream>

#include "src/build_info.hpp"
#include "src/cli/commands.hpp"
#include "src/drum/drum_run.hpp"
#include "src/error.hpp"
#include "src/output/atomic_output.hpp"

int main(int argc, char** argv) {
  // Threads: --threads N, else OMP_NUM_THREADS, else OpenMP's default (every core). Steps of at
  // least 4,096 candidate pairs are shared among them (docs/performance.md "Two threads").
  drumdem::output::remove_temporaries_on_fatal_signals();
  CLI::App app{"drumdem: DEM of binary disc mixtures in a rotating drum, and its verification"};
  app.set_version_flag("--version", drumdem::build_description(),
                       "print the build (version, commit, compiler, flags) and exit");
  app.require_subcommand(1);
  drumdem::cli::add_collide(app);
  drumdem::cli::add_integrators(app);
  drumdem::cli::add_run(app);
  drumdem::cli::add_workprecision(app);
  drumdem::cli::add_stress(app);
  drumdem::cli::add_bench(app);
  drumdem::cli::add_sweep(app);
  drumdem::cli::add_verify(app);
  drumdem::cli::add_advise(app);
  drumdem::cli::add_restate(app);
  // An unknown first word: CLI11 2.1 would say only "A subcommand is required".
  std::string allowed;
  bool known = false;
  for (CLI::App* s : app.get_subcommands({})) {
    allowed += (allowed.empty() ? "" : ", ") + s->get_name();
    known = known || (argc > 1 && s->check_name(argv[1]));
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::cerr << "drumdem: error: unknown subcommand '" << argv[1] << "'; allowed: " << allowed
              << " (drumdem --help lists them)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const drumdem::drum::RunInterrupted& e) {
    std::cerr << "drumdem: " << e.what() << "\n";
    return e.exit_status();
  } catch (const drumdem::InputError& e) {
    std::cerr << "drumdem: error: " << e.what() << "\n";
    return 2;
  } catch (const drumdem::InstabilityError& e) {
    std::cerr << "drumdem: unstable run: " << e.what() << "\n";
    return 3;
  } catch (const drumdem::OutputError& e) {
    std::cerr << "drumdem: output error: " << e.what() << "\n";
    return 4;
  } catch (const std::filesystem::filesystem_error& e) {  // creating the output folder, mostly
    // what(): "filesystem error: cannot create directories: Not a directory [PATH]"
    const std::string what = e.what(), prefix = "filesystem error: ";
    std::cerr << "drumdem: output error: " << (what.starts_with(prefix) ? what.substr(prefix.size()) : what) << "\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "drumdem: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
