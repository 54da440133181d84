#pragma once
// A scene written out as TOML: the resolved scene of every run (OUT/scene.toml, the checkpoint's
// key) and the table the --set overrides act on.
#include <string>

#include "src/drum/scene.hpp"

namespace drumdem::drum {

// The scene as TOML, every value written out (defaults filled in); parse_scene reads it back to
// an identical Scene (doubles are written in their shortest exact form).
std::string to_toml(const Scene& scene);

}  // namespace drumdem::drum
