#pragma once
// The steps of a drum run (drum_run.cpp calls them in this order; docs/checkpoint.md says where
// each can be interrupted and resumed):
//   1. settle         the fill falls and comes to rest with the drum at rest;
//   2. start_rotation the mixed-fill sample, the spin-up begins, a restart point is written;
//   3. rotate         steps, samples, snapshots and checkpoints until output.rotations;
//   4. summarise      final.png, the time-series plot, summary.json and the one-line result.
// A stop signal during 1 or 3 writes a checkpoint and throws RunInterrupted.
#include <chrono>
#include <cstdint>

#include "src/drum/drum_context.hpp"
#include "src/drum/drum_samples.hpp"

namespace drumdem::drum {

// Settling with the drum at rest (docs/scenes.md [fill]), in chunks of 500 steps, each begun only
// while t < fill.settle_max_s and ended early once the rms disc speed is below
// fill.settle_speed_m_s (after at least 0.05 s). Records the settled speed and fill height in the
// run's counters. Does nothing for a run resumed after settling.
void settle(DrumRun& run);

// After settling, a fresh record with the settled (mixed-fill) sample, the drum's spin-up started
// and a checkpoint written; for a run resumed while rotating, its record reopened (as far as the
// checkpoint at resume_checkpoint_path records it). Reports the settled state either way.
void start_rotation(DrumRun& run, SampleRecorder& record, const std::string& resume_checkpoint_path);

struct RotationLoop {
  std::uint64_t steps = 0;  // steps of this invocation's rotating phase
  double seconds = 0;       // their wall-clock time
  bool finished = false;    // output.rotations reached (the final checkpoint is written)
};
// Steps until output.rotations (or options.stop_after_steps), with a sample every
// output.sample_every_rotations (and every output.fine_sample_s), the snapshots, a checkpoint
// every output.checkpoint_every_rotations, and progress on stderr.
RotationLoop rotate(DrumRun& run, SampleRecorder& record);

// What a person looks at: final.png, timeseries.png and summary.json (the means and standard
// errors over the last output.summary_last_rotations), and the integrator's statistics and the
// one-line result on stderr. Returns the run's wall-clock seconds since wall_start.
double summarise(DrumRun& run, SampleRecorder& record, const RotationLoop& loop,
                 std::chrono::steady_clock::time_point wall_start);

}  // namespace drumdem::drum
