// Gear predictor–corrector (integrators/gear.hpp), 5 and 6 values. Bands established by measurement
// (the numbers in brackets are what was measured when the bands were set):
//  smooth, velocity-dependent forces (a disc rocking on a wall in permanent damped Hertz contact with
//   a sticking tangential spring), errors at t = 1 ms against gear6 at 25600 steps, ladders of
//   200..1600 (gear5) and 100..800 (gear6) steps: gear5 order 4 in y, vx, zeta [4.04 3.87 4.00];
//   gear6 order 5 or more [5.57 5.06 5.60].
//   This needs the consistent start (r3, r4 from central differences); with r3 = r4 = 0 both fall to
//   order 2, the start-up error of the damped problem.
//  elastic head-on collision P5, ladder t_c/25 .. t_c/1600: t_c, xi_max, e_n at order 2.5
//   [gear5 2.38 2.45 2.45, gear6 2.53 2.50 2.50]: the t^(3/2) onset of the Hertz force perturbs the
//   Nordsieck values by O(dt^3.5) and v = r1/dt turns that into O(dt^2.5).
//  damped head-on P1: t_c, xi_max at order 1.5 [1.52 1.56 / 1.57 1.58] (the t^(1/2) onset of the
//   dashpot; Danby et al. 2013, Comput. Chem. Eng. 58, 211); e_n at 1.0-2.0 only [1.32 / 1.17]: its error changes sign
//   near t_c/50.
//  public cases P1..P8 at t_c/50 (gear5 and gear6): the foundation tolerances, t_c and xi_max 5e-4
//   relative, e_n 3e-4 absolute, e_t and v_s_final/v_s0 1e-2, xi_end 1e-3 relative, linear momentum
//   1e-12; the energy budget closes to 7e-4, 5x the worst measured [gear6 P6 1.4e-4; P7 1.3e-4 / 9.9e-5
//   since friction is booked by its work, docs/model.md "Energy and momentum budgets"; 9.3e-4 when it
//   was booked at the truncations]; Gear is not symplectic, so the elastic P5 residual is 3e-5 at
//   t_c/50 [3.1e-5 / 5.6e-5] rather than Verlet's 1e-8 (asserted 1e-4, 1.8x).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "integrators/factories.hpp"
#include "src/error.hpp"
#include "src/system.hpp"
#include "tests/test_helpers.hpp"
#include "verification/collision_report.hpp"
#include "verification/collision_run.hpp"
#include "verification/convergence.hpp"

