#pragma once
// Every range and cross-reference check of a scene (docs/scenes.md lists them). Each failure is
// an InputError "key = value: allowed" with the full key path (species[0].radius_m).
#include "src/drum/scene.hpp"

namespace drumdem::drum {

void validate(const Scene& scene);

// Rejects a time step larger than 0.2 of the smallest contact time t_c, naming
// time_step.dt_s if the scene gives one and time_step.fraction_of_tc otherwise.
void check_time_step(const Scene& scene, double dt_s, double smallest_tc_s);

}  // namespace drumdem::drum
