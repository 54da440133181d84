#pragma once
// `drumdem sweep`: what each of its modes does (docs/sweep.md). Every mode reads and checks the
// whole plan first, loading every point's scene in-process (src/drum/scene_io.hpp), so a bad key
// or value anywhere is an InputError (exit 2) before any point runs.
#include <cstddef>
#include <optional>
#include <string>

namespace drumdem::sweep {

// What --workers allows (checked by run_sweep, and by the CLI for a given 0, which here means the default).
inline constexpr const char* kWorkersAllowed = "allowed: an integer >= 1 (or leave it out: cores / threads per point)";

struct SweepOptions {
  std::string plan_path;
  std::string out_dir;               // "" = sweep-<plan file stem> in the current folder
  int workers = 0;                   // points at once in the local pool; 0 = cores / threads_per_point
  int threads_per_point = 1;         // `drumdem run --threads` of each point
  bool mpi = false;                  // one pool per MPI rank, points handed out by rank 0
  std::optional<std::size_t> point;  // run this point alone (a SLURM array task)
  std::string sbatch_path;           // write a SLURM job-array script here and stop
  bool list = false;                 // print the points and stop
  bool report = false;               // write OUT/sweep.json and the figure and stop
  bool status = false;               // print where every point stands and stop (changes nothing)
};

// Runs the mode the options select. Throws InputError (bad plan or flags, exit 2),
// drum::RunInterrupted (SIGINT/SIGTERM/SIGHUP: the running points checkpointed, exit 130/143/129) and
// std::runtime_error when a point failed (exit 1; its sweep-point.json and run.log say why).
void run_sweep(const SweepOptions& options);

}  // namespace drumdem::sweep
