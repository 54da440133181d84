#pragma once
// Shared by the test files: where the data is, and the public cases.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "src/error.hpp"
#include "verification/collision_case.hpp"
#include "verification/collision_report.hpp"
#include "verification/collision_run.hpp"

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

// The foundation issue's tolerances on a public case, for any integrator: t_c and xi_max 5e-4
// relative, e_n 3e-4 absolute, xi_end 1e-3 (force criterion; exactly 0 for the overlap
// criterion), oblique e_t and v_s_final/v_s0 1e-2, linear momentum 1e-12 in disc–disc cases.
inline void expect_foundation_tolerances(const verification::CollisionCase& c,
                                         const verification::CollisionOutcome& o) {
  using verification::relative_error;
  const auto& m = o.measured;
  const auto& r = o.reference;
  EXPECT_LT(relative_error(m.at("t_c"), r.at("t_c")), 5e-4) << c.id;
  EXPECT_LT(relative_error(m.at("xi_max"), r.at("xi_max")), 5e-4) << c.id;
  EXPECT_LT(std::abs(m.at("e_n") - r.at("e_n")), 3e-4) << c.id;
  if (c.end == EndCriterion::force) {
    EXPECT_GT(m.at("xi_end"), 0) << c.id;  // delayed recovery leaves the surfaces deformed
    EXPECT_LT(relative_error(m.at("xi_end"), r.at("xi_end")), 1e-3) << c.id;
  } else {
    EXPECT_EQ(m.at("xi_end"), 0) << c.id;
  }
  if (o.tangential) {
    EXPECT_LT(std::abs(m.at("e_t") - r.at("e_t")), 1e-2) << c.id;
    EXPECT_LT(std::abs(m.at("v_s_final") - r.at("v_s_final")) / std::abs(r.at("v_s0")), 1e-2) << c.id;
  }
  if (c.partner == verification::Partner::disc) {
    ASSERT_TRUE(o.linear_momentum_error.has_value());
    EXPECT_LT(*o.linear_momentum_error, 1e-12) << c.id;  // pairwise forces keep linear invariants
  }
}

// The message of the InputError that f throws ("" if it throws none).
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace drumdem::testing
