#pragma once
// Forced into every file of the fuzz build that uses toml++ (top-level CMakeLists.txt, DRUMDEM_FUZZ):
// toml++'s internal assertions as in the library Debian ships (built with NDEBUG by GCC, where
// TOML_ASSERT and TOML_ASSUME are no-ops). The fuzz build compiles toml++ from its headers without
// NDEBUG, where those assertions would abort on inputs the shipped library refuses cleanly with a
// parse error (e.g. "[[.x]]": "expected bare key starting character"), hiding the real findings.
#define TOML_ASSERT(expr) static_assert(true)
