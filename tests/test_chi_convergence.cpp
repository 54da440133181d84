// The judgement of chi against step, integrator and seed (verification/chi_convergence.hpp) on
// made-up runs whose answer is known: agreement within 2 combined errors, a run off by more
// disagrees, the recommended step is the coarsest that agrees with every finer one, an unfinished
// run or too few steps, integrators or seeds fails, the seeds' spread and its floor under the
// error bars.
#include <gtest/gtest.h>

#include <cmath>

#include "verification/chi_convergence.hpp"

namespace v = drumdem::verification;

namespace {

v::ChiRun run(const std::string& integrator, double f, std::uint64_t seed, double chi, double se) {
  v::ChiRun r;
  r.integrator = integrator;
  r.dt_over_tc = f;
  r.seed = seed;
  r.status = "finished";
  r.mean = chi;
  r.standard_error = se;
  r.samples = 100;
  return r;
}

// verlet at 0.04 ... 0.005, gear5 at 0.02 and 0.01, seeds 1-4 at 0.02: every run within 1 sigma,
// the seeds' spread (sd 0.0022) below every run's standard error, so the floor is not in play.
std::vector<v::ChiRun> converged() {
  return {run("verlet", 0.04, 1, 0.203, 0.004), run("verlet", 0.02, 1, 0.198, 0.004),
          run("verlet", 0.01, 1, 0.201, 0.004), run("verlet", 0.005, 1, 0.200, 0.003),
          run("gear5", 0.02, 1, 0.197, 0.004),  run("gear5", 0.01, 1, 0.202, 0.004),
          run("verlet", 0.02, 2, 0.201, 0.004), run("verlet", 0.02, 3, 0.196, 0.004),
          run("verlet", 0.02, 4, 0.199, 0.004)};
}

const v::ConvergenceSpec spec{"verlet", 1, 0.02};

const v::ChiRow& row(const v::ChiConvergence& c, const std::string& integrator, double f) {
  for (const v::ChiRow& r : c.rows)
    if (r.run.integrator == integrator && r.run.dt_over_tc == f) return r;
  throw std::runtime_error("no row");
}

}  // namespace

TEST(ChiConvergence, RunsWithinTheirErrorBarsAgreeAndTheCoarsestStepIsRecommended) {
  const v::ChiConvergence c = v::judge_chi_convergence(converged(), spec);
  EXPECT_TRUE(c.passed) << v::chi_table(c);
  ASSERT_TRUE(c.reference);
  EXPECT_EQ(c.reference->dt_over_tc, 0.005);
  ASSERT_EQ(c.rows.size(), 6u);                    // the seed-1 runs only
  EXPECT_EQ(c.rows.front().run.dt_over_tc, 0.04);  // the reference integrator first, coarse to fine
  EXPECT_TRUE(row(c, "verlet", 0.005).reference);
  const v::ChiRow& r = row(c, "verlet", 0.04);
  EXPECT_NEAR(*r.difference, 0.003, 1e-15);
  EXPECT_NEAR(*r.combined_error, 0.005, 1e-15);
  EXPECT_EQ(c.recommended_dt_over_tc, 0.04);
  EXPECT_EQ(c.recommended.at("gear5"), 0.02);
}

TEST(ChiConvergence, ARunOffByMoreThanTwoCombinedErrorsDisagreesAndLimitsTheStep) {
  std::vector<v::ChiRun> runs = converged();
  runs[2].mean = 0.200 + 2.01 * std::hypot(0.004, 0.003);  // verlet 0.01: just outside
  runs[0].mean = 0.200 + 1.99 * std::hypot(0.004, 0.003);  // verlet 0.04: just inside, but coarser than a miss
  const v::ChiConvergence c = v::judge_chi_convergence(runs, spec);
  EXPECT_FALSE(c.passed);
  EXPECT_FALSE(row(c, "verlet", 0.01).agrees);
  EXPECT_TRUE(row(c, "verlet", 0.02).agrees);
  EXPECT_TRUE(row(c, "verlet", 0.04).agrees);
  EXPECT_EQ(c.recommended_dt_over_tc, 0.005);  // 0.04 and 0.02 agree, but not past the miss at 0.01
  ASSERT_EQ(c.problems.size(), 1u);
  EXPECT_NE(c.problems[0].find("verlet at dt/t_c = 0.01"), std::string::npos);
}

