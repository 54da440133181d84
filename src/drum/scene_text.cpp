// Scene values as text (scene_text.hpp).
#include "src/drum/scene_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "src/error.hpp"

namespace drumdem::drum::scene_text {

std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;  // shortest exact form
  std::string s(buf, end);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";  // stays a TOML float
  return s;
}

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += esc;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string describe(const toml::node& n) {
  if (const auto* f = n.as_floating_point()) return number_text(f->get());
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* s = n.as_string()) return quoted(s->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (n.is_table()) return "(a table)";
  if (const auto* a = n.as_array()) {  // element by element: toml++ 3.3's array printer has undefined
    std::string out = "[";             // behaviour for floats below 0.1 (docs/reliability.md)
    for (std::size_t k = 0; k < a->size(); ++k) out += (k ? ", " : "") + describe(*a->get(k));
    return out + "]";
  }
  std::ostringstream os;
  n.visit([&os](const auto& x) { os << x; });
  return os.str();
}

std::string location(const toml::node& n) {
  const toml::source_region& s = n.source();
  if (!s.path || s.path->empty()) return "";
  if (*s.path == kOverrideOrigin) return " (from --set)";
  return " (" + *s.path + " line " + std::to_string(s.begin.line) + ")";
}

[[noreturn]] void wrong_type(const toml::node& n, const std::string& key, const std::string& expected) {
  reject(key, describe(n), "must be " + expected + location(n));
}

}  // namespace drumdem::drum::scene_text
