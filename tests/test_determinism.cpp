// Determinism through the real executable (docs/reliability.md "Determinism"): the same scene, seed
// and thread count give bit-identical outputs (checkpoint, timeseries.csv, final.png, summary.json
// but for its two timings); and how the results depend on the thread count, pinned as measured:
// a scene below the sharing threshold (4,096 candidate pairs) is computed by one thread whatever
// the count, so 1 and 2 threads agree bitwise; above it, 1 and 2 threads agree to round-off only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "src/drum/checkpoint.hpp"
#include "tests/process_helpers.hpp"

namespace drumdem {
namespace {

using namespace drumdem::testing;

std::string fresh(const std::string& name) { return fresh_dir("drumdem_test_determinism", name); }

// The small test scene (227 discs, below the threshold), made short: 0.05 rotations.
std::vector<std::string> small_run(const std::string& out, int threads) {
  return {"run",         std::string(DRUMDEM_SCENES) + "/small_test.toml",
          "--quiet",
          "--no-verify",  // the gate is not what this tests
          "--threads",   std::to_string(threads),
          "--set",       "fill.settle_max_s=0.02",
          "--set",       "drum.spin_up_s=0.02",
          "--set",       "output.rotations=0.05",
          "--set",       "output.sample_every_rotations=0.01",
          "--set",       "output.summary_last_rotations=0.05",
          "--out",       out};
}

// The S-type scene (3,620 discs in the 200 mm drum: above the threshold, the step is shared) under
// 100 g, so that the bed packs within ~2,800 steps (1,100 contacts, overlaps below 0.2 of a radius):
// force sums with many terms from the first steps.
std::vector<std::string> large_run(const std::string& out, int threads) {
  return {"run",         std::string(DRUMDEM_SCENES) + "/s_type.toml",
          "--quiet",
          "--no-verify",  // the gate is not what this tests
          "--threads",   std::to_string(threads),
          "--set",       "gravity_m_s2=1000",
          "--set",       "fill.settle_max_s=0.004",
          "--set",       "output.rotations=1e-5",
          "--set",       "output.sample_every_rotations=5e-6",
          "--set",       "output.summary_last_rotations=1e-5",
          "--set",       "output.checkpoint_every_rotations=0",
          "--out",       out};
}

std::string run_into(const std::string& name, const std::vector<std::string>& args) {
  const Finished f = run_drumdem(args, args.back() + "/../drumdem_test_determinism_" + name + ".log");
  EXPECT_EQ(f.status, 0) << f.output;
  return args.back();
}

drum::Checkpoint final_checkpoint(const std::string& dir) { return drum::read_checkpoint(dir + "/checkpoint.bin"); }

TEST(Determinism, OneThreadTwiceGivesIdenticalOutputs) {
  const std::string a = run_into("s1a", small_run(fresh("s1a"), 1)), b = run_into("s1b", small_run(fresh("s1b"), 1));
  expect_same_run_outputs(a, b);
}

// Below the threshold the thread count does not matter at all: one thread computes every step.
TEST(Determinism, BelowTheSharingThresholdOneAndTwoThreadsAgreeBitwise) {
  const std::string a = run_into("t1", small_run(fresh("t1"), 1)), b = run_into("t2", small_run(fresh("t2"), 2));
  ASSERT_LT(final_checkpoint(a).system.state.layout().pairs, 4096u);
  expect_same_run_outputs(a, b);
}

// Above it: 2 threads twice give identical outputs; 1 thread differs from them in the last bits of
// the state (the crossing shares of a disc's force are added in another order), and no more. As
// measured: 679 of 25,966 state values differ, positions by 1.4e-16 of the drum radius, velocities
// by 9.7e-14 of the largest speed (asserted with a factor 100 to spare); timeseries.csv (10
// significant digits) is the same.
// timeseries.csv of a 1- and a 2-thread run: every column equal as text but the ledger's sums, which
// each thread adds up over its own pairs (src/contacts.hpp CommitSums), and what follows from them:
// those agree to round-off, 1e-12 of the row's largest energy (of the wall's work for the ratio).
void expect_timeseries_agree_to_round_off(const std::string& one, const std::string& two) {
  auto rows = [](const std::string& text) {
    std::vector<std::vector<std::string>> r;
    std::stringstream in(text);
    for (std::string line; std::getline(in, line);) {
      r.emplace_back();
      std::stringstream cells(line);
      for (std::string c; std::getline(cells, c, ',');) r.back().push_back(c);
    }
    return r;
  };
  const auto a = rows(one), b = rows(two);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  const std::vector<std::string>& names = a[0];
  const std::vector<std::string> summed = {"damping_J",
                                           "friction_J",
                                           "wall_work_J",
                                           "energy_residual_J",
                                           "wall_work_since_start_J",
                                           "energy_residual_over_wall_work"};
  auto at = [&](const std::vector<std::string>& row, const std::string& name) {
    return std::stod(row.at(static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin())));
  };
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].size(), b[k].size()) << "row " << k;
    for (std::size_t c = 0; c < a[k].size(); ++c) {
      if (k == 0 || std::find(summed.begin(), summed.end(), names[c]) == summed.end()) {
        EXPECT_EQ(a[k][c], b[k][c]) << names[c] << ", row " << k;
        continue;
      }
      double scale = 0;
      for (const char* e : {"kinetic_J", "gravitational_J", "elastic_J", "damping_J", "friction_J", "wall_work_J"})
        scale = std::max(scale, std::abs(at(a[k], e)));
      if (names[c] == "energy_residual_over_wall_work")
        scale /= std::max(std::abs(at(a[k], "wall_work_since_start_J")), 1e-300);
      EXPECT_LE(std::abs(std::stod(a[k][c]) - std::stod(b[k][c])), 1e-12 * scale) << names[c] << ", row " << k;
    }
  }
}

