#pragma once
// Shared by the test files: where the data is, and the public cases.
#include <string>
#include <vector>

#include "verification/collision_case.hpp"

namespace drumdem::testing {
inline std::string data_path(const std::string& name) { return std::string(DRUMDEM_TEST_DATA) + "/" + name; }
inline const std::vector<verification::CollisionCase>& public_cases() {
  static const auto cases = verification::load_cases(data_path("public_cases.json"));
  return cases;
}
inline const verification::CollisionCase& public_case(const std::string& id) {
  for (const auto& c : public_cases())
    if (c.id == id) return c;
  throw std::runtime_error("no public case " + id);
}
}  // namespace drumdem::testing
