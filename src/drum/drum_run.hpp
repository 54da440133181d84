#pragma once
// A drum run, as the study does it: mixed fill created at rest, settled under gravity, then the
// drum spun up to its rotation rate and run for the requested rotations, sampled every rotation
// (and at a finer interval if asked), with snapshots, a time-series plot, summary.json and
// periodic checkpoints in the output folder.
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "src/drum/scene.hpp"

namespace drumdem::drum {

// Checkpoints (docs/checkpoint.md): OUT/checkpoint.bin is written at the start of the rotation,
// every output.checkpoint_every_rotations (0 = only these other occasions), at the end, when
// stop_after_steps stops the run, and on SIGINT/SIGTERM/SIGHUP. Such a signal during the run
// (settling included) writes the checkpoint, leaves timeseries.csv complete to that moment and
// throws RunInterrupted; the drumdem executable then exits with status 128 + signal (130 SIGINT,
// 143 SIGTERM, 129 SIGHUP).
struct RunOptions {
  std::string out_dir = "drumdem-out";
  // Messages on stderr. quiet: errors, warnings and the final one-line result only. Otherwise the
  // resolved scene, the phases, and progress: the live bar when stderr is a terminal and progress
  // is true, else one line per output.sample_every_rotations.
  bool quiet = false;
  bool progress = true;
  // Non-empty: continue the run whose checkpoint.bin is in this folder. The scene passed to
  // run_drum must equal the checkpoint's (else InputError naming the first differing key); with
  // the same thread count the continued run is bit-identical to one that never stopped.
  std::string resume_dir;
  // A fresh run (or a resume into another --out folder) refuses an out_dir that already holds a
  // run's results (src/drum/output_folder.hpp) unless overwrite, which deletes them first.
  bool overwrite = false;
  // Stop after this many steps of the rotating phase of this invocation, writing a checkpoint
  // (tests of restart); 0 = run to the end.
  std::uint64_t stop_after_steps = 0;
  // The gate's results (JSON text of verification::to_json) for summary.json, "verified": true;
  // empty: the gate was not run (--no-verify, or a run from code), "verified": false.
  std::string verification_json;
};

// A run stopped by SIGINT, SIGTERM or SIGHUP after writing its checkpoint.
class RunInterrupted : public std::runtime_error {
 public:
  RunInterrupted(int signal_number, const std::string& message) : std::runtime_error(message), signal_(signal_number) {}
  int signal_number() const { return signal_; }
  int exit_status() const { return 128 + signal_; }  // the shell's convention: 130 SIGINT, 143 SIGTERM, 129 SIGHUP

 private:
  int signal_;
};

struct RunResult {
  std::size_t discs = 0;
  double dt_s = 0, settled_fill_height_m = 0, chi_baseline = 0;
  std::uint64_t steps = 0;
  double wall_seconds = 0;
  bool finished = false;        // reached the requested rotations
  bool resumed_exactly = true;  // a resumed run whose integrator restored its state exactly
};

RunResult run_drum(const Scene& scene, const RunOptions& options);

}  // namespace drumdem::drum