TEST(Determinism, AboveTheSharingThresholdTwoThreadsRepeatAndOneThreadAgreesToRoundOff) {
  const std::string a = run_into("l2a", large_run(fresh("l2a"), 2)), b = run_into("l2b", large_run(fresh("l2b"), 2));
  const drum::Checkpoint two = final_checkpoint(a);
  ASSERT_GE(two.system.state.layout().pairs, 4096u) << "the step was not shared";
  expect_same_run_outputs(a, b);

  const std::string c = run_into("l1", large_run(fresh("l1"), 1));
  const drum::Checkpoint one = final_checkpoint(c);
  ASSERT_EQ(one.system.steps, two.system.steps);
  ASSERT_EQ(one.system.species, two.system.species);  // the same disc order, so index k is one disc
  const std::vector<double>& s1 = one.system.state.buffer();
  const std::vector<double>& s2 = two.system.state.buffer();
  ASSERT_EQ(s1.size(), s2.size());
  const std::size_t n = one.system.state.layout().discs;
  const double radius = 0.1;  // s_type: D = 200 mm
  double dx = 0, dv = 0, vmax = 0;
  std::size_t differing = 0;
  for (std::size_t k = 0; k < s1.size(); ++k) differing += s1[k] != s2[k];
  for (std::size_t i = 0; i < 2 * n; ++i) dx = std::max(dx, std::abs(s1[i] - s2[i]));  // x | y
  for (std::size_t i = 2 * n; i < 4 * n; ++i) {                                        // vx | vy
    dv = std::max(dv, std::abs(s1[i] - s2[i]));
    vmax = std::max(vmax, std::abs(s1[i]));
  }
  std::cout << differing << " of " << s1.size()
            << " state values differ between 1 and 2 threads; max |dx| / R = " << dx / radius
            << ", max |dv| / v_max = " << dv / vmax << "\n";
  // Since the one pair loop (issue #9) this run is bitwise equal on 1 and 2 threads (0 values differ);
  // that is not guaranteed in general (a boundary disc sums its crossing shares after its own), so only
  // the round-off agreement is asserted and the count is reported.
  EXPECT_LT(dx / radius, 1e-14);
  EXPECT_LT(dv / vmax, 1e-11);
  expect_timeseries_agree_to_round_off(slurp(c + "/timeseries.csv"), slurp(a + "/timeseries.csv"));
}

}  // namespace
}  // namespace drumdem
