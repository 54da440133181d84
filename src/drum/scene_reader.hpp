#pragma once
// Reading a scene from TOML (docs/scenes.md): one reader per table that knows every key it may
// hold, so an unknown key is refused with the allowed ones listed; defaults for what the text
// leaves out. No range checks here: scene_validate.hpp does them.
#include <string>

#include <toml++/toml.h>

#include "src/drum/scene.hpp"

namespace drumdem::drum {

// TOML text as a table; a syntax error is an InputError naming origin, line and column.
toml::table parse_scene_table(const std::string& toml_text, const std::string& origin);
// The scene a table describes, defaults for what it leaves out.
Scene scene_from_table(const toml::table& root);
// The scene of a file; an unreadable file is an InputError naming the path.
Scene scene_from_file(const std::string& path);

}  // namespace drumdem::drum
