// Scans TOML text for a non-ASCII character outside strings and comments (see toml_guard.hpp).
#include "src/drum/toml_guard.hpp"

#include <cstdio>

namespace drumdem::drum {
namespace {

// "U+XXXX" of the UTF-8 sequence at p (or "byte 0xXX" if it is not one).
std::string code_point_at(std::string_view s, std::size_t p) {
  const auto b = [&](std::size_t k) { return p + k < s.size() ? static_cast<unsigned char>(s[p + k]) : 0u; };
  const unsigned c0 = b(0);
  const int extra = c0 >= 0xF0 ? 3 : c0 >= 0xE0 ? 2 : c0 >= 0xC0 ? 1 : -1;
  unsigned cp = extra == 3 ? c0 & 0x07u : extra == 2 ? c0 & 0x0Fu : c0 & 0x1Fu;
  for (int k = 1; k <= extra; ++k) {
    if ((b(static_cast<std::size_t>(k)) & 0xC0u) != 0x80u) {
      cp = 0;
      break;
    }
    cp = (cp << 6) | (b(static_cast<std::size_t>(k)) & 0x3Fu);
  }
  char buf[32];
  if (extra < 0 || cp == 0)
    std::snprintf(buf, sizeof buf, "byte 0x%02X", c0);
  else
    std::snprintf(buf, sizeof buf, "U+%04X", cp);
  return buf;
}

// The end of the string that opens at p (quote ' or "), single-line or triple-quoted: the offset
// just past its closing quotes, or the end of the line / text if it is not closed.
std::size_t string_end(std::string_view s, std::size_t p) {
  const char q = s[p];
  const bool triple = s.substr(p, 3) == std::string(3, q);
  std::size_t i = p + (triple ? 3 : 1);
  while (i < s.size()) {
    if (q == '"' && s[i] == '\\') {
      i += 2;  // an escape: the next character is never the closing quote
      continue;
    }
    if (triple ? s.substr(i, 3) == std::string(3, q) : s[i] == q) return i + (triple ? 3 : 1);
    if (!triple && s[i] == '\n') return i;
    ++i;
  }
  return s.size();
}

}  // namespace

std::optional<NonAscii> non_ascii_outside_strings(std::string_view s) {
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (c == '\n') {
      ++line;
      line_start = ++i;
    } else if (c == '#') {
      while (i < s.size() && s[i] != '\n') ++i;  // a comment: anything goes
    } else if (c == '"' || c == '\'') {
      const std::size_t end = string_end(s, i);
      for (std::size_t k = i; k < end; ++k)
        if (s[k] == '\n') {
          ++line;
          line_start = k + 1;
        }
      i = end;
    } else if (static_cast<unsigned char>(c) >= 0x80) {
      return NonAscii{i, line, i - line_start + 1, code_point_at(s, i)};
    } else {
      ++i;
    }
  }
  return std::nullopt;
}

}  // namespace drumdem::drum
