#pragma once
// A drum run, as the study does it: mixed fill created at rest, settled under gravity, then the
// drum spun up to its rotation rate and run for the requested rotations, sampled every rotation
// (and at a finer interval if asked), with snapshots, a time-series plot, summary.json and
// periodic checkpoints in the output folder.
#include <functional>
#include <optional>
#include <string>

#include "src/drum/scene.hpp"

namespace drumdem::drum {

struct RunOptions {
  std::string out_dir = "drumdem-out";
  bool progress = true;        // progress bar on stderr
  std::string resume_dir;      // non-empty: continue the run whose checkpoint is in this folder
  // Stop after this many steps of the rotating phase (tests of restart); 0 = run to the end.
  std::uint64_t stop_after_steps = 0;
};

struct RunResult {
  std::size_t discs = 0;
  double dt_s = 0, settled_fill_height_m = 0, chi_baseline = 0;
  std::uint64_t steps = 0;
  double wall_seconds = 0;
  bool finished = false;       // reached the requested rotations
};

RunResult run_drum(const Scene& scene, const RunOptions& options);

}  // namespace drumdem::drum
