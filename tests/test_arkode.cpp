// SUNDIALS ARKODE ERKStep (integrators/arkode_erk.*): accuracy, measured order, failure recovery.
//
// Adaptive mode, default table Zonneveld 4(3), rel_tol 1e-6, abs_tol 1e-9 (scaled by r_min for
// lengths and 1 m/s for speeds), output every t_c/10 (collision_run locates the events with a cubic
// Hermite over each output interval, which alone leaves ~5e-5 relative in t_c and xi_max): every
// public case P1..P8 meets the foundation tolerances (t_c, xi_max 5e-4 relative, e_n 3e-4 absolute,
// e_t and v_s 1e-2), with 600–1100 force evaluations per collision. Measured (tolerance ladder,
// P1, same outputs): e_n error 1.8e-5 at rel_tol 1e-3 (275 force evaluations), 2.9e-6 at 1e-4
// (404), 1.5e-8 at 1e-6 (947); the error is not monotone in rel_tol above 1e-3 (the step sequence
// relative to contact onset changes), so e_n 1e-3 needs rel_tol <= 3e-2 and 1e-4 needs <= 1e-3.
//
// Fixed mode (classical RK4, 4 force evaluations per step), dt = t_c/n, n = 10 ... 160,
// least-squares slopes (verification/convergence.hpp) measured with SUNDIALS 6.4.1:
//   P5 elastic head-on: e_n 5.40, t_c 2.13, xi_max 2.46  (bands [4.5, 6], [1.9, 2.8], [2.2, 2.9])
//   P1 damped head-on:  e_n 1.28, t_c 1.41, xi_max 1.60  (bands [1.1, 1.8], [1.2, 2], [1.3, 2])
// The nominal order 4 is not reached: the Kuwabara–Kono force is non-analytic at contact onset
// (xi^(3/2), and sqrt(xi) xi' for the dashpot; Danby et al. 2013, Comput. Chem. Eng. 58, 211); t_c and xi_max also
// carry the event-location interpolation error. P1 needs n ~ 10 for e_n error 1e-3, n ~ 65 for 1e-4.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "integrators/arkode_erk.hpp"
#include "src/error.hpp"
#include "tests/test_helpers.hpp"
#include "verification/collision_report.hpp"
#include "verification/collision_run.hpp"
#include "verification/convergence.hpp"

