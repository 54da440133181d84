// The force kernel on 2-D collisions: oblique disc–disc contacts whose line of centres turns and
// impacts on the moving drum wall, run by `collide`'s collision run (velocity Verlet at t_c/200)
// and compared with the 2-D reference and with the published values of
// tests/data/public_cases_2d.json (independent solver) and tests/data/reference_cases_2d.json
// (drumdem's own reference). Tolerances are issue #10's: t_c and xi_max 5e-4 relative, e_n 3e-4,
// e_t 2e-3, final velocities 1e-3 of the impact speed, spins 1e-3 of v/r_i.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "tests/collision_tolerances.hpp"
#include "tests/figures.hpp"
#include "tests/test_helpers.hpp"
#include "verification/collision_run.hpp"

namespace drumdem::verification {
namespace {

const CollisionCase& case_of(const std::string& file, const std::string& id) {
  static const auto pub = load_cases(testing::data_path("public_cases_2d.json"));
  static const auto gen = load_cases(testing::data_path("reference_cases_2d.json"));
  for (const auto* set : {&pub, &gen})
    for (const CollisionCase& c : *set)
      if (c.id == id && (file.empty() || (file == "public") == (set == &pub))) return c;
  throw std::runtime_error("no case " + id);
}

void print_errors(const CollisionCase& c, const CollisionOutcome& o) {
  const auto& m = o.measured;
  const auto& r = o.reference;
  const double v = c.impact_speed_m_s, w = v / c.radius_i_m;
  double dv = 0, dw = 0;
  for (const char* k : {"v_i_final_x", "v_i_final_y", "v_j_final_x", "v_j_final_y"})
    if (r.count(k)) dv = std::max(dv, std::abs(m.at(k) - r.at(k)) / v);
  for (const char* k : {"omega_i_final", "omega_j_final"})
    if (r.count(k)) dw = std::max(dw, std::abs(m.at(k) - r.at(k)) / w);
  std::printf("[ kernel 2-D ] %-3s t_c %.1e xi_max %.1e e_n %.1e e_t %.1e v %.1e omega %.1e energy %.1e\n",
              c.id.c_str(), std::abs(m.at("t_c") / r.at("t_c") - 1), std::abs(m.at("xi_max") / r.at("xi_max") - 1),
              std::abs(m.at("e_n") - r.at("e_n")), r.count("e_t") ? std::abs(m.at("e_t") - r.at("e_t")) : 0.0, dv, dw,
              o.energy.residual_relative);
}

class Kernel2d : public ::testing::TestWithParam<std::string> {};

TEST_P(Kernel2d, VerletMatchesTheReferenceAndThePublishedValues) {
  const CollisionCase& c = case_of("", GetParam());
  const CollisionOutcome o = run_collision(c, CollisionOptions{});
  print_errors(c, o);
  expect_2d_tolerances(c, o.measured, o.reference, "2-D reference");
  expect_2d_tolerances(c, o.measured, o.published, "published values");
  if (c.partner == Partner::concave_wall && c.drum_omega_rad_s != 0) {  // the turning wall's work, as booked
    EXPECT_LT(std::abs(o.measured.at("wall_work_J") / o.reference.at("wall_work_J") - 1), 1e-3);
  } else if (c.partner == Partner::concave_wall) {
    EXPECT_EQ(o.measured.at("wall_work_J"), 0.0);
  }
  EXPECT_LT(std::abs(o.energy.residual_relative), kCollisionEnergyResidualAtTc200);
  if (c.partner == Partner::disc) {
    EXPECT_LT(*o.linear_momentum_error, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Public2d, Kernel2d, ::testing::Values("Q1", "Q2", "Q3", "Q4", "Q5", "LQ2", "LQ5"));
INSTANTIATE_TEST_SUITE_P(Generated2d, Kernel2d, ::testing::Values("R1", "R2", "R3", "R4", "R5", "R6", "R7"));

// The touch is at t = 0 for any step and any flight before it. Flights of 2.5, 3.5 and 10.5 steps
// put the same step grid around the touch: the outputs agree to round-off. The located onset sits at
// 0 to the interpolant's accuracy, and the tolerances hold at t_c/200 and t_c/400.
TEST(Kernel2d, StartGeometryDoesNotDependOnTheStep) {
  const CollisionCase& c = case_of("public", "Q1");
  std::map<std::string, double> first;
  for (const double flight : {2.5, 3.5, 10.5}) {
    CollisionOptions opt;
    opt.flight_steps = flight;
    const CollisionOutcome o = run_collision(c, opt);
    if (first.empty()) first = o.measured;
    for (const char* k : {"t_c", "xi_max", "e_n", "e_t", "v_i_final_x", "omega_i_final", "line_of_centres_turn_rad"})
      EXPECT_NEAR(o.measured.at(k), first.at(k), 1e-9 * std::abs(first.at(k))) << k << ", flight " << flight;
  }
  for (const double n : {200.0, 400.0}) {
    CollisionOptions opt;
    opt.steps_per_tc = n;
    const CollisionOutcome o = run_collision(c, opt);
    SCOPED_TRACE(std::to_string(n) + " steps per t_c");
    expect_2d_tolerances(c, o.measured, o.reference, "2-D reference");
    EXPECT_LT(std::abs(o.measured.at("t_start")), 1e-5 * o.dt_s);
  }
  CollisionOptions bad;
  bad.flight_steps = -1;
  EXPECT_THROW(run_collision(c, bad), InputError);
}

// Where in a step the contact begins: Verlet's trapezoid update of the spring integrated the slip
// over the whole onset step, s dt / 2, while the pair touched only for a part f of it (true spring
// s f dt), an error s dt (1/2 - f), first order, that the truncation removes only when the contact
// starts sliding. With a touch on a step boundary (flight 0, f = 1) Q1's e_t missed issue #10's 2e-3
// at t_c/200 (4.35e-3, 2.22e-3 at t_c/400: 0.87/n), Q2's spin by 2x, R1's e_t (3.9e-3). The kernel
// now starts a contact with the slip over the time in contact, tau = xi/V_n (pair::onset_spring,
// src/pair_evaluator.hpp): asserted, every 2-D tolerance at every onset phase at t_c/200 on the three
// cases that missed, and an observed order of the worst e_t error over the phases >= 1.8 between
// t_c/200 and t_c/400 (the measured numbers are printed: 2.27, 2.25, 2.01). Theory: 2, the spring's
// error at onset being O(dt^2) (pair::onset_spring) and Verlet's second order elsewhere; the lower
// side 0.2 below it for the two-step estimate's scatter, the upper side open because the worst phase
// may change between the steps.
TEST(Kernel2d, OnsetPhaseErrorOfTheSpringIsSecondOrder) {
  for (const char* id : {"Q1", "Q2", "R1"}) {
    const CollisionCase& c = case_of("", id);
    double worst[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      const double n = k == 0 ? 200.0 : 400.0;
      for (const double flight : {0.0, 0.25, 0.5, 0.75}) {
        CollisionOptions opt;
        opt.steps_per_tc = n;
        opt.flight_steps = flight;
        const CollisionOutcome o = run_collision(c, opt);
        worst[k] = std::max(worst[k], std::abs(o.measured.at("e_t") - o.reference.at("e_t")));
        if (k == 0) {
          SCOPED_TRACE("flight " + std::to_string(flight) + " steps at t_c/200");
          expect_2d_tolerances(c, o.measured, o.reference, "2-D reference");
        }
      }
    }
    const double order = std::log2(worst[0] / worst[1]);
    std::printf(
        "[ kernel 2-D ] %s: largest e_t error over the onset phase %.2e at t_c/200, %.2e at t_c/400 "
        "(order %.2f; issue #10: 2e-3)\n",
        id, worst[0], worst[1], order);
    testing::record_figure(std::string(id) + ".e_t_error_tc200", worst[0]);
    testing::record_figure(std::string(id) + ".e_t_error_tc400", worst[1]);
    testing::record_figure(std::string(id) + ".order", order);
    EXPECT_LT(worst[0], 2e-3) << id;
    EXPECT_GE(order, 1.8) << id;
  }
}

// The wall as a particle of diameter D (drum.wall_geometry = "convex_particle") against the concave
// wall, head-on and elastic on Q4's drum (R = 0.1 m) with its disc (r = 1.5 mm). Only R_eff changes:
// r R/(R + r) against r R/(R - r). Hertz (docs/model.md §2): k_n = (4/3) Y_eff R_eff^{1/2},
// t_c = C (m/k_n)^{2/5} v^{-1/5} and xi_max = (5 m v^2/(4 k_n))^{2/5}, so both scale as
// k_n^{-2/5} = R_eff^{-1/5} (the peak force k_n xi_max^{3/2} as k_n^{2/5} = R_eff^{1/5}):
//   t_c(convex)/t_c(concave) = xi_max(convex)/xi_max(concave) = ((R + r)/(R - r))^{1/5}
//                            = (101.5/98.5)^{1/5} = 1.0060185,
// a 6.0e-3 effect, met by the kernel (t_c/200; measured to 1e-7) within 1e-4 and by the 2-D
// reference within 1e-9; damped, oblique and on the turning wall (Q4, Q5) the particle reading
// meets the 2-D tolerances against its reference.
TEST(Kernel2d, TheWallAsAParticleScalesTheContactAsHertzSays) {
  CollisionCase c = case_of("public", "Q4");  // a drum-wall case; made head-on, elastic, wall at rest
  c.impact_angle_deg = 0;
  c.omega0_rad_s = 0;
  c.drum_omega_rad_s = 0;
  c.dissipation_a_s = 0;
  c.published.clear();
  ASSERT_EQ(c.partner, Partner::concave_wall);
  const double r = c.radius_i_m, R = c.drum_radius_m;
  const double expected = std::pow((R + r) / (R - r), 0.2);
  CollisionCase convex = c;
  convex.wall_geometry = WallGeometry::convex_particle;
  const CollisionOutcome a = run_collision(c, CollisionOptions{}), b = run_collision(convex, CollisionOptions{});
  std::printf("[ kernel 2-D ] wall as a particle / concave: t_c %.7f, xi_max %.7f (Hertz %.7f)\n",
              b.measured.at("t_c") / a.measured.at("t_c"), b.measured.at("xi_max") / a.measured.at("xi_max"), expected);
  testing::record_figure("t_c_ratio", b.measured.at("t_c") / a.measured.at("t_c"));
  testing::record_figure("xi_max_ratio", b.measured.at("xi_max") / a.measured.at("xi_max"));
  testing::record_figure("hertz_ratio", expected);
  EXPECT_NEAR(b.measured.at("t_c") / a.measured.at("t_c"), expected, 1e-4);
  EXPECT_NEAR(b.measured.at("xi_max") / a.measured.at("xi_max"), expected, 1e-4);
  EXPECT_NEAR(b.reference.at("t_c") / a.reference.at("t_c"), expected, 1e-9);
  EXPECT_NEAR(b.reference.at("xi_max") / a.reference.at("xi_max"), expected, 1e-9);
  EXPECT_GT(std::abs(b.measured.at("t_c") / a.measured.at("t_c") - 1), 3e-3);   // the options do differ
  for (CollisionCase d : {case_of("public", "Q4"), case_of("public", "Q5")}) {  // damped, oblique, turning wall
    d.wall_geometry = WallGeometry::convex_particle;
    d.published.clear();
    const CollisionOutcome o = run_collision(d, CollisionOptions{});
    expect_2d_tolerances(d, o.measured, o.reference, "2-D reference (wall as a particle)");
    EXPECT_LT(std::abs(o.measured.at("wall_work_J") / o.reference.at("wall_work_J") - 1), 1e-3);
  }
}

// The fixed-normal reference is not good enough for these cases: what collide now reports.
TEST(Kernel2d, TheFixedNormalReferenceMissesTheTurningNormal) {
  const CollisionOutcome o = run_collision(case_of("public", "Q1"), CollisionOptions{});
  const double kernel_error = std::abs(o.measured.at("e_n") - o.reference.at("e_n"));
  const double fixed_error = std::abs(o.measured.at("e_n") - o.fixed_normal.at("e_n"));
  EXPECT_LT(kernel_error, 3e-4);
  EXPECT_GT(fixed_error, 10 * 3e-4);
}

}  // namespace
}  // namespace drumdem::verification

namespace drumdem::verification {
namespace {

// The case-file keys of the 2-D cases are checked like the others: the key, the value, what is allowed.
TEST(Cases2d, BadKeysAreNamed) {
  const std::string disc = R"({"cases": [{"id": "X", "inputs": {"partner": "disc", "E_i": 1e7, "nu_i": 0.3,
      "rho_i": 1000, "rho_j": 1000, "r_i": 0.001, "r_j": 0.001, "thickness": 0.001, "A": 0,
      "impact_speed": 1, "end_criterion": "overlap", )";
  const std::string wall = R"({"cases": [{"id": "X", "inputs": {"partner": "concave_wall", "E_i": 1e7, "nu_i": 0.3,
      "rho_i": 1000, "r_i": 0.001, "thickness": 0.001, "A": 0, "impact_speed": 1, "end_criterion": "overlap", )";
  auto message = [](const std::string& text) { return testing::input_error([&] { parse_cases(text, "test"); }); };
  // tangential_law: both laws accepted (and run by the kernel, Kernel2d above), a third refused
  for (const char* law : {"truncated", "untruncated"}) {
    EXPECT_EQ(message(disc + R"("tangential_law": ")" + law + R"("}}]})"), "") << law;
    const auto cases = parse_cases(disc + R"("tangential_law": ")" + law + R"("}}]})", "test");
    EXPECT_STREQ(to_string(cases.at(0).tangential_law), law);
  }
  std::string m = message(disc + R"("tangential_law": "sticky"}}]})");
  EXPECT_NE(m.find("tangential_law"), std::string::npos) << m;
  EXPECT_NE(m.find("sticky"), std::string::npos) << m;
  EXPECT_NE(m.find("\"truncated\""), std::string::npos) << m;
  EXPECT_NE(m.find("\"untruncated\""), std::string::npos) << m;
  // wall_geometry: the drum wall's, both values accepted there, a third refused, not on a disc
  for (const char* geometry : {"concave", "convex_particle"})
    EXPECT_EQ(message(wall + R"("wall_geometry": ")" + geometry + R"("}}]})"), "") << geometry;
  m = message(wall + R"("wall_geometry": "flat"}}]})");
  EXPECT_NE(m.find("wall_geometry"), std::string::npos) << m;
  EXPECT_NE(m.find("flat"), std::string::npos) << m;
  EXPECT_NE(m.find("\"concave\""), std::string::npos) << m;
  EXPECT_NE(m.find("\"convex_particle\""), std::string::npos) << m;
  m = message(disc + R"("wall_geometry": "convex_particle"}}]})");
  EXPECT_NE(m.find("wall_geometry"), std::string::npos) << m;
  EXPECT_NE(m.find("concave_wall"), std::string::npos) << m;
  m = message(disc + R"("drum_omega_rad_s": 15}}]})");
  EXPECT_NE(m.find("drum_omega_rad_s"), std::string::npos) << m;
  EXPECT_NE(m.find("concave_wall"), std::string::npos) << m;
  m = message(wall + R"("omega0_j": 10}}]})");
  EXPECT_NE(m.find("omega0_j"), std::string::npos) << m;
  EXPECT_NE(m.find("disc"), std::string::npos) << m;
  EXPECT_EQ(message(wall + R"("drum_omega_rad_s": -15.7, "tangential_law": "untruncated"}}]})"), "");
}

}  // namespace
}  // namespace drumdem::verification
