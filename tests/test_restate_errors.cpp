// drumdem restate-errors (src/drum/restate_errors.hpp): a summary's error bars stated again from
// its run's timeseries.csv by today's estimator, over the summary's own samples.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "src/drum/restate_errors.hpp"
#include "src/error.hpp"
#include "tests/process_helpers.hpp"

namespace drumdem::drum {
namespace {

namespace fs = std::filesystem;
using testing::fresh_test_dir;
using testing::run_drumdem;
using testing::slurp;
using testing::spit;

const std::string small_scene = std::string(DRUMDEM_SCENES) + "/small_test.toml";

// One rotation of the small scene sampled every 0.05 rotation: a window of 20 samples (about 1 s).
std::string finished_run(const std::string& name) {
  const std::string dir = fresh_test_dir(name) + "/run";
  const auto r =
      run_drumdem({"run", small_scene, "--set", "output.rotations=1", "--set", "output.sample_every_rotations=0.05",
                   "--set", "output.summary_last_rotations=1", "--out", dir, "--quiet", "--no-verify"},
                  dir + ".log");
  EXPECT_EQ(r.status, 0) << r.output;
  return dir;
}

nlohmann::json summary_of(const std::string& dir) { return nlohmann::json::parse(slurp(dir + "/summary.json")); }

TEST(RestateErrors, ASummaryOfTodaysEstimatorIsUnchanged) {
  const std::string dir = finished_run("restate_unchanged");
  const RestatedSummary r = restate_errors(dir);
  EXPECT_FALSE(r.changed);
  ASSERT_EQ(r.fields.size(), 9u);  // chi, the two fractions, h, spin and orbital of two species
  const nlohmann::json before = summary_of(dir);
  for (const RestatedField& f : r.fields) {
    ASSERT_TRUE(f.old_standard_error && f.new_standard_error) << f.name;
    EXPECT_NEAR(*f.new_standard_error, *f.old_standard_error, 1e-7 * *f.old_standard_error) << f.name;
  }
  EXPECT_EQ(r.summary["chi"]["mean"], before["chi"]["mean"]);  // the run's own mean, every digit
}

// An older summary: the error of blocking alone, no lag-1 record. Restating gives today's error
// back, records what it replaced, and a second restating changes nothing.
TEST(RestateErrors, AnOlderEstimatorsErrorIsReplacedAndRecorded) {
  const std::string dir = finished_run("restate_older");
  const nlohmann::json today = summary_of(dir);
  nlohmann::json old = today;
  old["chi"]["standard_error"] = 0.001;
  old["chi"].erase("lag1_autocorrelation");
  old["chi"].erase("standard_error_method");
  spit(dir + "/summary.json", old.dump(2) + "\n");

  const RestatedSummary r = restate_errors(dir);
  EXPECT_TRUE(r.changed);
  EXPECT_NEAR(r.summary["chi"]["standard_error"].get<double>(), today["chi"]["standard_error"].get<double>(),
              1e-7 * today["chi"]["standard_error"].get<double>());
  EXPECT_EQ(r.summary["chi"]["standard_error_method"], today["chi"]["standard_error_method"]);
  write_restated(r);
  const nlohmann::json written = summary_of(dir);
  EXPECT_EQ(written["errors_restated"]["previous_standard_error"]["chi"], 0.001);
  EXPECT_EQ(written["chi"]["mean"], today["chi"]["mean"]);
  EXPECT_EQ(written["wall_seconds"], today["wall_seconds"]);  // the run's other fields as written
  EXPECT_FALSE(restate_errors(dir).changed);
}

// A series that is not the summary's: its window's mean differs from the recorded one.
TEST(RestateErrors, ASeriesThatIsNotTheRunsIsRefusedNamingTheField) {
  const std::string dir = finished_run("restate_foreign");
  // the last row's third field, chi, with a digit put in front: a sample that is not the run's
  const std::string csv = slurp(dir + "/timeseries.csv");
  const std::size_t last_row = csv.rfind('\n', csv.size() - 2) + 1;
  const std::size_t chi_field = csv.find(',', csv.find(',', last_row) + 1) + 1;
  ASSERT_LT(chi_field, csv.size());
  spit(dir + "/timeseries.csv", csv.substr(0, chi_field) + "9" + csv.substr(chi_field));
  try {
    restate_errors(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(": chi: the window's rows of timeseries.csv average"), std::string::npos)
        << e.what();
  }
}

// Several folders: one that cannot be restated, and none is written (exit 2).
TEST(RestateErrors, TheCommandWritesNothingIfOneFolderFails) {
  const std::string good = finished_run("restate_cli");
  nlohmann::json old = summary_of(good);
  old["chi"]["standard_error"] = 0.001;
  spit(good + "/summary.json", old.dump(2) + "\n");
  const std::string bad = fs::path(good).parent_path() / "not_a_run";
  fs::create_directories(bad);
  const auto r = run_drumdem({"restate-errors", good, bad, "--write"}, good + "/../cli.log");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("not_a_run/summary.json: cannot be read"), std::string::npos) << r.output;
  EXPECT_EQ(summary_of(good), old);
  const auto ok = run_drumdem({"restate-errors", good, "--write"}, good + "/../cli2.log");
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_NE(ok.output.find("summary.json rewritten"), std::string::npos) << ok.output;
  EXPECT_NE(summary_of(good)["chi"]["standard_error"], 0.001);
}

}  // namespace
}  // namespace drumdem::drum
