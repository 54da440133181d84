#pragma once
// `--set key=value` overrides of a scene (docs/scenes.md "Overrides"), applied to the TOML table
// of the resolved scene before it is read.
#include <string>

#include <toml++/toml.h>

namespace drumdem::drum {

// One `--set` assignment "key=value" on a scene table. Keys are dotted paths, array entries
// as species.0.radius_m or species[0].radius_m; the value is read as a TOML value, and a bare
// word that is not one (gear5, #ff0000) as a string. Setting one of a material's
// dissipation_a_s / restitution removes the other.
void apply_override(toml::table& scene_table, const std::string& assignment);

}  // namespace drumdem::drum
