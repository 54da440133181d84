#pragma once
// A measured figure of a test, machine-readable: a GoogleTest property, which
// `--gtest_output=json:FILE` writes under the test's entry. verification/report.py runs the test
// binaries that way and puts the figures into docs/verification.json (docs/verification.md,
// "Regenerating every number of this page"); the printed "[ ... ]" lines stay for people.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace drumdem::testing {
inline void record_figure(const std::string& name, double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);  // round-trips a double
  ::testing::Test::RecordProperty(name, text);
}
}  // namespace drumdem::testing
