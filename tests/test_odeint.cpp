// Boost.Odeint steppers (integrators/odeint_steppers.hpp): measured orders, public cases, adapter.
//
// Measured (least-squares slope over t_c/25 ... t_c/1600, fit_order), relative errors against the
// built-in reference. The bands asserted below are around the orders theory gives, 2.5 where the
// t^(3/2) Hertz onset limits (P5), 1.5 for the t^(1/2) dashpot onset (P1, P2), and 1 for odeint-rkn
// with a velocity-dependent force (its Euler kicks), each +- the fit's scatter (0.2-0.3) over this ladder:
//   odeint-rkn (SB3A, nominal 4)         P5 elastic: t_c 2.40, xi_max 2.50 (e_n at round-off, 1e-11)
//                                        P1, P2 damped: t_c 1.01, xi_max 0.93  -> ORDER ONE: the dashpot
//                                        makes g depend on p and each kick is an explicit Euler step
//                                        (header comment of odeint_steppers.hpp)
//   odeint-adaptive, fixed_step (dopri5) P5: t_c 2.56, xi_max 2.50, e_n 2.50
//                                        P1, P2: t_c 1.62, xi_max 1.60
//   Both are limited by the non-analytic contact onset (xi^(3/2) force, sqrt(xi) dashpot; Danby et al. 2013),
//   not by their nominal order.
//   odeint-adaptive (controlled): on P1 with outputs every t_c/20, |e_n error| ~ 2 rel_tol for
//   rel_tol = 1e-6 ... 1e-9 (abs_tol = 1e-4 rel_tol [m]); t_c and xi_max are then limited by the
//   cubic Hermite event location between outputs (~4e-6 at t_c/20, ~2e-7 at t_c/50), not the stepper.
// Public cases P1..P8 reach the foundation tolerances (t_c, xi_max 5e-4 relative, e_n 3e-4, e_t and
// v_s_final/v_s0 1e-2, xi_end 1e-3) with odeint-rkn at t_c/400 (worst: e_t error 3.5e-3, P7) and with
// odeint-adaptive at its defaults (rel_tol 1e-6, abs_tol 1e-10 m) and outputs every t_c/50.
// The energy budget (friction booked as the tangential force's work by the trapezoid rule, docs/model.md
// "Energy and momentum budgets"): worst over P1..P8 odeint-rkn 2.8e-4 (P7, t_c/400; its Euler-type
// kicks of the (zeta, v) spring oscillator), odeint-adaptive 1.5e-4 (P1, t_c/50); asserted at 1.4e-3,
// 5x the worst. Booked at the truncations it was -1.1e-3 (adaptive, P7): first order in the number of
// accepted steps. Elastic P5: odeint-rkn 8.6e-12, odeint-adaptive 3.1e-6, asserted at 1e-5.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "integrators/odeint_steppers.hpp"
#include "src/error.hpp"
#include "tests/test_helpers.hpp"
#include "verification/collision_report.hpp"
#include "verification/collision_run.hpp"
#include "verification/convergence.hpp"

