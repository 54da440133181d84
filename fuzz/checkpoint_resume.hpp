#pragma once
// What `drumdem run --resume` does with a checkpoint it has read (src/drum/drum_run.cpp): parse its
// scene, place that scene's discs, and restore the System, the neighbour list and the integrator
// from it. Shared by fuzz_checkpoint.cpp and the regression test of its findings
// (tests/test_fuzz_regressions.cpp), so that a finding in any of those steps is replayed in ctest
// (and under the sanitizers of scripts/run_tests.sh). A checkpoint refused as run_drum refuses one
// returns quietly; scenes of more than 5,000 discs are not placed (their allocation is the scene
// validation's business, not the reader's).
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "integrators/integrator.hpp"
#include "src/drum/checkpoint.hpp"
#include "src/drum/drum_setup.hpp"
#include "src/drum/scene_io.hpp"
#include "src/neighbours.hpp"
#include "src/system.hpp"

namespace drumdem::fuzz {

inline void resume_from(const drum::Checkpoint& c) {
  const drum::Scene scene = drum::parse_scene(c.scene_toml, "fuzz checkpoint");
  const std::vector<std::size_t> counts = drum::disc_counts(scene);
  std::size_t total = 0;
  for (std::size_t n : counts) total += n;
  if (total > 5000) return;
  const std::vector<Disc> discs = drum::initial_placement(scene, counts);
  if (c.system.state.layout().discs != discs.size() || c.integrator != scene.integrator ||
      c.neighbour_skin_m != scene.neighbour_skin_m)
    return;  // run_drum refuses these with an InputError
  std::vector<std::uint32_t> species;
  for (const Disc& d : discs) species.push_back(static_cast<std::uint32_t>(d.species));
  System sys(ForceKernel(drum::kernel_setup(scene), species), discs, PairList{});
  try {
    sys.restore(c.system);
  } catch (const std::invalid_argument&) {
    return;  // run_drum refuses this with an InputError
  }
  NeighbourList nl(scene.neighbour_skin_m);
  nl.restore(c.neighbours);
  make_integrator(scene.integrator)->restore_state(sys, c.integrator_state);
}

}  // namespace drumdem::fuzz
