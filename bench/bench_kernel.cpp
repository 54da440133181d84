// Google Benchmark: the cost of the force kernel's parts and of one step of each integrator on
// a small many-disc scene, as time per particle-step (items/s = particle-steps/s), and what a
// scene saves by not paying for capabilities it does not use.
//   build/bench/bench_kernel --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <memory>

#include "integrators/integrator.hpp"
#include "integrators/verlet_step.hpp"
#include "src/neighbours.hpp"
#include "src/system.hpp"
#include "verification/many_disc.hpp"

namespace drumdem {
namespace {

using verification::ManyDiscScene;

// The loaded pile, settled once per process and shared by the benchmarks.
const ManyDiscScene& pile() {
  static const ManyDiscScene s = verification::loaded_pile(1000);
  return s;
}

struct Fixture {
  std::unique_ptr<System> sys;
  NeighbourList nl{1e-3};
  explicit Fixture(KernelSetup setup) {
    std::vector<std::uint32_t> species;
    for (const Disc& d : pile().discs) species.push_back(static_cast<std::uint32_t>(d.species));
    sys = std::make_unique<System>(ForceKernel(setup, species), pile().discs, PairList{});
    maintain_neighbours(*sys, nl);
    sys->commit(sys->time());  // the pile's contacts are committed ones, as in a running scene
  }
  std::size_t discs() const { return sys->state().layout().discs; }
};

KernelSetup with(bool friction, bool damping) {
  KernelSetup k = pile().setup;
  if (!friction) k.contact.friction_mu = 0;
  if (!damping)
    for (Material& m : k.materials) m.dissipation_a_s = 0;
  return k;
}

void force_evaluation(benchmark::State& state, bool friction, bool damping) {
  Fixture f(with(friction, damping));
  Rates r(f.sys->state().layout());
  for (auto _ : state) {
    f.sys->evaluate(f.sys->state().view(), f.sys->time(), r.view());
    benchmark::DoNotOptimize(r.view().ax().data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f.discs()));
  state.counters["pairs_per_disc"] = static_cast<double>(f.sys->pairs().size()) / static_cast<double>(f.discs());
}
BENCHMARK_CAPTURE(force_evaluation, frictional_damped, true, true);
BENCHMARK_CAPTURE(force_evaluation, frictionless_damped, false, true);
BENCHMARK_CAPTURE(force_evaluation, frictionless_elastic, false, false);

// The commit as ODE integrators and Gear call it (recomputing the geometry), against Verlet's
// fused pass that evaluates, corrects zeta and commits at once (minus a plain evaluation).
void commit_only(benchmark::State& state) {
  Fixture f(pile().setup);
  for (auto _ : state) f.sys->commit(f.sys->time());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f.discs()));
}
BENCHMARK(commit_only);

void fused_evaluate_and_commit(benchmark::State& state) {
  Fixture f(pile().setup);
  Rates r(f.sys->state().layout()), before(f.sys->state().layout());
  VerletStep fused;
  for (auto _ : state) fused.evaluate_and_commit(*f.sys, 0.0, before.view(), r.view());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f.discs()));
}
BENCHMARK(fused_evaluate_and_commit);

void neighbour_build(benchmark::State& state) {
  Fixture f(pile().setup);
  PairList out;
  for (auto _ : state) f.nl.build_into(f.sys->state().view(), f.sys->kernel().discs(), f.sys->kernel().setup(), out);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f.discs()));
}
BENCHMARK(neighbour_build);

// One whole step (integrate + force evaluations + commit + neighbour check) of each integrator.
void integrator_step(benchmark::State& state, const std::string& name) {
  Fixture f(pile().setup);
  IntegratorOptions o;
  o.rel_tol = 1e-4;
  auto it = make_integrator(name, o);
  const double dt = pile().contact_time_s / 50;
  for (auto _ : state) {
    it->advance(*f.sys, dt);
    maintain_neighbours(*f.sys, f.nl);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f.discs()));
  state.counters["force_evals_per_step"] = static_cast<double>(it->stats().force_evaluations) /
                                           static_cast<double>(std::max<std::uint64_t>(1, it->stats().steps));
}
BENCHMARK_CAPTURE(integrator_step, verlet, std::string("verlet"));
BENCHMARK_CAPTURE(integrator_step, gear5, std::string("gear5"));
BENCHMARK_CAPTURE(integrator_step, gear6, std::string("gear6"));
BENCHMARK_CAPTURE(integrator_step, arkode_fixed, std::string("arkode-fixed"));
BENCHMARK_CAPTURE(integrator_step, arkode_adaptive, std::string("arkode"));
BENCHMARK_CAPTURE(integrator_step, odeint_rkn, std::string("odeint-rkn"));
BENCHMARK_CAPTURE(integrator_step, odeint_adaptive, std::string("odeint-adaptive"));

// A two-body collision with and without the neighbour machinery around it.
void two_body_step(benchmark::State& state, bool neighbour_list) {
  KernelSetup k = pile().setup;
  PairList pairs;
  pairs.add(0, 1);
  std::vector<Disc> discs = {Disc{0, 0, 0, 0, 0, 0}, Disc{1.99e-3, 0, -0.1, 0, 0, 0}};
  System sys(ForceKernel(k, {0, 0}), discs, neighbour_list ? PairList{} : pairs);
  NeighbourList nl(1e-3);
  if (neighbour_list) maintain_neighbours(sys, nl);
  auto it = make_integrator("verlet");
  for (auto _ : state) {
    it->advance(sys, 1e-9);
    if (neighbour_list) maintain_neighbours(sys, nl);
  }
  state.SetItemsProcessed(state.iterations() * 2);
}
BENCHMARK_CAPTURE(two_body_step, fixed_pair, false);
BENCHMARK_CAPTURE(two_body_step, with_neighbour_list, true);

}  // namespace
}  // namespace drumdem

BENCHMARK_MAIN();
