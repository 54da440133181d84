// Google Benchmark: cost per particle-step against disc count, 10^3 ... 10^6 discs, in drums of
// growing diameter filled as the study fills (0.6 D, packing 0.8, S-type discs), each disc given
// a random velocity of 0.5 m/s so that the dense fill collides from the first steps (about two
// contacts per disc after the warm-up, as in the established ring). Not established flow —
// preparing that for 10^6 discs would take hours — but the same kernel, pair list and
// integrator, so the trend with N is the kernel's.
//   build/bench/bench_scaling --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "integrators/integrator.hpp"
#include "src/drum/drum_setup.hpp"
#include "src/drum/scene.hpp"
#include "src/neighbours.hpp"
#include "src/system.hpp"

namespace drumdem {
namespace {

void fill_step(benchmark::State& state) {
  const double discs = static_cast<double>(state.range(0));
  drum::Scene scene;  // S-type, D = 0.2 m holds 3620 discs: D scales as sqrt(N)
  scene.drum.diameter_m = 0.2 * std::sqrt(discs / 3620.0);
  const KernelSetup setup = drum::kernel_setup(scene);
  std::vector<Disc> placed = drum::initial_placement(scene, drum::disc_counts(scene));
  std::uint64_t lcg = 12345;  // a fixed sequence of directions (Knuth's MMIX LCG)
  for (Disc& d : placed) {
    lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
    const double phi = 2 * M_PI * static_cast<double>(lcg >> 11) * 0x1.0p-53;
    d.vx_m_s = 0.5 * std::cos(phi);
    d.vy_m_s = 0.5 * std::sin(phi);
  }
  std::vector<std::uint32_t> species;
  for (const Disc& d : placed) species.push_back(static_cast<std::uint32_t>(d.species));
  System sys(ForceKernel(setup, species), placed, PairList{});
  NeighbourList nl(scene.neighbour_skin_m);
  maintain_neighbours(sys, nl);
  auto verlet = make_integrator("verlet");
  const double dt = drum::time_step_s(scene, setup);
  for (int k = 0; k < 400; ++k) {  // let the discs collide
    verlet->advance(sys, dt);
    maintain_neighbours(sys, nl);
  }
  for (auto _ : state) {
    verlet->advance(sys, dt);
    maintain_neighbours(sys, nl);
  }
  const double n = static_cast<double>(sys.state().layout().discs);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  state.counters["discs"] = n;
  state.counters["pairs_per_disc"] = static_cast<double>(sys.pairs().size()) / n;
  state.counters["contacts_per_disc"] = static_cast<double>(sys.last_commit().contacts) / n;
  state.counters["ns_per_particle_step"] =
      benchmark::Counter(n * static_cast<double>(state.iterations()) * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(fill_step)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace
}  // namespace drumdem

BENCHMARK_MAIN();
