// Steps 2 and 3 of a drum run: the drum starts, then turns for output.rotations (drum_phases.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include "src/drum/drum_phases.hpp"
#include "src/drum/stop_signals.hpp"
#include "src/output/progress.hpp"

namespace drumdem::drum {
namespace {

// Drum turns since the spin-up began, for a linear ramp of duration T to |omega|.
double rotations_since(double t, double t0, double ramp_s, double omega_abs) {
  if (t <= t0) return 0;
  const double u = t - t0;
  const double angle =
      ramp_s > 0 && u < ramp_s ? omega_abs * u * u / (2 * ramp_s) : omega_abs * (u - 0.5 * std::max(ramp_s, 0.0));
  return angle / (2 * std::numbers::pi);
}

}  // namespace

void start_rotation(DrumRun& run, SampleRecorder& record, const std::string& resume_checkpoint_path) {
  RunCounters& rc = run.rc;
  const OutputSpec& out = run.scene.output;
  const bool fresh = rc.phase == RunPhase::settling;
  if (fresh) {
    const Observables settled = observe(run.sys, 0.0);
    rc.chi_baseline = settled.chi;
    rc.t0_s = run.sys.time();
    run.sys.set_drum_motion(0, run.omega_rad_s, rc.t0_s, run.scene.drum.spin_up_s);
    record.start();
    record.write(settled);
    rc.rotations = 0;
    rc.next_sample_rotations = out.sample_every_rotations;
    rc.next_fine_sample_s = out.fine_sample_s > 0 ? rc.t0_s + out.fine_sample_s : INFINITY;
    rc.next_snapshot = 0;
    rc.next_checkpoint_rotations = out.checkpoint_every_rotations > 0 ? out.checkpoint_every_rotations : INFINITY;
    run.save_checkpoint(RunPhase::rotating);  // a restart point after settling
  } else {
    record.reopen(resume_checkpoint_path);
  }
  run.log << "drumdem run: settled" << (fresh ? "" : " (before the checkpoint)") << " at t = " << rc.t0_s
          << " s (rms speed " << rc.settle_speed_m_s << " m/s), fill height " << 1e3 * rc.settled_fill_height_m
          << " mm = " << rc.settled_fill_height_m / run.scene.drum.diameter_m << " D, chi of the mixed fill "
          << rc.chi_baseline << "\n";
  if (rc.settle_speed_m_s >= run.scene.fill.settle_speed_m_s)
    std::cerr << "drumdem run: warning: not settled within fill.settle_max_s = " << run.scene.fill.settle_max_s
              << " s\n";
}

RotationLoop rotate(DrumRun& run, SampleRecorder& record) {
  RunCounters& rc = run.rc;
  const Scene& scene = run.scene;
  const RunOptions& opt = run.options;
  const double t0 = rc.t0_s, omega_abs = std::abs(run.omega_rad_s), total = scene.output.rotations;
  const double every = scene.output.checkpoint_every_rotations;
  std::optional<output::Progress> progress;
  if (!opt.quiet) progress.emplace(total, "rotations", !opt.progress, scene.output.sample_every_rotations);
  const auto loop_start = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count(); };
  RotationLoop loop;
  double& rot = rc.rotations;
  while (rot < total) {
    run.step();
    ++loop.steps;
    rot = rotations_since(run.sys.time(), t0, scene.drum.spin_up_s, omega_abs);
    // The run's end is sampled too; only a sample of the grid moves the grid on, so that a run
    // extended from a total off the grid still takes the grid's next sample.
    const bool grid_sample = rot >= rc.next_sample_rotations - 1e-12;
    if (grid_sample || rot >= total || run.sys.time() >= rc.next_fine_sample_s) {
      record.write(observe(run.sys, rot));
      if (grid_sample) rc.next_sample_rotations += scene.output.sample_every_rotations;
      if (run.sys.time() >= rc.next_fine_sample_s) rc.next_fine_sample_s += scene.output.fine_sample_s;
    }
    record.snapshots_up_to(rot);
    if (progress && (loop.steps % 2000 == 0 || rot >= total)) {
      const double secs = seconds();
      progress->update(std::min(rot, total), run.sys.time(), secs > 0 ? static_cast<double>(loop.steps) / secs : 0);
    }
    if (rot >= rc.next_checkpoint_rotations - 1e-12 && rot < total) {
      while (rc.next_checkpoint_rotations <= rot + 1e-12) rc.next_checkpoint_rotations += every;
      run.save_checkpoint(RunPhase::rotating);
    }
    if (opt.stop_after_steps && loop.steps >= opt.stop_after_steps && rot < total) {
      run.save_checkpoint(RunPhase::rotating);
      break;
    }
    if (StopSignals::pending()) {
      if (progress) progress->finish();
      throw run.interrupted(rot >= total ? RunPhase::finished : RunPhase::rotating);
    }
  }
  loop.seconds = seconds();
  if (progress) progress->finish();
  loop.finished = rot >= total;
  if (loop.finished) run.save_checkpoint(RunPhase::finished);
  return loop;
}

}  // namespace drumdem::drum
