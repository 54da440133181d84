#pragma once
// A guard in front of toml++ 3.3 (Debian 12's): its parser's test for non-ASCII whitespace reaches
// undefined behaviour (TOML_UNREACHABLE) for most non-ASCII characters met where whitespace may
// stand, i.e. outside strings and comments, where TOML allows ASCII only anyway (found by
// fuzz_scene; docs/reliability.md). A text is scanned for such a character before toml++ sees it.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace drumdem::drum {

// Where a non-ASCII character stands outside TOML strings and comments: its byte offset, line and
// column (from 1) and a description ("U+00D7"); nullopt if there is none.
struct NonAscii {
  std::size_t offset = 0, line = 1, column = 1;
  std::string code_point;
};
std::optional<NonAscii> non_ascii_outside_strings(std::string_view toml_text);

}  // namespace drumdem::drum
