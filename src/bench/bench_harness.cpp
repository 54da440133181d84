// drumdem bench (bench_harness.hpp): the timed steps of a prepared state, and the parts timed alone.
#include "src/bench/bench_harness.hpp"

#include <malloc.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "integrators/integrator.hpp"
#include "integrators/verlet_step.hpp"
#include "src/drum/checkpoint.hpp"
#include "src/drum/drum_setup.hpp"
#include "src/drum/observables.hpp"
#include "src/neighbours.hpp"
#include "src/system.hpp"

namespace drumdem::bench {

using namespace drum;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// Heap bytes in use (glibc mallinfo2): the difference around a run is everything the
// simulation allocated: state, rates, pair list, history, neighbour cells, kernel scratch.
double heap_in_use() { return static_cast<double>(mallinfo2().uordblks); }

}  // namespace

BenchResult run_bench(const Scene& scene, const BenchOptions& o) {
  BenchResult r;
  if (o.threads > 0) omp_set_num_threads(o.threads);
  r.threads = omp_get_max_threads();
  r.scene_name = scene.name;
  r.integrator = scene.integrator;
  const PreparedState prepared = prepared_state(scene, o.cache_dir, o.quiet);
  const Checkpoint& ck = prepared.checkpoint;
  r.cache_file = prepared.file;
  r.prepared = prepared.how;
  r.cache_hit = prepared.how == Preparation::cached;
  const KernelSetup setup = kernel_setup(scene);
  const std::vector<Disc> discs = initial_placement(scene, disc_counts(scene));
  std::vector<std::uint32_t> species;
  for (const Disc& d : discs) species.push_back(static_cast<std::uint32_t>(d.species));
  const double dt = time_step_s(scene, setup);
  std::vector<double> rates, force, commit, neighbour, observer, evaluations, internal_steps, rejected;
  for (int rep = 0; rep < std::max(1, o.repeats); ++rep) {
    const double heap0 = heap_in_use();
    System sys(ForceKernel(setup, species), discs, PairList{});
    sys.restore(ck.system);
    NeighbourList nl(ck.neighbour_skin_m);
    nl.restore(ck.neighbours);
    // The preparation ran Verlet (prepared_state.hpp); another integrator starts afresh from its state.
    auto integrator = make_integrator(scene.integrator);
    if (ck.integrator != scene.integrator || !integrator->restore_state(sys, ck.integrator_state))
      maintain_neighbours(sys, nl);
    for (std::uint64_t k = 0; k < o.warm_up_steps; ++k) {
      integrator->advance(sys, dt);
      maintain_neighbours(sys, nl);
    }
    const MechanicalEnergy e0 = sys.kernel().energy(sys.state().view(), sys.pairs(), sys.history());
    const EnergyLedger l0 = sys.ledger();
    const std::uint64_t evaluations0 = sys.evaluations();
    const IntegratorStats stats0 = integrator->stats();
    double t_neighbour = 0;
    const auto t0 = Clock::now();
    for (std::uint64_t k = 0; k < o.steps; ++k) {
      integrator->advance(sys, dt);
      const auto tn = Clock::now();
      maintain_neighbours(sys, nl);
      t_neighbour += seconds_since(tn);
    }
    const double total = seconds_since(t0);
    const double steps = static_cast<double>(o.steps);
    evaluations.push_back(static_cast<double>(sys.evaluations() - evaluations0) / steps);
    const IntegratorStats stats1 = integrator->stats();
    internal_steps.push_back(static_cast<double>(stats1.steps - stats0.steps) / steps);
    rejected.push_back(static_cast<double>(stats1.rejected_steps - stats0.rejected_steps) / steps);
    const double ps = static_cast<double>(o.steps) * static_cast<double>(sys.state().layout().discs);
    rates.push_back(ps / total);
    neighbour.push_back(1e9 * t_neighbour / ps);
    if (rep == 0) {  // the timed run's figures, before the part timings below touch the state
      r.discs = sys.state().layout().discs;
      r.pairs = sys.pairs().size();
      r.contacts = sys.last_commit().contacts;
      r.steps = o.steps;
      const MechanicalEnergy e1 = sys.kernel().energy(sys.state().view(), sys.pairs(), sys.history());
      const EnergyLedger& l1 = sys.ledger();
      const double scale = e0.kinetic_J + std::abs(e0.gravitational_J) + 1e-300;
      r.energy_residual = (e1.total() - e0.total() + (l1.damping_J - l0.damping_J) + (l1.friction_J - l0.friction_J) -
                           (l1.wall_work_J - l0.wall_work_J)) /
                          scale;
      r.bytes_per_disc = (heap_in_use() - heap0) / static_cast<double>(r.discs);
    }
    // The parts, timed alone on the final state (the state is thrown away after this repeat):
    // the pure force evaluation, and the fused evaluate-and-commit pass that Verlet runs; the
    // difference is the cost of the commit rules inside that pass.
    Rates out(sys.state().layout()), before(sys.state().layout());
    VerletStep fused;
    const int reps = 200;
    const double per = reps * static_cast<double>(sys.state().layout().discs);
    auto t1 = Clock::now();
    for (int k = 0; k < reps; ++k) sys.evaluate(sys.state().view(), sys.time(), out.view());
    force.push_back(1e9 * seconds_since(t1) / per);
    t1 = Clock::now();
    for (int k = 0; k < reps; ++k) fused.evaluate_and_commit(sys, 0.0, before.view(), out.view());
    commit.push_back(std::max(0.0, 1e9 * seconds_since(t1) / per - force.back()));
    t1 = Clock::now();
    for (int k = 0; k < 20; ++k) observe(sys, 0.0);
    // observers run once per sample; with one sample per rotation their share per step is this / steps per rotation
    const double steps_per_rotation = 2 * std::numbers::pi / std::max(1e-12, std::abs(drum_omega_rad_s(scene))) / dt;
    observer.push_back(1e9 * seconds_since(t1) / (20 * static_cast<double>(sys.state().layout().discs)) /
                       steps_per_rotation);
  }
  r.particle_steps_per_s = median(rates);
  r.ns_per_particle_step = 1e9 / r.particle_steps_per_s;
  r.force_ns = median(force);
  r.commit_ns = median(commit);
  r.neighbour_ns = median(neighbour);
  r.observer_ns = median(observer);
  r.integrate_ns = std::max(0.0, r.ns_per_particle_step - r.force_ns - r.commit_ns - r.neighbour_ns);
  r.evaluations_per_step = median(evaluations);
  r.internal_steps_per_step = median(internal_steps);
  r.rejected_per_step = median(rejected);
  r.overhead_ns = r.ns_per_particle_step - r.evaluations_per_step * r.force_ns;
  return r;
}

}  // namespace drumdem::bench
