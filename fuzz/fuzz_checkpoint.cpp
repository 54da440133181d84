// libFuzzer target: the checkpoint reader (src/drum/checkpoint.hpp), and what `drumdem run
// --resume` does with a checkpoint it has read: parse its scene, place that scene's discs, and
// restore the System, the neighbour list and the integrator from it (src/drum/drum_run.cpp). The
// input is turned into checkpoint bytes by checkpoint_input.hpp (with or without a matching
// checksum). An InputError, or a checkpoint refused as run_drum refuses one, is the only allowed
// failure; a crash, a sanitizer report, a hang or any other exception is a finding. Scenes of more
// than 5,000 discs are not placed (their allocation is the scene validation's business, not the
// reader's). docs/reliability.md: how to run it.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz/checkpoint_input.hpp"
#include "integrators/integrator.hpp"
#include "src/drum/checkpoint.hpp"
#include "src/drum/drum_setup.hpp"
#include "src/drum/scene_io.hpp"
#include "src/error.hpp"
#include "src/neighbours.hpp"
#include "src/system.hpp"

namespace {

using namespace drumdem;
using namespace drumdem::drum;

void resume_from(const Checkpoint& c) {
  const Scene scene = parse_scene(c.scene_toml, "fuzz checkpoint");
  const std::vector<std::size_t> counts = disc_counts(scene);
  std::size_t total = 0;
  for (std::size_t n : counts) total += n;
  if (total > 5000) return;
  const std::vector<Disc> discs = initial_placement(scene, counts);
  if (c.system.state.layout().discs != discs.size() || c.integrator != scene.integrator ||
      c.neighbour_skin_m != scene.neighbour_skin_m)
    return;  // run_drum refuses these with an InputError
  std::vector<std::uint32_t> species;
  for (const Disc& d : discs) species.push_back(static_cast<std::uint32_t>(d.species));
  System sys(ForceKernel(kernel_setup(scene), species), discs, PairList{});
  try {
    sys.restore(c.system);
  } catch (const std::invalid_argument&) {
    return;  // run_drum refuses this with an InputError
  }
  NeighbourList nl(scene.neighbour_skin_m);
  nl.restore(c.neighbours);
  make_integrator(scene.integrator)->restore_state(sys, c.integrator_state);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    resume_from(decode_checkpoint(fuzz::checkpoint_bytes(data, size), "fuzz input"));
  } catch (const InputError&) {
  }
  return 0;
}
