// The scene entry points (scene_io.hpp): read, override, validate.
#include "src/drum/scene_io.hpp"

#include "src/drum/scene_reader.hpp"

namespace drumdem::drum {

Scene parse_scene(const std::string& toml_text, const std::string& origin) {
  Scene s = scene_from_table(parse_scene_table(toml_text, origin));
  validate(s);
  return s;
}

Scene load_scene(const std::string& path) { return load_scene(path, {}); }

Scene load_scene(const std::string& path_or_empty, const std::vector<std::string>& overrides) {
  Scene s;  // the built-in S-type scene, unless a file is given
  if (!path_or_empty.empty()) s = scene_from_file(path_or_empty);
  return apply_overrides(s, overrides);
}

Scene apply_overrides(const Scene& scene, const std::vector<std::string>& overrides) {
  Scene s = scene;
  if (!overrides.empty()) {
    // Overrides act on the resolved scene, so every default key and entry exists to be set.
    toml::table t = parse_scene_table(to_toml(s), "");
    for (const std::string& o : overrides) apply_override(t, o);
    s = scene_from_table(t);
  }
  validate(s);
  return s;
}

}  // namespace drumdem::drum