TEST(ChiConvergence, AnotherIntegratorThatMissesFailsTheLadder) {
  std::vector<v::ChiRun> runs = converged();
  runs[5].mean = 0.25;  // gear5 at 0.01
  const v::ChiConvergence c = v::judge_chi_convergence(runs, spec);
  EXPECT_FALSE(c.passed);
  EXPECT_FALSE(c.recommended.at("gear5").has_value());  // its finest step misses
  EXPECT_EQ(c.recommended_dt_over_tc, 0.04);
}

TEST(ChiConvergence, AnUnfinishedRunOrTooSmallALadderFails) {
  std::vector<v::ChiRun> runs = converged();
  runs[0].status = "unstable";
  runs[0].mean.reset();
  const v::ChiConvergence c = v::judge_chi_convergence(runs, spec);
  EXPECT_FALSE(c.passed);
  EXPECT_EQ(row(c, "verlet", 0.04).reason, "run unstable");
  EXPECT_EQ(c.recommended_dt_over_tc, 0.02);

  const std::vector<v::ChiRun> all = converged();
  const std::vector<v::ChiRun> small(all.begin() + 2, all.begin() + 5);  // verlet 0.01 and 0.005, gear5 0.02
  const v::ChiConvergence s = v::judge_chi_convergence(small, spec);
  EXPECT_FALSE(s.passed);
  EXPECT_EQ(s.problems.size(), 2u) << v::chi_table(s);  // steps and seeds (gear5 is there: 2 integrators)
}

TEST(ChiConvergence, TheSeedSpreadIsTheSampleStandardDeviationOfTheFills) {
  const v::ChiConvergence c = v::judge_chi_convergence(converged(), spec);
  ASSERT_EQ(c.seeds.runs.size(), 4u);
  const double chi[] = {0.198, 0.201, 0.196, 0.199};
  const double mean = (chi[0] + chi[1] + chi[2] + chi[3]) / 4;
  double ss = 0;
  for (const double x : chi) ss += (x - mean) * (x - mean);
  EXPECT_NEAR(*c.seeds.mean, mean, 1e-15);
  EXPECT_NEAR(*c.seeds.sd, std::sqrt(ss / 3), 1e-15);
  EXPECT_NEAR(*c.seeds.mean_error, std::sqrt(ss / 3) / 2, 1e-15);
  EXPECT_NEAR(*row(c, "verlet", 0.04).difference_over_seed_sd, 0.003 / std::sqrt(ss / 3), 1e-12);
}

TEST(ChiConvergence, TheSeedSpreadIsTheFloorOfEveryRunsErrorBar) {
  std::vector<v::ChiRun> runs = converged();
  runs[6].mean = 0.25;  // seeds 2-4 far apart: sd ~ 0.046, ten times the runs' own errors
  runs[7].mean = 0.15;
  runs[8].mean = 0.22;
  runs[0].mean = 0.200 + 0.05;  // verlet 0.04: 10 run errors off, one seed sd
  const v::ChiConvergence c = v::judge_chi_convergence(runs, spec);
  const double sd = *c.seeds.sd;
  const v::ChiRow& r = row(c, "verlet", 0.04);
  EXPECT_NEAR(*r.combined_error, std::sqrt(2.0) * sd, 1e-12);
  EXPECT_NEAR(*r.combined_run_error, 0.005, 1e-15);
  EXPECT_TRUE(r.agrees);
  EXPECT_FALSE(r.agrees_within_run_errors);
  EXPECT_TRUE(c.passed) << v::chi_table(c);
  runs[0].mean = 0.200 + 2.01 * std::sqrt(2.0) * sd;  // beyond the floor too
  EXPECT_FALSE(v::judge_chi_convergence(runs, spec).passed);
}