namespace drumdem::verification {
namespace {

TEST(GearFactory, AcceptsFiveOrSixValues) {
  EXPECT_THROW(make_gear(4), InputError);
  EXPECT_THROW(make_gear(7), InputError);
  EXPECT_THROW(make_gear(0), InputError);
  EXPECT_EQ(make_gear(5)->info().name, "gear5");
  EXPECT_EQ(make_gear(6)->info().name, "gear6");
  EXPECT_EQ(make_integrator("gear5")->info().nominal_order, 4);
  EXPECT_EQ(make_integrator("gear6")->info().nominal_order, 5);
  EXPECT_FALSE(make_integrator("gear6")->info().adaptive);
}

// A disc pressed onto a flat wall by a strong gravity, released at rest at half its equilibrium
// overlap with a tangential velocity: it rocks on the wall without ever leaving it (damped Hertz,
// xi > 0 throughout: 0.45-1.2 % of r) while its tangential spring sticks (k_t |zeta| < mu F_n / 4).
// Normal period ~0.35 ms, tangential ~0.5 ms: every force is smooth and velocity-dependent.
constexpr double kRadius = 1e-3, kGravity = 2000, kSlip0 = 0.02, kDuration = 1e-3;
constexpr double kXiScale = 1e-5, kZetaScale = 1.5e-6;  // typical overlap and spring length [m]

KernelSetup pressed_setup() {
  KernelSetup k;
  k.materials = {{"m", 1e7, 0.3, 1e-5}};
  k.species = {{"s", kRadius, 1000, 0}};
  k.contact.friction_mu = 0.5;
  k.flat_walls = {FlatWall{0, 0, 0, 1, 0}};
  k.gravity_y_m_s2 = -kGravity;
  return k;
}

System pressed_disc() {
  const ForceKernel kernel(pressed_setup(), {0});
  const double m = kernel.discs().mass_kg[0];
  const double xi_eq = std::cbrt(std::pow(m * kGravity / kernel.table().wall(0, 0).k_n, 2.0));
  PairList pairs;
  pairs.add(0, 1);  // disc 0 and wall 0
  return System(kernel, {Disc{0, kRadius - 0.5 * xi_eq, -kSlip0, 0, 0, 0}}, pairs);
}

struct Snapshot {
  double y, vy, vx, spin, zeta;
};
Snapshot snapshot(const System& sys) {
  const auto s = sys.state().view();
  return {s.y()[0], s.vy()[0], s.vx()[0], s.spin()[0], s.zeta()[0]};
}

Snapshot run_pressed(const std::string& name, int steps) {
  System sys = pressed_disc();
  auto integ = make_integrator(name);
  for (int k = 0; k < steps; ++k) integ->advance(sys, kDuration / steps);
  return snapshot(sys);
}

TEST(GearSmooth, FourthAndFifthOrderWithVelocityDependentForces) {
  const Snapshot ref = run_pressed("gear6", 25600);
  for (const char* name : {"gear5", "gear6"}) {
    const bool five = std::string(name) == "gear5";
    std::vector<double> dt, ey, evx, ez;
    // Asymptotic ranges: gear5 is still pre-asymptotic in vx at 100 steps, gear6 meets round-off
    // beyond 800.
    for (int n : five ? std::vector<int>{200, 400, 800, 1600} : std::vector<int>{100, 200, 400, 800}) {
      const Snapshot s = run_pressed(name, n);
      dt.push_back(kDuration / n);
      ey.push_back(std::abs(s.y - ref.y) / kXiScale);
      evx.push_back(std::abs(s.vx - ref.vx) / kSlip0);
      ez.push_back(std::abs(s.zeta - ref.zeta) / kZetaScale);
    }
    const double oy = fit_order(dt, ey).order, ovx = fit_order(dt, evx).order, oz = fit_order(dt, ez).order;
    std::printf("%s smooth contact: order y %.2f vx %.2f zeta %.2f; errors at %.0f steps %.1e %.1e %.1e\n", name, oy,
                ovx, oz, kDuration / dt[0], ey[0], evx[0], ez[0]);
    const double lo = five ? 3.7 : 4.7, hi = five ? 4.5 : 6.2;
    for (double o : {oy, ovx, oz}) {
      EXPECT_GT(o, lo) << name;
      EXPECT_LT(o, hi) << name;
    }
  }
}

TEST(GearSmooth, OneForceEvaluationPerStepAfterAThreeEvaluationStart) {
  System sys = pressed_disc();
  auto integ = make_gear(5);
  for (int k = 0; k < 40; ++k) integ->advance(sys, kDuration / 400);
  EXPECT_EQ(integ->stats().steps, 40u);
  EXPECT_EQ(integ->stats().force_evaluations, 43u);
  EXPECT_EQ(sys.evaluations(), 43u);
  EXPECT_EQ(integ->stats().rejected_steps, 0u);
}

TEST(GearSmooth, RestartsWhenTheStateIsChangedOutside) {
  // A kick between steps: the integrator must start again from the new state, exactly as a new one.
  System a = pressed_disc(), b = pressed_disc();
  auto ia = make_gear(6), ib = make_gear(6);
  const double dt = kDuration / 400;
  for (int k = 0; k < 50; ++k) {
    ia->advance(a, dt);
    ib->advance(b, dt);
  }
  a.state().view().vx()[0] += 1e-3;
  b.state().view().vx()[0] += 1e-3;
  auto fresh = make_gear(6);
  for (int k = 0; k < 50; ++k) {
    ia->advance(a, dt);
    fresh->advance(b, dt);
  }
  EXPECT_EQ(ia->stats().force_evaluations, 100u + 6u);  // two starts
  const Snapshot sa = snapshot(a), sb = snapshot(b);
  EXPECT_EQ(sa.y, sb.y);
  EXPECT_EQ(sa.vx, sb.vx);
  EXPECT_EQ(sa.zeta, sb.zeta);
}

// Two discs pressed onto the wall 10 radii apart (discs 0, 1; the wall is 2): two contacts with the
// wall, the disc pair apart.
System two_pressed_discs(const PairList& pairs) {
  const System one = pressed_disc();
  const auto s = one.state().view();
  return System(ForceKernel(pressed_setup(), {0, 0}),
                {Disc{0, s.y()[0], -kSlip0, 0, 0, 0}, Disc{10 * kRadius, s.y()[0], 0.5 * kSlip0, 0, 0, 0}}, pairs);
}

TEST(GearSmooth, ANeighbourRebuildCarriesTheNordsieckValues) {
  // A rebuild (System::replace_pairs) that reorders the list and adds an apart pair: the pair values
  // follow pair identity (System::last_pair_carry), nothing restarts, no extra evaluation, and the run
  // is bitwise that of the unchanged list (each disc's force is its one wall contact).
  PairList before, after;
  before.add(0, 2);
  before.add(1, 2);
  after.add(1, 2);
  after.add(0, 1);
  after.add(0, 2);
  for (const int values : {5, 6}) {
    System a = two_pressed_discs(before), b = two_pressed_discs(before);
    auto ia = make_gear(values), ib = make_gear(values);
    const double dt = kDuration / 400;
    for (int k = 0; k < 400; ++k) {
      if (k == 200) b.replace_pairs(after);
      ia->advance(a, dt);
      ib->advance(b, dt);
    }
    EXPECT_EQ(ib->stats().force_evaluations, ia->stats().force_evaluations) << values;
    const auto sa = a.state().view(), sb = b.state().view();
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(sa.x()[i], sb.x()[i]) << values;
      EXPECT_EQ(sa.y()[i], sb.y()[i]) << values;
      EXPECT_EQ(sa.vx()[i], sb.vx()[i]) << values;
      EXPECT_EQ(sa.spin()[i], sb.spin()[i]) << values;
    }
    EXPECT_NE(sa.zeta()[0], 0.0);  // both discs stick on the wall
    EXPECT_NE(sa.zeta()[1], 0.0);
    EXPECT_EQ(sa.zeta()[0], sb.zeta()[2]) << values;  // pair (0, wall)
    EXPECT_EQ(sa.zeta()[1], sb.zeta()[0]) << values;  // pair (1, wall)
    EXPECT_EQ(sb.zeta()[1], 0.0) << values;           // the new pair, apart
  }
}

TEST(GearSmooth, APairPartWithoutACarryRestartsAtOneEvaluation) {
  // Two rebuilds between steps: the map of the last one does not start at the integrator's epoch, so
  // the pair part restarts from (zeta, dt slip) at one extra evaluation, a small local error; the
  // disc values carry on (the normal motion, which the spring does not touch, is bitwise that of an
  // uninterrupted run).
  System a = pressed_disc(), b = pressed_disc();
  auto ia = make_gear(5), ib = make_gear(5);
  const double dt = kDuration / 400;
  for (int k = 0; k < 400; ++k) {
    if (k == 200) {
      b.replace_pairs(b.pairs());
      b.replace_pairs(b.pairs());
    }
    ia->advance(a, dt);
    ib->advance(b, dt);
  }
  EXPECT_EQ(ib->stats().force_evaluations, ia->stats().force_evaluations + 1);
  const Snapshot sa = snapshot(a), sb = snapshot(b);
  EXPECT_EQ(sa.y, sb.y);
  EXPECT_EQ(sa.vy, sb.vy);
  const Snapshot ref = run_pressed("gear6", 25600);
  const double err_a = std::abs(sa.zeta - ref.zeta), err_b = std::abs(sb.zeta - ref.zeta);
  std::printf("gear5 zeta error at 400 steps: %.2e uninterrupted, %.2e with a restart of the pair part\n",
              err_a / kZetaScale, err_b / kZetaScale);
  EXPECT_NE(sa.zeta, sb.zeta);
  EXPECT_LT(err_b, 1e-4 * kZetaScale);
  EXPECT_LT(std::abs(sb.vx - ref.vx), 1e-5 * kSlip0);
}

TEST(GearSmooth, ANewStepRescalesTheHistory) {
  // Half the run at dt, half at dt/2: the Nordsieck values are rescaled, no restart, and the error
  // lies between those of the two constant steps.
  const Snapshot ref = run_pressed("gear6", 25600);
  System sys = pressed_disc();
  auto integ = make_gear(5);
  for (int k = 0; k < 100; ++k) integ->advance(sys, kDuration / 200);
  for (int k = 0; k < 200; ++k) integ->advance(sys, kDuration / 400);
  EXPECT_EQ(integ->stats().force_evaluations, 303u);
  const double err = std::abs(snapshot(sys).y - ref.y);
  const double coarse = std::abs(run_pressed("gear5", 200).y - ref.y);
  const double fine = std::abs(run_pressed("gear5", 400).y - ref.y);
  std::printf("gear5 y error: dt %.2e, dt then dt/2 %.2e, dt/2 %.2e\n", coarse / kXiScale, err / kXiScale,
              fine / kXiScale);
  EXPECT_LT(err, coarse);
  EXPECT_GT(err, 0.5 * fine);
}

TEST(GearSmooth, RejectsABadStep) {
  System sys = pressed_disc();
  auto integ = make_gear(5);
  EXPECT_THROW(integ->advance(sys, 0.0), InputError);
  EXPECT_THROW(integ->advance(sys, -1e-7), InputError);
  EXPECT_THROW(integ->advance(sys, std::nan("")), InputError);
}

double output_error(const CollisionOutcome& o, const std::string& output) {
  if (output == "e_n") return std::abs(o.measured.at(output) - o.reference.at(output));
  return relative_error(o.measured.at(output), o.reference.at(output));
}

OrderFit measured_order(const std::string& integrator, const std::string& id, const std::string& output) {
  std::vector<double> dt, err;
  for (double n : {25.0, 50.0, 100.0, 200.0, 400.0, 800.0, 1600.0}) {
    CollisionOptions opt;
    opt.integrator = integrator;
    opt.steps_per_tc = n;
    const CollisionOutcome o = run_collision(testing::public_case(id), opt);
    dt.push_back(o.dt_s);
    err.push_back(output_error(o, output));
  }
  const OrderFit f = fit_order(dt, err);
  std::printf("%s %s %-7s measured order %.3f (r^2 %.3f)\n", integrator.c_str(), id.c_str(), output.c_str(), f.order,
              f.r_squared);
  return f;
}

TEST(GearOrder, ElasticHeadOn) {
  for (const char* g : {"gear5", "gear6"})
    for (const char* output : {"t_c", "xi_max", "e_n"}) {
      const OrderFit f = measured_order(g, "P5", output);
      EXPECT_GT(f.order, 2.25) << g << " " << output;
      EXPECT_LT(f.order, 2.75) << g << " " << output;
    }
}

TEST(GearOrder, DampedHeadOn) {
  for (const char* g : {"gear5", "gear6"}) {
    for (const char* output : {"t_c", "xi_max"}) {
      const OrderFit f = measured_order(g, "P1", output);
      EXPECT_GT(f.order, 1.4) << g << " " << output;
      EXPECT_LT(f.order, 1.8) << g << " " << output;
    }
    const OrderFit en = measured_order(g, "P1", "e_n");
    EXPECT_GT(en.order, 1.0) << g;
    EXPECT_LT(en.order, 2.0) << g;
  }
}

class GearPublicCase : public ::testing::TestWithParam<std::string> {};

TEST_P(GearPublicCase, MeetsTheFoundationTolerancesAtFiftyStepsPerContact) {
  const CollisionCase& c = testing::public_case(GetParam());
  for (const char* g : {"gear5", "gear6"}) {
    CollisionOptions opt;
    opt.integrator = g;
    opt.steps_per_tc = 50;
    const CollisionOutcome o = run_collision(c, opt);
    const auto& m = o.measured;
    const auto& r = o.reference;
    EXPECT_LT(relative_error(m.at("t_c"), r.at("t_c")), 5e-4) << g;
    EXPECT_LT(relative_error(m.at("xi_max"), r.at("xi_max")), 5e-4) << g;
    EXPECT_LT(std::abs(m.at("e_n") - r.at("e_n")), 3e-4) << g;
    if (c.end == EndCriterion::force) {
      EXPECT_GT(m.at("xi_end"), 0) << g;
      EXPECT_LT(relative_error(m.at("xi_end"), r.at("xi_end")), 1e-3) << g;
    }
    if (o.tangential) {
      EXPECT_LT(std::abs(m.at("e_t") - r.at("e_t")), 1e-2) << g;
      EXPECT_LT(std::abs(m.at("v_s_final") - r.at("v_s_final")) / std::abs(r.at("v_s0")), 1e-2) << g;
    }
    if (c.partner == Partner::disc) {
      ASSERT_TRUE(o.linear_momentum_error.has_value());
      EXPECT_LT(*o.linear_momentum_error, 1e-12) << g;
    }
    if (c.dissipation_a_s == 0 && c.mu == 0) {
      EXPECT_LT(std::abs(o.energy.residual_relative), 1e-4) << g;
    }
    EXPECT_LT(std::abs(o.energy.residual_relative), 7e-4) << g;
    EXPECT_EQ(o.stats.force_evaluations, o.stats.steps + 3) << g;  // the start, then one per step
  }
}

INSTANTIATE_TEST_SUITE_P(Foundation, GearPublicCase, ::testing::Values("P1", "P2", "P3", "P4", "P5", "P6", "P7", "P8"));

}  // namespace
}  // namespace drumdem::verification
