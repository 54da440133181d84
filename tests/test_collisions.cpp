// The public reference cases as real two-body simulations with velocity Verlet at t_c/200.
// Tolerances: the foundation issue's (test_helpers.hpp: head-on t_c and xi_max 5e-4 relative, e_n
// 3e-4 absolute; oblique e_t and v_s_final/v_s0 1e-2; linear momentum 1e-12 in disc–disc cases), and
// issue #10's tighter ones on the same cases (tests/collision_tolerances.hpp: e_t 2e-3, final
// velocities 1e-3 of the impact speed, spins 1e-3 of v/r_i). Energy: kCollisionEnergyResidualAtTc200
// of collision_tolerances.hpp (5x the measured worst); the elastic head-on P5 closes to 1.3e-8 (measured), asserted at
// 5e-8.
#include <gtest/gtest.h>

#include <cmath>

#include "src/error.hpp"
#include "tests/collision_tolerances.hpp"
#include "tests/test_helpers.hpp"
#include "verification/collision_report.hpp"
#include "verification/collision_run.hpp"

namespace drumdem::verification {
namespace {

class PublicCase : public ::testing::TestWithParam<std::string> {};

TEST_P(PublicCase, VerletMatchesTheReference) {
  const CollisionCase& c = testing::public_case(GetParam());
  const CollisionOutcome o = run_collision(c, CollisionOptions{});
  testing::expect_foundation_tolerances(c, o);
  expect_2d_tolerances(c, o.measured, o.reference, "2-D reference");
  const auto& m = o.measured;
  if (c.dissipation_a_s == 0 && c.mu == 0) {
    EXPECT_LT(std::abs(o.energy.residual_relative), 5e-8);  // measured 1.3e-8 (P5)
  }
  // Every dissipated joule is booked: the budget closes to the integrator's accuracy.
  EXPECT_LT(std::abs(o.energy.residual_relative), kCollisionEnergyResidualAtTc200);
  // Not quantised to dt: the interpolated contact time differs from a whole number of steps.
  EXPECT_GT(std::abs(m.at("t_c") / o.dt_s - std::round(m.at("t_c") / o.dt_s)), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Foundation, PublicCase, ::testing::Values("P1", "P2", "P3", "P4", "P5", "P6", "P7", "P8"));

TEST(Collisions, ElasticHeadOnMatchesClosedForms) {
  const CollisionCase& c = testing::public_case("P5");
  const CollisionOutcome o = run_collision(c, CollisionOptions{});
  EXPECT_LT(relative_error(o.reference.at("t_c"), o.reference.at("t_hertz_elastic")), 1e-12);
  EXPECT_LT(relative_error(o.reference.at("xi_max"), o.reference.at("xi_max_hertz")), 1e-12);
  // After an elastic head-on contact the only energy error is that of the rebound speed: the budget
  // shows (m_eff / m_i)(e_n^2 - 1) of the initial kinetic energy m_i v^2 / 2 (measured 1.3e-8).
  const double m_i = c.density_i_kg_m3 * c.radius_i_m * c.radius_i_m,
               m_j = c.density_j_kg_m3 * c.radius_j_m * c.radius_j_m;
  const double e = o.measured.at("e_n");
  EXPECT_NEAR(o.energy.residual_relative, m_j / (m_i + m_j) * (e * e - 1), 1e-12);
  EXPECT_LT(std::abs(o.energy.residual_relative), 5e-8);
}

TEST(Collisions, RestitutionInputSolvesForA) {
  // The P1 pair given by e = 0.9 at 1 m/s instead of A: the run then rebounds with e ≈ 0.9.
  CollisionCase c = testing::public_case("P1");
  c.dissipation_a_s = dissipation_for_restitution(c, 0.9, 1.0);
  EXPECT_GT(c.dissipation_a_s, 2e-6);  // more dissipative than P1 (e = 0.916)
  const CollisionOutcome o = run_collision(c, CollisionOptions{});
  EXPECT_NEAR(o.reference.at("e_n"), 0.9, 1e-9);
  EXPECT_NEAR(o.measured.at("e_n"), 0.9, 3e-4);
}

TEST(Collisions, BadStepIsRejected) {
  CollisionOptions opt;
  opt.dt_s = 0.0;
  EXPECT_THROW(run_collision(testing::public_case("P1"), opt), InputError);
  opt.dt_s = -1e-7;
  EXPECT_THROW(run_collision(testing::public_case("P1"), opt), InputError);
}

TEST(Collisions, HugeStepIsDetectedAsInstability) {
  // A 10 m/s impact of soft discs (xi_max ~ 25 % of r) with dt ~ t_c: the first step already
  // drives the discs deep into each other.
  CollisionCase c = testing::public_case("P1");
  c.impact_speed_m_s = 10.0;
  CollisionOptions opt;
  opt.steps_per_tc = 1.5;
  try {
    run_collision(c, opt);
    FAIL() << "no instability reported";
  } catch (const InstabilityError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("t_c"), std::string::npos) << what;     // names the step against t_c
    EXPECT_NE(what.find("disc 0"), std::string::npos) << what;  // and the pair
  }
}

}  // namespace
}  // namespace drumdem::verification
