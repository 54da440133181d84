#pragma once
// Scene files (TOML, docs/scenes.md): the entry points that read a scene, apply `--set` overrides
// and validate it. Every error is an InputError of the shape "key = value: allowed", with the full
// key path (species[0].radius_m) and, where the file gives it, the line. The parts live in their
// own files: scene_reader (TOML -> Scene), scene_overrides (--set), scene_writer (Scene -> TOML),
// scene_validate (ranges and cross-references).
#include <string>
#include <vector>

#include "src/drum/scene.hpp"
#include "src/drum/scene_overrides.hpp"
#include "src/drum/scene_validate.hpp"
#include "src/drum/scene_writer.hpp"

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

}  // namespace drumdem::drum
