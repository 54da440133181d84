#pragma once
// Scene values as text: the shortest exact numbers and escaped strings of the TOML writer, and the
// pieces of every scene message ("key = value: allowed (scene.toml line 12)"). Shared by the scene
// reader, the --set overrides, the writer and the validators.
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace drumdem::drum::scene_text {

// The source name given to values parsed from --set, so messages can say where they came from.
inline constexpr std::string_view kOverrideOrigin = "--set";

// Shortest exact form; always a TOML float ("1.0", not "1"); nan, inf, -inf.
std::string number_text(double v);
// A TOML basic string, with quotes, backslashes and control characters escaped.
std::string quoted(std::string_view s);
// "a, b, c".
std::string join(const std::vector<std::string>& items);

// A node as the user wrote it, for "key = value" in messages.
std::string describe(const toml::node& n);
// " (scene.toml line 12)" where toml++ knows the source, " (from --set)" for an override, "" for
// nodes the program made.
std::string location(const toml::node& n);
// InputError "key = value: must be <expected> (where)".
[[noreturn]] void wrong_type(const toml::node& n, const std::string& key, const std::string& expected);

}  // namespace drumdem::drum::scene_text
