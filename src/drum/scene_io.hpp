#pragma once
// Scene files (TOML, docs/scenes.md): reading, `--set key=value` overrides, validation and
// the resolved-scene echo. Every error is an InputError of the shape "key = value: allowed",
// with the full key path (species[0].radius_m) and, where the file gives it, the line.
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "src/drum/scene.hpp"

namespace drumdem::drum {

// Reads a scene from TOML text (origin names it in messages) and validates it.
Scene parse_scene(const std::string& toml_text, const std::string& origin);
// Reads and validates a scene file; an unreadable file is an InputError naming the path.
Scene load_scene(const std::string& path);
// The scene file at path (or the built-in S-type scene, Scene{}, if path is empty) with the
// overrides applied in order to its resolved form, then validated.
Scene load_scene(const std::string& path_or_empty, const std::vector<std::string>& overrides);
// A scene with the overrides applied in order to its resolved form, then validated (load_scene
// after reading the file; a resume with --set on the checkpoint's scene).
Scene apply_overrides(const Scene& scene, const std::vector<std::string>& overrides);

// One `--set` assignment "key=value" on a scene table. Keys are dotted paths, array entries
// as species.0.radius_m or species[0].radius_m; the value is read as a TOML value, and a bare
// word that is not one (gear5, #ff0000) as a string. Setting one of a material's
// dissipation_a_s / restitution removes the other.
void apply_override(toml::table& scene_table, const std::string& assignment);

// The scene as TOML, every value written out (defaults filled in); parse_scene reads it back to
// an identical Scene (doubles are written in their shortest exact form).
std::string to_toml(const Scene& scene);

// Every range and cross-reference check of a scene (docs/scenes.md lists them).
void validate(const Scene& scene);

// Rejects a time step larger than 0.2 of the smallest contact time t_c, naming
// time_step.dt_s if the scene gives one and time_step.fraction_of_tc otherwise.
void check_time_step(const Scene& scene, double dt_s, double smallest_tc_s);

}  // namespace drumdem::drum
