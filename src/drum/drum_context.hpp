#pragma once
// One drum run in progress, as its phases (drum_phases.hpp) share it: the scene and what follows
// from it (kernel set-up, time step, disc counts), the System with its neighbour list and
// integrator, the run's counters (what a checkpoint stores besides the System), and the one step
// of every phase with its health checks.
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "integrators/integrator.hpp"
#include "src/drum/checkpoint.hpp"
#include "src/drum/drum_run.hpp"
#include "src/drum/scene.hpp"
#include "src/force_kernel.hpp"
#include "src/neighbours.hpp"
#include "src/system.hpp"

namespace drumdem::drum {

// stderr, unless the run is quiet (RunOptions::quiet).
class RunLog {
 public:
  explicit RunLog(bool quiet) : quiet_(quiet) {}
  template <class T>
  const RunLog& operator<<(const T& v) const {
    if (!quiet_) std::cerr << v;
    return *this;
  }

 private:
  bool quiet_;
};

class DrumRun {
 public:
  // The validated scene's set-up, its fill placed at rest, neighbours not yet built.
  DrumRun(const Scene& scene, const RunOptions& options, std::string resolved_scene);

  // Continues from a checkpoint of the same scene (InputError naming the checkpoint if it is not).
  void resume(Checkpoint& checkpoint, const std::string& checkpoint_path);
  // A fresh start: the first neighbour build.
  void start();

  // One step of the integrator, the neighbour list kept up, and the health checks: the commit's
  // NaN and overlap checks, and every 1000 steps the energy budget (kinetic + elastic + potential
  // + dissipated - wall work), which must not have grown by more than 10 % of the energy in play
  // since resume() or start(). A failure is an InstabilityError naming dt against t_c.
  void step();

  // OUT/checkpoint.bin with the run in the given phase.
  void save_checkpoint(RunPhase phase);
  // After StopSignals::pending(): the checkpoint written, the exception to throw.
  RunInterrupted interrupted(RunPhase phase);

  const Scene& scene;
  const RunOptions& options;
  const std::string resolved_scene;  // to_toml(scene): the checkpoint's key
  RunLog log;

  const KernelSetup setup;
  const double dt_s, smallest_tc_s;
  const std::vector<std::size_t> counts;  // discs per species
  const std::vector<std::string> species_names;
  const double radius_m, omega_rad_s;  // the drum wall's; omega counter-clockwise positive
  const std::string checkpoint_path;

  System sys;
  NeighbourList neighbours;
  std::unique_ptr<Integrator> integrator;
  RunCounters rc;
  bool resumed = false, resumed_exactly = true;

 private:
  double budget_J() const;
  double energy_in_play_J() const;
  double budget0_J_ = 0;
};

}  // namespace drumdem::drum