namespace drumdem::verification {
namespace {

double error_of(const CollisionOutcome& o, const std::string& output) {
  const double m = o.measured.at(output), r = o.reference.at(output);
  return output == "e_n" ? std::abs(m - r) : relative_error(m, r);
}

struct Ladder {
  std::vector<double> dt;
  std::map<std::string, std::vector<double>> error;
};

Ladder run_ladder(const std::string& integrator, const std::string& id, bool fixed_step = false) {
  Ladder l;
  for (double n : {25.0, 50.0, 100.0, 200.0, 400.0, 800.0, 1600.0}) {
    CollisionOptions opt;
    opt.integrator = integrator;
    opt.steps_per_tc = n;
    opt.integrator_options.fixed_step = fixed_step;
    const CollisionOutcome o = run_collision(testing::public_case(id), opt);
    l.dt.push_back(o.dt_s);
    for (const char* k : {"t_c", "xi_max", "e_n"}) l.error[k].push_back(error_of(o, k));
  }
  return l;
}

double order(const Ladder& l, const std::string& integrator, const std::string& id, const std::string& output) {
  const OrderFit f = fit_order(l.dt, l.error.at(output));
  std::printf("%s %s %-7s measured order %.3f (r^2 %.3f)\n", integrator.c_str(), id.c_str(), output.c_str(), f.order,
              f.r_squared);
  return f.order;
}

TEST(OdeintRknOrder, ElasticHeadOnIsLimitedByTheContactOnset) {
  const Ladder l = run_ladder("odeint-rkn", "P5");
  const double tc = order(l, "odeint-rkn", "P5", "t_c"), xm = order(l, "odeint-rkn", "P5", "xi_max");
  EXPECT_GT(tc, 2.2);
  EXPECT_LT(tc, 2.7);
  EXPECT_GT(xm, 2.3);
  EXPECT_LT(xm, 2.7);
  for (double e : l.error.at("e_n")) EXPECT_LT(e, 1e-7);  // symplectic: the rebound speed to ~1e-11
}

TEST(OdeintRknOrder, DampedHeadOnIsFirstOrder) {
  for (const char* id : {"P1", "P2"}) {
    const Ladder l = run_ladder("odeint-rkn", id);
    const double tc = order(l, "odeint-rkn", id, "t_c"), xm = order(l, "odeint-rkn", id, "xi_max");
    EXPECT_GT(tc, 0.9);
    EXPECT_LT(tc, 1.15);
    EXPECT_GT(xm, 0.85);
    EXPECT_LT(xm, 1.1);
    // e_n converges irregularly (its error changes sign); bound it instead.
    for (std::size_t k = 0; k < l.dt.size(); ++k) EXPECT_LT(l.error.at("e_n")[k], k >= 3 ? 1e-5 : 2e-4);
  }
}

TEST(OdeintDopri5FixedStepOrder, HeadOn) {
  const Ladder p5 = run_ladder("odeint-adaptive", "P5", true);
  for (const char* k : {"t_c", "xi_max", "e_n"}) {
    const double o = order(p5, "odeint-dopri5-fixed", "P5", k);
    EXPECT_GT(o, 2.3);
    EXPECT_LT(o, 2.8);
  }
  for (const char* id : {"P1", "P2"}) {
    const Ladder l = run_ladder("odeint-adaptive", id, true);
    for (const char* k : {"t_c", "xi_max"}) {
      const double o = order(l, "odeint-dopri5-fixed", id, k);
      EXPECT_GT(o, 1.45);
      EXPECT_LT(o, 1.8);
    }
  }
}

CollisionOutcome adaptive_run(const std::string& id, double rel_tol, double steps_per_tc) {
  CollisionOptions opt;
  opt.integrator = "odeint-adaptive";
  opt.steps_per_tc = steps_per_tc;
  opt.integrator_options.rel_tol = rel_tol;
  opt.integrator_options.abs_tol = 1e-4 * rel_tol;
  return run_collision(testing::public_case(id), opt);
}

TEST(OdeintAdaptive, RestitutionErrorFollowsTheTolerance) {
  std::vector<CollisionOutcome> runs;
  for (double tol : {1e-6, 1e-7, 1e-8, 1e-9}) {
    runs.push_back(adaptive_run("P1", tol, 20));
    const CollisionOutcome& o = runs.back();
    std::printf("odeint-adaptive P1 rel_tol %.0e: e_n error %.2e, %llu steps, %llu rejected, %llu evaluations\n", tol,
                error_of(o, "e_n"), static_cast<unsigned long long>(o.stats.steps),
                static_cast<unsigned long long>(o.stats.rejected_steps),
                static_cast<unsigned long long>(o.stats.force_evaluations));
    EXPECT_LT(error_of(o, "e_n"), 5 * tol);
  }
  EXPECT_LT(error_of(runs.back(), "e_n"), 1e-2 * error_of(runs.front(), "e_n"));
  EXPECT_GT(runs.back().stats.steps, 2 * runs.front().stats.steps);  // tighter: more internal steps
  EXPECT_GT(runs.back().stats.rejected_steps, 0u);                   // the onset is found by rejections
}

TEST(OdeintAdaptive, CostPerTryIsSixEvaluations) {
  // dopri5 is FSAL: 6 new stages per try, plus 1 at start-up and 1 after each commit that rewrote
  // the state (none in a frictionless head-on case).
  const CollisionOutcome o = adaptive_run("P1", 1e-8, 20);
  const std::uint64_t tries = o.stats.steps + o.stats.rejected_steps;
  EXPECT_EQ(o.stats.force_evaluations, 6 * tries + 1);
}

class OdeintPublicCase : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(OdeintPublicCase, MatchesTheReference) {
  const auto& [integrator, id] = GetParam();
  const CollisionCase& c = testing::public_case(id);
  CollisionOptions opt;
  opt.integrator = integrator;
  opt.steps_per_tc = integrator == "odeint-rkn" ? 400 : 50;
  const CollisionOutcome o = run_collision(c, opt);
  const auto& m = o.measured;
  const auto& r = o.reference;
  testing::expect_foundation_tolerances(c, o);
  if (c.dissipation_a_s == 0 && c.mu == 0) {
    EXPECT_LT(std::abs(o.energy.residual_relative), 1e-5);
  }
  EXPECT_LT(std::abs(o.energy.residual_relative), 1.4e-3);  // see the header comment
  if (integrator == "odeint-rkn") {
    EXPECT_EQ(o.stats.steps, o.steps);  // one step per advance
  } else {
    EXPECT_GE(o.stats.steps, o.steps);  // internal steps
  }
  std::printf(
      "%s %s: t_c %.1e xi_max %.1e e_n %.1e e_t %.1e energy %.1e; %llu steps, %llu rejected, %llu evaluations\n",
      integrator.c_str(), id.c_str(), relative_error(m.at("t_c"), r.at("t_c")),
      relative_error(m.at("xi_max"), r.at("xi_max")), std::abs(m.at("e_n") - r.at("e_n")),
      o.tangential ? std::abs(m.at("e_t") - r.at("e_t")) : 0.0, o.energy.residual_relative,
      static_cast<unsigned long long>(o.stats.steps), static_cast<unsigned long long>(o.stats.rejected_steps),
      static_cast<unsigned long long>(o.stats.force_evaluations));
}

INSTANTIATE_TEST_SUITE_P(Foundation, OdeintPublicCase,
                         ::testing::Combine(::testing::Values("odeint-rkn", "odeint-adaptive"),
                                            ::testing::Values("P1", "P2", "P3", "P4", "P5", "P6", "P7", "P8")));

// ---- the adapter on a System driven directly -------------------------------------------------

// The P1 pair 1 um apart, closing at 1 m/s; with `spectator`, a third disc 1 cm away at rest.
System head_on_pair(double gap_m, bool spectator = false) {
  const CollisionCase& c = testing::public_case("P1");
  std::vector<Disc> discs{Disc{0, c.radius_i_m + c.radius_j_m + gap_m, 0, -c.impact_speed_m_s, 0, 0},
                          Disc{0, 0, 0, 0, 0, 1}};
  std::vector<std::uint32_t> species{0, 1};
  if (spectator) {
    discs.push_back(Disc{1e-2, 0, 0, 0, 0, 1});
    species.push_back(1);
  }
  PairList pairs;
  pairs.add(0, 1);
  return System(ForceKernel(collision_setup(c), species), discs, pairs);
}

TEST(OdeintAdaptive, EveryAcceptedStepIsCommittedAndTheOutputTimeIsExact) {
  System sys = head_on_pair(1e-6);
  auto integ = make_integrator("odeint-adaptive");
  const double dt = 2e-6;
  for (int k = 0; k < 20; ++k) {
    const double t_end = sys.time() + dt;
    const StepReport r = integ->advance(sys, dt);
    EXPECT_EQ(sys.time(), t_end);
    EXPECT_EQ(r.t_s, t_end);
  }
  EXPECT_EQ(sys.steps(), integ->stats().steps);  // System::steps() counts commits
  EXPECT_GT(integ->stats().steps, 20u);          // the contact needed internal steps
}

TEST(OdeintAdaptive, FixedStepTakesOneStepPerAdvance) {
  System sys = head_on_pair(1e-6);
  IntegratorOptions o;
  o.fixed_step = true;
  auto integ = make_integrator("odeint-adaptive", o);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(integ->advance(sys, 1e-6).internal_steps, 1u);
  EXPECT_EQ(integ->stats().steps, 10u);
  EXPECT_FALSE(integ->info().adaptive);
}

TEST(OdeintAdaptive, BadTolerancesAreRejected) {
  IntegratorOptions o;
  o.rel_tol = 0;
  EXPECT_THROW(make_integrator("odeint-adaptive", o), InputError);
  o.rel_tol = 1e-6;
  o.abs_tol = -1;
  EXPECT_THROW(make_integrator("odeint-adaptive", o), InputError);
}

TEST(OdeintRkn, FiveForceEvaluationsPerStep) {
  System sys = head_on_pair(1e-6);
  auto integ = make_integrator("odeint-rkn");
  for (int k = 0; k < 10; ++k) integ->advance(sys, 1e-7);
  EXPECT_EQ(integ->stats().steps, 10u);
  EXPECT_EQ(integ->stats().force_evaluations, 50u);  // 6 stages, b_5 = 0 skipped
  EXPECT_EQ(sys.evaluations(), 50u);
  EXPECT_EQ(sys.steps(), 10u);
}

// A new pair list (neighbour rebuild) changes the state length: both steppers rebuild and continue,
// and the RKN (no state carried between steps) then agrees bitwise with a fresh integrator.
TEST(OdeintSteppers, FollowAnEpochChange) {
  for (const char* name : {"odeint-rkn", "odeint-adaptive"}) {
    System a = head_on_pair(1e-6, true);
    auto integ = make_integrator(name);
    for (int k = 0; k < 5; ++k) integ->advance(a, 1e-7);
    PairList more;
    more.add(0, 1);
    more.add(1, 2);  // the spectator: one more pair, never touching
    a.replace_pairs(more);
    System b = a;  // same state, history and epoch
    auto fresh = make_integrator(name);
    for (int k = 0; k < 40; ++k) {
      integ->advance(a, 1e-7);
      fresh->advance(b, 1e-7);
    }
    ASSERT_EQ(a.state().layout().pairs, 2u);
    const auto& ya = a.state().buffer();
    const auto& yb = b.state().buffer();
    for (std::size_t i = 0; i < ya.size(); ++i) {
      if (std::string(name) == "odeint-rkn") {
        EXPECT_EQ(ya[i], yb[i]) << name << " component " << i;
      } else {
        EXPECT_NEAR(ya[i], yb[i], 1e-6 * (std::abs(yb[i]) + 1e-6)) << name << " component " << i;
      }
    }
  }
}

TEST(OdeintAdapter, PositionsAreJudgedAgainstTheirDisplacement) {
  // Component 0 is a position 1 m from the origin, component 1 a velocity of 1 m/s; same error 1e-9.
  const odeint_adapter::LayoutErrorChecker check(1e-10, 1e-6, 1);
  const std::vector<double> x{1.0, 1.0}, dxdt{0.0, 0.0};
  std::vector<double> err{1e-9, 1e-9};
  boost::numeric::odeint::range_algebra algebra;
  EXPECT_NEAR(check.error(algebra, x, dxdt, err, 1e-6), 10.0, 1e-9);  // 1e-9 / abs_tol: |x| ignored
  err = {0.0, 1e-9};
  EXPECT_NEAR(check.error(algebra, x, dxdt, err, 1e-6), 1e-9 / (1e-10 + 1e-6), 1e-12);
  err = {std::nan(""), 0.0};
  EXPECT_TRUE(std::isinf(check.error(algebra, x, dxdt, err, 1e-6)));
}

}  // namespace
}  // namespace drumdem::verification