namespace drumdem::verification {
namespace {

CollisionOptions adaptive_options() {
  CollisionOptions opt;
  opt.integrator = "arkode";
  opt.steps_per_tc = 10;  // output interval; ARKODE chooses the internal steps
  opt.integrator_options.rel_tol = 1e-6;
  opt.integrator_options.abs_tol = 1e-9;
  return opt;
}

class ArkodePublicCase : public ::testing::TestWithParam<std::string> {};

TEST_P(ArkodePublicCase, AdaptiveMeetsFoundationTolerances) {
  const CollisionCase& c = testing::public_case(GetParam());
  const CollisionOutcome o = run_collision(c, adaptive_options());
  const auto& m = o.measured;
  const auto& r = o.reference;
  std::printf("arkode %s: steps %lu rejected %lu force evaluations %lu, e_n error %.2e, energy residual %.2e\n",
              c.id.c_str(), static_cast<unsigned long>(o.stats.steps),
              static_cast<unsigned long>(o.stats.rejected_steps), static_cast<unsigned long>(o.stats.force_evaluations),
              std::abs(m.at("e_n") - r.at("e_n")), o.energy.residual_relative);
  EXPECT_TRUE(o.integrator.adaptive);
  EXPECT_EQ(o.integrator.nominal_order, 4);
  testing::expect_foundation_tolerances(c, o);
  // Energy residual, measured (rel_tol 1e-6, outputs every t_c/10): elastic P5 4.9e-8, asserted at 5x;
  // worst P2 7.4e-4 (the rest <= 8.2e-5), asserted at 1e-3
  if (c.dissipation_a_s == 0 && c.mu == 0) {
    EXPECT_LT(std::abs(o.energy.residual_relative), 2.5e-7);
  }
  EXPECT_LT(std::abs(o.energy.residual_relative), 1e-3);
  EXPECT_GT(o.stats.steps, 0u);
  EXPECT_GT(o.stats.force_evaluations, 4 * o.stats.steps);
}

INSTANTIATE_TEST_SUITE_P(Foundation, ArkodePublicCase,
                         ::testing::Values("P1", "P2", "P3", "P4", "P5", "P6", "P7", "P8"));

OrderFit fixed_order(const std::string& id, const std::string& output) {
  std::vector<double> dt, err;
  for (double n : {10.0, 20.0, 40.0, 80.0, 160.0}) {
    CollisionOptions opt;
    opt.integrator = "arkode-fixed";
    opt.steps_per_tc = n;
    const CollisionOutcome o = run_collision(testing::public_case(id), opt);
    EXPECT_FALSE(o.integrator.adaptive);
    EXPECT_EQ(o.stats.rejected_steps, 0u);
    EXPECT_EQ(o.stats.force_evaluations, 4 * o.stats.steps + 1);  // RK4 stages + the first f(t0)
    dt.push_back(o.dt_s);
    const double e = output == "e_n" ? std::abs(o.measured.at(output) - o.reference.at(output))
                                     : relative_error(o.measured.at(output), o.reference.at(output));
    err.push_back(e);
  }
  const OrderFit f = fit_order(dt, err);
  std::printf("arkode-fixed %s %-7s measured order %.3f (r^2 %.3f)\n", id.c_str(), output.c_str(), f.order,
              f.r_squared);
  return f;
}

// RK4 at a fixed step, t_c/10 ... t_c/160. Theory (docs/integrators.md "Why no integrator reaches
// its nominal order"): the t^(3/2) Hertz onset limits t_c and xi_max to 2.5 (bands 1.9-2.8 and
// 2.2-2.9 around it: measured 2.40 and 2.50 over the longer ladder of docs/integrators.md, the short
// ladder's fit scatters by ~0.3); e_n of the elastic case is not limited by it and converges above
// the nominal 4 (measured 5.40: the onset errors cancel between onset and end), band 4.5-6.0. Damped:
// the t^(1/2) dashpot onset limits everything to 1.5 (bands 1.1-1.8, 1.2-2.0, 1.3-2.0 around it; the
// e_n error changes sign on this ladder, r^2 0.90).
TEST(ArkodeFixedOrder, ElasticHeadOn) {
  const OrderFit en = fixed_order("P5", "e_n");
  EXPECT_GT(en.order, 4.5);
  EXPECT_LT(en.order, 6.0);
  const OrderFit tc = fixed_order("P5", "t_c");
  EXPECT_GT(tc.order, 1.9);
  EXPECT_LT(tc.order, 2.8);
  const OrderFit xm = fixed_order("P5", "xi_max");
  EXPECT_GT(xm.order, 2.2);
  EXPECT_LT(xm.order, 2.9);
}

TEST(ArkodeFixedOrder, DampedHeadOn) {
  const OrderFit en = fixed_order("P1", "e_n");
  EXPECT_GT(en.order, 1.1);
  EXPECT_LT(en.order, 1.8);
  const OrderFit tc = fixed_order("P1", "t_c");
  EXPECT_GT(tc.order, 1.2);
  EXPECT_LT(tc.order, 2.0);
  const OrderFit xm = fixed_order("P1", "xi_max");
  EXPECT_GT(xm.order, 1.3);
  EXPECT_LT(xm.order, 2.0);
}

// The head-on pair of a case, disc i `gap_m` above disc j and approaching at the impact speed;
// `extra_disc` adds a third disc far away (for the resize test).
System head_on(const CollisionCase& c, double gap_m, bool extra_disc = false, double max_overlap = 0.5) {
  std::vector<Disc> discs = {Disc{0, c.radius_i_m + c.radius_j_m + gap_m, 0, -c.impact_speed_m_s, 0, 0},
                             Disc{0, 0, 0, 0, 0, 1}};
  std::vector<std::uint32_t> species = {0, 1};
  if (extra_disc) {
    discs.push_back(Disc{0.5, 0, 0, 0, 0, 1});
    species.push_back(1);
  }
  PairList pairs;
  pairs.add(0, 1);
  KernelSetup k = collision_setup(c);
  k.contact.max_overlap_fraction = max_overlap;
  return System(ForceKernel(k, species), discs, pairs);
}

double restitution(const System& sys, double v0) {
  const auto s = sys.state().view();
  return (s.vy()[0] - s.vy()[1]) / v0;  // disc i moves up (+y) after the rebound
}

// The right-hand side's overlap check rides on the force pass (issue #14): the watching pass gives
// the rates of evaluate() bit for bit and the measure of max_overlap_fraction() exactly.
TEST(ArkodeOverheads, OverlapMeasuredInTheForcePassIsTheSeparatePass) {
  const CollisionCase& c = testing::public_case("P1");
  System sys = head_on(c, -0.03 * c.radius_i_m);  // overlapping by 3 % of r_i, approaching
  const auto s = sys.state().view();
  Rates plain(s.layout), watched(s.layout);
  sys.evaluate(s, 0.0, plain.view());
  const double worst = sys.evaluate_watching_overlap(s, 0.0, watched.view());
  EXPECT_EQ(plain.buffer(), watched.buffer());
  EXPECT_GT(worst, 0.0);
  EXPECT_EQ(worst, sys.max_overlap_fraction(s, 0.0));
  System apart = head_on(c, 0.1 * c.radius_i_m);
  EXPECT_EQ(apart.evaluate_watching_overlap(apart.state().view(), 0.0, watched.view()), 0.0);
}

TEST(ArkodeRecovery, HugeFirstStepIsRetriedAndTheRunSucceeds) {
  // P1 (xi_max = 4 % of r) in a scene that calls any overlap beyond 10 % of r absurd. One advance of
  // 20 t_c from just before contact with a first trial step of the whole interval (cut by the
  // tunnelling guard to ~2 t_c): its stages put the discs 40 % of r into each other, the right-hand
  // side rejects them, and the integrator restarts from the committed state with smaller steps.
  const CollisionCase& c = testing::public_case("P1");
  const double tc = elastic_duration(c);
  System sys = head_on(c, 0.1 * c.impact_speed_m_s * tc, false, 0.1);
  ArkodeErkSettings set;
  set.options.rel_tol = 1e-7;
  set.options.abs_tol = 1e-10;
  set.first_step_s = 20 * tc;
  ArkodeErk ark(set);
  const StepReport rep = ark.advance(sys, 20 * tc);
  EXPECT_DOUBLE_EQ(rep.t_s, 20 * tc);
  EXPECT_GT(ark.recoveries(), 0u);
  EXPECT_GE(ark.stats().rejected_steps, ark.recoveries());
  EXPECT_GT(rep.internal_steps, 10u);
  EXPECT_EQ(sys.history().touching[0], 0);  // apart again
  const ReferenceResult ref = solve_reference_collision(reference_inputs(c));
  EXPECT_NEAR(restitution(sys, c.impact_speed_m_s), ref.e_n, 1e-5);
  std::printf("recoveries %lu, steps %lu, rejected %lu, e_n error %.2e\n", static_cast<unsigned long>(ark.recoveries()),
              static_cast<unsigned long>(ark.stats().steps), static_cast<unsigned long>(ark.stats().rejected_steps),
              std::abs(restitution(sys, c.impact_speed_m_s) - ref.e_n));
}

TEST(ArkodeRecovery, FixedStepTooLargeIsAnInstability) {
  CollisionCase c = testing::public_case("P1");
  c.impact_speed_m_s = 10.0;
  CollisionOptions opt;
  opt.integrator = "arkode-fixed";
  opt.steps_per_tc = 1.5;
  EXPECT_THROW(run_collision(c, opt), InstabilityError);
}

TEST(ArkodeBookkeeping, StatsResizeAndRebinding) {
  const CollisionCase& c = testing::public_case("P1");
  const double tc = elastic_duration(c), dt = tc / 10;
  auto run = [&](ArkodeErk& ark, System& sys, bool rebuild) {
    const std::uint64_t evals0 = ark.stats().force_evaluations;
    double t = 0;
    for (int k = 1; k <= 40; ++k) {
      if (rebuild && k == 2) {  // a neighbour rebuild before contact: 1 -> 3 pairs, state grows by 2
        PairList p;
        p.add(0, 1);
        p.add(0, 2);
        p.add(1, 2);
        sys.replace_pairs(p);
      }
      ark.advance(sys, dt);
      t += dt;
      EXPECT_EQ(sys.time(), t);  // every advance ends exactly on its stop time
    }
    // every kernel call of this run came from the integrator's right-hand side
    EXPECT_EQ(ark.stats().force_evaluations - evals0, sys.evaluations());
    return restitution(sys, c.impact_speed_m_s);
  };
  ArkodeErkSettings set;
  set.options.rel_tol = 1e-7;
  set.options.abs_tol = 1e-10;
  ArkodeErk fresh(set), reused(set), resized(set);
  const double gap = 2.5 * c.impact_speed_m_s * dt;
  System a = head_on(c, gap, true), b = head_on(c, gap, true), d = head_on(c, gap, true), e = head_on(c, gap, true);
  const double e_fresh = run(fresh, a, false);
  run(reused, b, false);
  EXPECT_EQ(run(reused, d, false), e_fresh);  // a new System starts ARKODE afresh: identical run
  const double e_resized = run(resized, e, true);
  EXPECT_NEAR(e_resized, e_fresh, 1e-6);  // ERKStepResize: same physics, slightly different steps
  EXPECT_GT(reused.stats().steps, fresh.stats().steps);
}

TEST(ArkodeBookkeeping, BadSettingsAreInputErrors) {
  IntegratorOptions o;
  o.rel_tol = 0;
  EXPECT_THROW(make_integrator("arkode", o), InputError);
  o.rel_tol = 1e-6;
  o.abs_tol = -1;
  EXPECT_THROW(make_integrator("arkode", o), InputError);
  auto ark = make_integrator("arkode");
  System sys = head_on(testing::public_case("P1"), 1e-5);
  EXPECT_THROW(ark->advance(sys, 0.0), InputError);
}

}  // namespace
}  // namespace drumdem::verification
