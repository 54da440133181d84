#pragma once
// drumdem bench: the per-step cost of a drum scene in established flow, with a breakdown, for
// users benchmarking their own scenes. The prepared state (settled, spun up, one rotation of
// flow) is cached as a checkpoint keyed by the resolved scene (prepared_state.hpp), so a repeated
// benchmark starts at once.
#include <cstdint>
#include <string>

#include "src/bench/prepared_state.hpp"
#include "src/drum/scene.hpp"

namespace drumdem::bench {

struct BenchOptions {
  int threads = 0;                   // 0: as set (OMP_NUM_THREADS, else OpenMP's default: every core)
  std::uint64_t steps = 20000;       // timed steps
  int repeats = 3;                   // the median of the repeats is reported
  std::uint64_t warm_up_steps = 10;  // untimed steps first (an integrator's start: Gear's priming, ARKODE's first step)
  std::string cache_dir;             // default: $XDG_CACHE_HOME/drumdem or ~/.cache/drumdem
  bool quiet = false;
};

struct BenchResult {
  std::size_t discs = 0, pairs = 0, contacts = 0;
  int threads = 1;
  std::uint64_t steps = 0;
  double particle_steps_per_s = 0, ns_per_particle_step = 0;  // median over repeats
  double bytes_per_disc = 0;   // state, rates, pair list, history, neighbour and scratch arrays
  double energy_residual = 0;  // budget residual of the timed run / energy scale
  // ns per particle-step of each part (medians): the pure force evaluation; the commit rules
  // (the fused evaluate-and-commit pass minus the force evaluation); integration (the rest of the
  // step); neighbour maintenance; observers (one sample a rotation, as a share of each step)
  double force_ns = 0, commit_ns = 0, integrate_ns = 0, neighbour_ns = 0, observer_ns = 0;
  // The integrator's own arithmetic (issue #14): force evaluations per step (System::evaluations()
  // over the timed run: every evaluate() and evaluate-and-commit pass), and the overhead, the cost
  // of a step beyond those evaluations at force_ns each: ns_per_particle_step - evaluations_per_step
  // * force_ns (commit passes, vector arithmetic, checks, neighbour maintenance). The target is an
  // overhead of at most one force pass. Adaptive integrators: accepted and rejected internal steps
  // per step (one step = one advance() of the scene's dt).
  double evaluations_per_step = 0, overhead_ns = 0, internal_steps_per_step = 0, rejected_per_step = 0;
  std::string scene_name, integrator, cache_file;
  bool cache_hit = false;  // prepared == cached
  Preparation prepared = Preparation::fresh;
};

BenchResult run_bench(const drum::Scene& scene, const BenchOptions& options);

}  // namespace drumdem::bench
