#pragma once
// A short timing of a drum scene's steps with a chosen integrator and step, for `drumdem advise`
// (its cost per rotation): from the bench's prepared state (established flow, prepared_state.hpp)
// or, without one, from the scene's initial fill at rest as it starts to fall (fewer contacts than
// in flow: say so where the number is shown).
#include <cstdint>
#include <string>

#include "integrators/integrator.hpp"
#include "src/drum/checkpoint.hpp"
#include "src/drum/scene.hpp"

namespace drumdem::bench {

struct StepTiming {
  std::uint64_t steps = 0;
  double seconds = 0;  // wall time of the steps (neighbour maintenance included)
  double seconds_per_step = 0;
  double force_evaluations_per_step = 0;
  std::size_t discs = 0;
};

// Times `steps` advances of dt_s. `from` (may be null): a prepared state to start from.
// InstabilityError propagates.
StepTiming time_scene_steps(const drum::Scene& scene, const std::string& integrator, const IntegratorOptions& options,
                            double dt_s, std::uint64_t steps, const drum::Checkpoint* from);

}  // namespace drumdem::bench
