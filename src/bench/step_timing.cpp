// Timing of a scene's steps with a chosen integrator and step (src/bench/step_timing.hpp).
#include "src/bench/step_timing.hpp"

#include <chrono>

#include "src/drum/drum_setup.hpp"
#include "src/neighbours.hpp"
#include "src/system.hpp"

namespace drumdem::bench {

StepTiming time_scene_steps(const drum::Scene& scene, const std::string& name, const IntegratorOptions& options,
                            double dt_s, std::uint64_t steps, const drum::Checkpoint* from) {
  const KernelSetup setup = drum::kernel_setup(scene);
  const std::vector<Disc> discs = drum::initial_placement(scene, drum::disc_counts(scene));
  std::vector<std::uint32_t> species;
  for (const Disc& d : discs) species.push_back(static_cast<std::uint32_t>(d.species));
  System sys(ForceKernel(setup, species), discs, PairList{});
  NeighbourList nl(from ? from->neighbour_skin_m : scene.neighbour_skin_m);
  if (from) {
    sys.restore(from->system);
    nl.restore(from->neighbours);
  }
  maintain_neighbours(sys, nl);
  auto integrator = make_integrator(name, options);
  StepTiming t;
  t.discs = discs.size();
  t.steps = steps;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t k = 0; k < steps; ++k) {
    integrator->advance(sys, dt_s);
    maintain_neighbours(sys, nl);
  }
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.seconds_per_step = t.seconds / static_cast<double>(steps);
  t.force_evaluations_per_step =
      static_cast<double>(integrator->stats().force_evaluations) / static_cast<double>(steps);
  return t;
}

}  // namespace drumdem::bench
