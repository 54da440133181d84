// The lever arm to the contact point (contact.lever_arm = "contact_point", case key lever_arm;
// docs/model.md "Tangential force") in binary collisions: the 2-D reference solves it (torque and
// slip with the arm l r_k, l = 1 - xi/(r_i + r_j); docs/verification.md "The 2-D reference") with
// its energy budget closed, the kernel run with it matches that reference within issue #10's
// tolerances on every oblique disc–disc case of tests/data/public_cases_2d.json, keeps angular
// momentum to round-off (the radius arm does not), and the arm changes the outcome by more than
// the round-off of either solution: the check has something to find.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/collision_tolerances.hpp"
#include "tests/test_helpers.hpp"
#include "verification/collision_run.hpp"
#include "verification/reference_2d.hpp"

namespace drumdem::verification {
namespace {

std::vector<CollisionCase> oblique_disc_cases() {
  std::vector<CollisionCase> out;
  for (CollisionCase c : load_cases(testing::data_path("public_cases_2d.json")))
    if (c.partner == Partner::disc && c.impact_angle_deg > 0) {
      c.lever_arm = LeverArm::contact_point;
      c.published.clear();  // the published values are the radius arm's
      out.push_back(c);
    }
  return out;
}

TEST(ContactPointArm2d, TheKernelMatchesTheContactPointReferenceOnEveryObliqueDiscCase) {
  const std::vector<CollisionCase> cases = oblique_disc_cases();
  ASSERT_GE(cases.size(), 3u);
  for (const CollisionCase& c : cases) {
    const CollisionOutcome o = run_collision(c, CollisionOptions{});  // velocity Verlet at t_c/200
    expect_2d_tolerances(c, o.measured, o.reference, "contact-point 2-D reference");
    EXPECT_LT(std::abs(o.reference_energy_residual), 1e-10) << c.id;  // as the radius arm's (test_reference_2d)
    EXPECT_LT(std::abs(o.energy.residual_relative), kCollisionEnergyResidualAtTc200) << c.id;
    ASSERT_TRUE(o.angular_momentum_error && o.linear_momentum_error) << c.id;
    EXPECT_LT(*o.angular_momentum_error, 1e-13) << c.id;  // measured <= 1.1e-15
    EXPECT_LT(*o.linear_momentum_error, 1e-13) << c.id;
  }
}

// The arm moves e_t by 1.7e-3 to 3.8e-3 and the spin of disc i by up to 1.3e-3 of v/r_i on these
// cases (measured), against solutions accurate to ~1e-12: the two references differ, and with
// the radius arm angular momentum changes by O(xi F_t) (2.5e-3 of it on Q1).
TEST(ContactPointArm2d, TheArmChangesTheOutcomeAndOnlyItKeepsAngularMomentum) {
  for (const CollisionCase& contact : oblique_disc_cases()) {
    CollisionCase radius = contact;
    radius.lever_arm = LeverArm::radius;
    const Reference2dResult a = solve_reference_collision_2d(reference_2d_inputs(contact));
    const Reference2dResult b = solve_reference_collision_2d(reference_2d_inputs(radius));
    EXPECT_GT(std::abs(a.e_t - b.e_t), 1e-4) << contact.id;
    EXPECT_GT(std::abs(a.omega_i_final_rad_s - b.omega_i_final_rad_s) * contact.radius_i_m / contact.impact_speed_m_s,
              1e-5)
        << contact.id;
    const CollisionOutcome o = simulate_collision(radius, CollisionOptions{});
    ASSERT_TRUE(o.angular_momentum_error.has_value());
    EXPECT_GT(*o.angular_momentum_error, 1e-5) << contact.id;
  }
}

TEST(ContactPointArm2d, AWallCaseRefusesTheContactPointArm) {
  const std::string text = R"({"cases": [{"id": "W", "inputs": {"partner": "flat_wall", "E_i": 1e7, "nu_i": 0.3,
      "rho_i": 1000, "r_i": 1e-3, "thickness": 1e-3, "A": 0, "impact_speed": 1, "impact_angle_deg": 30,
      "mu": 0.5, "end_criterion": "overlap", "lever_arm": "contact_point"}}]})";
  try {
    parse_cases(text, "inline");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lever_arm"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("only with partner \"disc\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace drumdem::verification
