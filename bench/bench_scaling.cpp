// Google Benchmark: cost per particle-step against disc count, 10^3 ... 10^6 discs, on the same
// workload per disc at every size: a dense granular gas (the study's material and disc sizes,
// equal areas, area fraction 0.5, no gravity, isotropic velocities of 1 m/s, in a resting drum of
// radius growing as sqrt(N)), after 400 steps of warm-up. Its contact and pair densities are bulk
// properties, the same at every size, so the trend with N is the code's (cache and memory), not
// the scene's. (The drum itself cannot be scaled so: a 10^6-disc fill under gravity, 2 m deep,
// would crush its bottom discs beyond any overlap limit with E = 10 MPa.) Also the fill of a
// larger S-type drum, as the drum issue's "larger drum", launched at 0.5 m/s (fill_step).
//   OMP_NUM_THREADS=1 build/bench/bench_scaling --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "integrators/integrator.hpp"
#include "src/drum/drum_setup.hpp"
#include "src/drum/scene.hpp"
#include "src/neighbours.hpp"
#include "src/system.hpp"
#include "verification/many_disc.hpp"

namespace drumdem {
namespace {

// Times Verlet steps (with neighbour maintenance) of a System from `discs`, after a warm-up.
void time_steps(benchmark::State& state, const KernelSetup& setup, const std::vector<Disc>& discs, double skin_m,
                double dt_s) {
  std::vector<std::uint32_t> species;
  for (const Disc& d : discs) species.push_back(static_cast<std::uint32_t>(d.species));
  System sys(ForceKernel(setup, species), discs, PairList{});
  NeighbourList nl(skin_m);
  maintain_neighbours(sys, nl);
  auto verlet = make_integrator("verlet");
  for (int k = 0; k < 400; ++k) {  // let the discs collide
    verlet->advance(sys, dt_s);
    maintain_neighbours(sys, nl);
  }
  for (auto _ : state) {
    verlet->advance(sys, dt_s);
    maintain_neighbours(sys, nl);
  }
  const double n = static_cast<double>(sys.state().layout().discs);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  state.counters["discs"] = n;
  state.counters["pairs_per_disc"] = static_cast<double>(sys.pairs().size()) / n;
  state.counters["contacts_per_disc"] = static_cast<double>(sys.last_commit().contacts) / n;
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      n * static_cast<double>(state.iterations()) * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void dense_gas_step(benchmark::State& state) {
  const verification::ManyDiscScene gas = verification::granular_gas(static_cast<std::size_t>(state.range(0)), 7, 0.5);
  time_steps(state, gas.setup, gas.discs, gas.skin_m, gas.contact_time_s / 50);
}
// A fixed 300 steps after the warm-up at every size: the same simulated time, so the same state of the gas.
BENCHMARK(dense_gas_step)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(300);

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
  time_steps(state, setup, placed, scene.neighbour_skin_m, drum::time_step_s(scene, setup));
}
BENCHMARK(fill_step)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->Iterations(300);

}  // namespace
}  // namespace drumdem

BENCHMARK_MAIN();
