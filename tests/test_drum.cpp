// The drum pipeline on the small test scene (50 mm drum, ~227 discs, Fr ~ 2.5 at 300 rpm):
// filling, settling, observables, the sign of segregation, and the files a person looks at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <nlohmann/json.hpp>
#include <string>

#include "src/calibration.hpp"
#include "src/contact_law.hpp"
#include "src/drum/drum_run.hpp"
#include "src/drum/drum_setup.hpp"
#include "src/drum/observables.hpp"
#include "src/drum/scene_io.hpp"
#include "src/error.hpp"
#include "tests/test_helpers.hpp"

namespace drumdem::drum {
namespace {

namespace fs = std::filesystem;
const std::string kSmall = std::string(DRUMDEM_SCENES) + "/small_test.toml";

nlohmann::json run_small(const std::string& dir, std::vector<std::string> overrides) {
  const Scene scene = load_scene(kSmall, overrides);
  RunOptions opt;
  opt.out_dir = ::testing::TempDir() + dir;
  opt.progress = false;
  fs::remove_all(opt.out_dir);
  run_drum(scene, opt);
  std::ifstream in(opt.out_dir + "/summary.json");
  return nlohmann::json::parse(in);
}

TEST(DrumSetup, CountsFollowFillAndEqualAreas) {
  const Scene s;  // built-in S-type: 200 mm drum, fill 0.6 D, packing 0.8
  const auto n = disc_counts(s);
  ASSERT_EQ(n.size(), 2u);
  EXPECT_EQ(n[0] + n[1], 3620u);  // the disc count quoted for the study's scene
  const double area_b = static_cast<double>(n[0]) * 1.5e-3 * 1.5e-3, area_s = static_cast<double>(n[1]) * 1e-6;
  EXPECT_NEAR(area_b / area_s, 1.0, 2e-3);  // equal volumes
}

// A material given by restitution gets the A of the model's calibration for two discs of the
// smallest species head-on at restitution_speed_m_s; one beyond the calibration names its key.
TEST(DrumSetup, RestitutionIsCalibratedAndAnUnreachableOneNamesTheKey) {
  Scene s;  // S-type: restitution 0.9 at 1 m/s, smallest discs r = 1 mm, rho = 1000, delta = 1 mm
  const double y = contact::plane_modulus(1e7, 0.3);
  const double k_n = contact::hertz_stiffness(y, y, contact::effective_radius(1e-3, 1e-3));
  const double m = 1000 * std::numbers::pi * 1e-3 * 1e-3 * 1e-3;
  EXPECT_EQ(kernel_setup(s).materials[0].dissipation_a_s,
            calibration::dissipation_for_restitution_s(0.5 * m, k_n, 1.0, 0.9, EndCriterion::overlap));
  s.materials[0].restitution =
      0.5 * calibration::normal_collision(calibration::kMaxDamping, EndCriterion::overlap).restitution;
  const std::string msg = drumdem::testing::input_error([&] { kernel_setup(s); });
  EXPECT_NE(msg.find("materials[0].restitution = "), std::string::npos) << msg;
  EXPECT_NE(msg.find("not reachable"), std::string::npos) << msg;
}

class Placement : public ::testing::TestWithParam<double> {};

TEST_P(Placement, IsOverlapFreeInsideTheDrumAndMixed) {
  Scene s = load_scene(kSmall, {});
  s.drum.diameter_m = GetParam();
  const auto counts = disc_counts(s);
  const auto discs = initial_placement(s, counts);
  std::size_t total = 0;
  for (auto c : counts) total += c;
  ASSERT_EQ(discs.size(), total);
  const double r_drum = drum_radius_m(s);
  for (std::size_t a = 0; a < discs.size(); ++a) {
    const double ra = s.species[discs[a].species].radius_m;
    EXPECT_LT(std::hypot(discs[a].x_m, discs[a].y_m) + ra, r_drum);
    for (std::size_t b = a + 1; b < discs.size(); ++b) {
      const double rb = s.species[discs[b].species].radius_m;
      EXPECT_GT(std::hypot(discs[a].x_m - discs[b].x_m, discs[a].y_m - discs[b].y_m), ra + rb);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(DrumSetup, Placement, ::testing::Values(0.05, 0.105, 0.2));

TEST(DrumSetup, FillThatCannotFitIsAnInputError) {
  Scene s = load_scene(kSmall, {});
  s.fill.height_fraction = 0.95;
  s.fill.packing_fraction = 0.89;
  EXPECT_THROW(initial_placement(s, disc_counts(s)), InputError);
}

TEST(DrumRun, SettlesMixedThenSegregatesBigInside) {
  // S-type discs, 2 rotations: the bed is flung into a ring and big discs move inwards (BNE).
  const nlohmann::json sum = run_small("drum_s", {"output.rotations=2", "output.summary_last_rotations=1"});
  const double baseline = sum["chi_baseline_mixed_fill"], chi = sum["chi"]["mean"];
  std::printf("small S-type: chi baseline %.4f, chi after 2 rotations %.4f\n", baseline, chi);
  EXPECT_LT(std::abs(baseline), 0.15);  // the settled fill is mixed
  EXPECT_GT(chi, baseline + 0.05);      // and segregates, big inside
  EXPECT_GT(chi, 0);
  EXPECT_NEAR(double(sum["settled_fill_height_over_D"]), 0.6, 0.06);
  // Discs spin with the drum (clockwise: negative), close to the wall rate.
  const double omega_wall = -300 * 2 * M_PI / 60;
  EXPECT_LT(double(sum["orbital_rad_s"]["big"]["mean"]), 0.5 * omega_wall);
  const std::string dir = ::testing::TempDir() + "drum_s";
  for (const char* f : {"final.png", "timeseries.png", "timeseries.csv", "summary.json", "scene.toml"})
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
}

TEST(DrumRun, HeavierBigDiscsSitFurtherOut) {
  // The trend of the study's phase diagram: at the same sizes, making the big discs denser moves
  // them outwards (towards the reversed Brazil-nut effect of S-D, rho_b/rho_s = 3). chi of one
  // short run in a small drum is one realisation of a chaotic flow: an earlier build measured
  // S-D in a 100 mm drum at chi -0.08 after 5 rotations, a build differing only in round-off at
  // -0.0003. So this test compares S-type and S-D at the same seeds, in the 50 mm drum over 6
  // rotations (chi averaged over the last 2). Measured, seeds 1, 2, 3: S-type 0.31, 0.21, 0.04;
  // S-D 0.20, 0.06, -0.04 (the fill's own chi varies by seed from -0.16 to 0.14 in so few discs).
  double sum_delta = 0;
  for (const int seed : {1, 2}) {
    auto chi_of = [&](const char* rho) {
      const std::string dir = "drum_rho" + std::string(rho) + "_seed" + std::to_string(seed);
      const nlohmann::json sum =
          run_small(dir, {"output.rotations=6", "output.summary_last_rotations=2", "output.sample_every_rotations=0.5",
                          "fill.seed=" + std::to_string(seed), std::string("species.0.density_kg_m3=") + rho});
      return double(sum["chi"]["mean"]);
    };
    const double chi_s = chi_of("1000"), chi_sd = chi_of("3000");
    std::printf("seed %d, 50 mm drum, 6 rotations: chi S-type %.4f, S-D %.4f\n", seed, chi_s, chi_sd);
    EXPECT_LT(chi_sd, chi_s) << "seed " << seed;
    sum_delta += chi_sd - chi_s;
  }
  EXPECT_LT(sum_delta / 2, -0.05);
}

std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  return cells;
}

// A run's timeseries.csv: its header's names and its rows of cells.
struct Timeseries {
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return static_cast<std::size_t>(it - names.begin());
  }
};

Timeseries read_timeseries(const std::string& dir) {
  std::ifstream in(::testing::TempDir() + dir + "/timeseries.csv");
  Timeseries t;
  std::string line;
  std::getline(in, line);
  t.names = csv_cells(line);
  while (std::getline(in, line)) t.rows.push_back(csv_cells(line));
  return t;
}

// The disc count, the overlaps and the energy budget of every sample (docs/scenes.md "The outputs'
// columns"). The budget's residual since the first sample, relative to the wall's work since, and
// summary.json's over its window meet issue #10's target, 1e-3 per rotation at the recommended step
// t_c/100; measured on this half rotation 4.72e-5 (worst sample) and 1.09e-4 (window), asserted at
// 5x those (docs/verification.md "The drum's energy budget").
TEST(DrumRun, DiscCountIsConservedNothingOverlapsDeeplyAndTheEnergyBudgetCloses) {
  const nlohmann::json sum = run_small("drum_count", {"output.rotations=0.5", "output.sample_every_rotations=0.1"});
  const Timeseries ts = read_timeseries("drum_count");
  auto column = [&](const std::string& name) { return ts.column(name); };
  const std::size_t big = column("count_big"), small = column("count_small"), overlap = column("max_overlap_fraction");
  const std::size_t residual = column("energy_residual_over_wall_work"), work = column("wall_work_since_start_J");
  int rows = 0;
  double worst = 0;
  for (const std::vector<std::string>& cells : ts.rows) {
    ++rows;
    ASSERT_EQ(cells.size(), ts.names.size());
    EXPECT_EQ(std::stoi(cells[big]) + std::stoi(cells[small]), 227);
    EXPECT_LT(std::stod(cells[overlap]), 0.05);  // overlaps stay a few per cent of a radius
    for (const char* energy :
         {"kinetic_J", "gravitational_J", "elastic_J", "damping_J", "friction_J", "wall_work_J", "energy_residual_J"})
      EXPECT_TRUE(std::isfinite(std::stod(cells[column(energy)]))) << energy << " in row " << rows;
    if (rows > 1) {
      EXPECT_GT(std::stod(cells[work]), 0) << "the turning wall drives the discs";
    }
    worst = std::max(worst, std::abs(std::stod(cells[residual])));
  }
  EXPECT_GE(rows, 5);
  std::printf(
      "small scene, half a rotation at t_c/100: |energy residual| / wall work <= %.2e per sample, %.2e over "
      "the summary's window\n",
      worst, double(sum["energy"]["residual_over_wall_work"]));
  EXPECT_LT(worst, 2.4e-4);
  EXPECT_GT(double(sum["energy"]["wall_work_J"]), 0);
  EXPECT_LT(std::abs(double(sum["energy"]["residual_over_wall_work"])), 5.5e-4);
}

// summary.json's flow-regime fractions (docs/scenes.md "summary.json") are the time averages of
// the timeseries.csv columns free_flight and with_drum over the discs, over the samples of the
// window (the mixed fill's sample at rotation 0 left out, as for chi). At 600 rpm (Fr ~ 10 in the
// 50 mm drum) the bed becomes a rigid ring within 3 rotations: measured, the last sample has 224 of
// the 227 discs moving with the drum and none in free flight (asserted: 80 % and 5 %).
TEST(DrumRun, SummaryAveragesTheFreeFlightAndWithDrumFractionsOverItsWindow) {
  const nlohmann::json sum =
      run_small("drum_fractions", {"drum.rotation_rpm=600", "output.rotations=3", "output.sample_every_rotations=0.25",
                                   "output.summary_last_rotations=1"});
  const Timeseries ts = read_timeseries("drum_fractions");
  const std::size_t rotations = ts.column("rotations"), free = ts.column("free_flight"), with = ts.column("with_drum");
  ASSERT_FALSE(ts.rows.empty());
  // the window: the last rotation before the nominal end (3), sampled every 0.25: 2, 2.25, ... 3
  std::vector<double> free_fraction, with_fraction;
  for (const std::vector<std::string>& cells : ts.rows) {
    const double rot = std::stod(cells[rotations]);
    if (rot <= 0 || rot < 3.0 - 1.0 - 1e-9) continue;
    free_fraction.push_back(std::stod(cells[free]) / 227);
    with_fraction.push_back(std::stod(cells[with]) / 227);
  }
  ASSERT_EQ(free_fraction.size(), 5u);
  EXPECT_EQ(sum["chi"]["samples"], 5);
  EXPECT_GT(with_fraction.back(), 0.8);
  EXPECT_LT(free_fraction.back(), 0.05);
  auto mean = [](const std::vector<double>& v) {
    double m = 0;
    for (const double x : v) m += x / static_cast<double>(v.size());
    return m;
  };
  auto expect_average = [&](const char* key, const std::vector<double>& series) {
    const nlohmann::json& f = sum[key];
    ASSERT_TRUE(f["mean"].is_number()) << key;
    EXPECT_NEAR(double(f["mean"]), mean(series), 1e-9) << key;  // the CSV's counts are exact
    EXPECT_EQ(f["samples"], sum["chi"]["samples"]) << key;
    EXPECT_TRUE(f["standard_error"].is_number()) << key;
    EXPECT_FALSE(f.contains("samples_not_recorded")) << key;
  };
  expect_average("free_flight_fraction", free_fraction);
  expect_average("with_drum_fraction", with_fraction);
  std::printf("small scene, rotations 2-3 at 600 rpm: free flight %.3f, with the drum %.3f\n",
              double(sum["free_flight_fraction"]["mean"]), double(sum["with_drum_fraction"]["mean"]));
}

// The budget's residual over a rotation of established flow (after the 0.25 rotations of spin-up),
// relative to the wall's work over it, at t_c/25 and t_c/50: velocity Verlet is second order, and
// so is the booking (friction by the trapezoid rule of its work, docs/model.md "Energy and momentum
// budgets"), so the order is 2. The runs' trajectories differ (the flow is chaotic), which scatters
// the two-step estimate: measured 2.04, 2.06, 2.02 for fill seeds 1, 2, 3 (and 1.71-2.28 for t_c/50
// to t_c/200, docs/verification.md "The drum's energy budget"), so the band is 2 +- 0.3. The former
// booking at the truncations was first order (docs/model.md) and fails it.
TEST(DrumRun, EnergyResidualConvergesAtVerletsOrder) {
  double relative[2];
  for (const int k : {0, 1}) {
    const std::string fraction = k == 0 ? "0.04" : "0.02";
    const nlohmann::json sum =
        run_small("drum_energy_" + fraction, {"time_step.fraction_of_tc=" + fraction, "output.rotations=1.25",
                                              "output.sample_every_rotations=0.25", "output.summary_last_rotations=1"});
    relative[k] = double(sum["energy"]["residual_over_wall_work"]);
    EXPECT_GT(double(sum["energy"]["wall_work_J"]), 0);
  }
  const double order = std::log2(std::abs(relative[0] / relative[1]));
  std::printf("small scene, one rotation: energy residual / wall work %.3e at t_c/25, %.3e at t_c/50: order %.2f\n",
              relative[0], relative[1], order);
  EXPECT_GT(order, 1.7);
  EXPECT_LT(order, 2.3);
}

TEST(DrumRun, TooLargeStepStopsWithItsRatioToTc) {
  // 0.19 t_c passes the scene check (at most 0.2 t_c) but the settling pile gains energy.
  try {
    run_small("drum_unstable", {"time_step.dt_s=2.4e-5"});
    FAIL() << "no instability reported";
  } catch (const InstabilityError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("t = "), std::string::npos) << what;
    EXPECT_NE(what.find("x the smallest contact time t_c"), std::string::npos) << what;
  }
}

TEST(Observables, SegregationIndex) {
  EXPECT_DOUBLE_EQ(segregation_index(0.02206, 0.01512), 2 * (0.02206 - 0.01512) / (0.02206 + 0.01512));
  EXPECT_NEAR(segregation_index(0.02206, 0.01512), 0.373, 1e-3);  // the study's S-type values
}

}  // namespace
}  // namespace drumdem::drum
