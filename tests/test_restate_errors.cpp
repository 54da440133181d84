// drumdem restate-errors (src/drum/restate_errors.hpp): a summary's error bars stated again from
// its run's timeseries.csv by today's estimator, over the summary's own samples.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "src/drum/restate_errors.hpp"
#include "src/drum/summary_json.hpp"
#include "src/error.hpp"
#include "src/output/csv_columns.hpp"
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
void set_summary(const std::string& dir, const nlohmann::json& s) { spit(dir + "/summary.json", s.dump(2) + "\n"); }

// timeseries.csv as lines of fields (the header first), and back.
std::vector<std::vector<std::string>> csv_of(const std::string& dir) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurp(dir + "/timeseries.csv"));
  for (std::string line; std::getline(in, line);) rows.push_back(output::split_csv_line(line));
  return rows;
}
void set_csv(const std::string& dir, const std::vector<std::vector<std::string>>& rows) {
  std::string text;
  for (const auto& r : rows) {
    for (std::size_t k = 0; k < r.size(); ++k) text += (k ? "," : "") + r[k];
    text += "\n";
  }
  spit(dir + "/timeseries.csv", text);
}

std::string refusal(const std::string& dir) {
  try {
    restate_errors(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RestateErrors, ASummaryOfTodaysEstimatorIsUnchanged) {
  const std::string dir = finished_run("restate_unchanged");
  const nlohmann::json before = summary_of(dir);
  EXPECT_EQ(before["standard_error_note"], standard_error_note);
  auto rows = csv_of(dir);
  const std::size_t rot = output::find_column(rows.front(), "rotations");
  // The CSV's 10 digits may round the last sample's count up past the summary's exact one.
  nlohmann::json rounded = before;
  rounded["rotations"] = std::stod(rows.back()[rot]) * (1 - 4e-10);
  set_summary(dir, rounded);
  std::vector<std::string> later = rows.back();  // a row a later, unfinished resume appended
  later[rot] = "1.5";
  rows.push_back(later);
  set_csv(dir, rows);
  const RestatedSummary r = restate_errors(dir);
  EXPECT_FALSE(r.changed);
  ASSERT_EQ(r.fields.size(), 9u);  // chi, the two fractions, h, spin and orbital of two species
  for (const RestatedField& f : r.fields) {
    ASSERT_TRUE(f.old_standard_error && f.new_standard_error) << f.name;
    EXPECT_NEAR(*f.new_standard_error, *f.old_standard_error, 1e-7 * *f.old_standard_error) << f.name;
  }
  EXPECT_EQ(r.summary["chi"]["mean"], before["chi"]["mean"]);  // the run's own mean, every digit
}

// An older summary: the error of blocking alone, no lag-1 record, an older note. Restating gives
// today's error back and records what it replaced and the run's own; a second restating that
// changes something replaces the latest error and keeps the run's.
TEST(RestateErrors, AnOlderEstimatorsErrorIsReplacedAndRecorded) {
  const std::string dir = finished_run("restate_older");
  const nlohmann::json today = summary_of(dir);
  nlohmann::json old = today;
  old["chi"]["standard_error"] = 0.001;
  old["chi"].erase("lag1_autocorrelation");
  old["chi"].erase("standard_error_method");
  old["standard_error_note"] = "block averaging";
  set_summary(dir, old);

  const RestatedSummary r = restate_errors(dir);
  EXPECT_TRUE(r.changed);
  EXPECT_NEAR(r.summary["chi"]["standard_error"].get<double>(), today["chi"]["standard_error"].get<double>(),
              1e-7 * today["chi"]["standard_error"].get<double>());
  EXPECT_EQ(r.summary["chi"]["standard_error_method"], today["chi"]["standard_error_method"]);
  write_restated(r);
  nlohmann::json written = summary_of(dir);
  EXPECT_EQ(written["errors_restated"]["replaced_standard_error"]["chi"], 0.001);
  EXPECT_EQ(written["errors_restated"]["run"]["standard_error"]["chi"], 0.001);
  EXPECT_EQ(written["errors_restated"]["run"]["standard_error_note"], "block averaging");
  EXPECT_EQ(written["standard_error_note"], standard_error_note);
  EXPECT_EQ(written["chi"]["mean"], today["chi"]["mean"]);
  EXPECT_EQ(written["wall_seconds"], today["wall_seconds"]);  // the run's other fields as written
  EXPECT_FALSE(restate_errors(dir).changed);

  written["h_m"]["big"]["standard_error"] = 0.5;
  set_summary(dir, written);
  const RestatedSummary again = restate_errors(dir);
  EXPECT_TRUE(again.changed);
  EXPECT_EQ(again.summary["errors_restated"]["replaced_standard_error"]["h_m.big"], 0.5);
  EXPECT_EQ(again.summary["errors_restated"]["run"]["standard_error"]["chi"], 0.001);
}

// with_drum's samples a run did not record (NaN, an old checkpoint's) are skipped as the run
// skipped them; a NaN anywhere else is refused.
TEST(RestateErrors, UnrecordedWithDrumSamplesAreSkippedOtherNonFiniteValuesRefused) {
  const std::string dir = finished_run("restate_nan");
  auto rows = csv_of(dir);
  const std::size_t wd = output::find_column(rows.front(), "with_drum");
  nlohmann::json s = summary_of(dir);
  const std::size_t n = s["chi"]["samples"].get<std::size_t>();
  double sum = 0;
  for (std::size_t i = rows.size() - n; i < rows.size(); ++i) {
    if (i < rows.size() - n + 3)
      rows[i][wd] = "nan";
    else
      sum += std::stod(rows[i][wd]) / s["discs"].get<double>();
  }
  s["with_drum_fraction"]["samples"] = n - 3;
  s["with_drum_fraction"]["samples_not_recorded"] = 3;
  s["with_drum_fraction"]["mean"] = sum / static_cast<double>(n - 3);
  set_summary(dir, s);
  set_csv(dir, rows);
  const RestatedSummary r = restate_errors(dir);
  EXPECT_EQ(r.summary["with_drum_fraction"]["samples"], n - 3);
  EXPECT_EQ(r.summary["with_drum_fraction"]["samples_not_recorded"], 3);

  rows.back()[output::find_column(rows.front(), "h_big_m")] = "nan";
  set_csv(dir, rows);
  EXPECT_NE(refusal(dir).find(": h_big_m = nan in the window's row at rotation"), std::string::npos) << refusal(dir);
}

// A series that is not the summary's: its window's mean differs from the recorded one, here by
// changing the last chi by 1e-5 of itself (5e-7 of the mean over 20 samples, 500 x the tolerance).
TEST(RestateErrors, ASeriesThatIsNotTheRunsIsRefusedNamingTheField) {
  const std::string dir = finished_run("restate_foreign");
  auto rows = csv_of(dir);
  std::string& chi = rows.back()[output::find_column(rows.front(), "chi")];
  std::ostringstream os;
  os.precision(10);
  os << std::stod(chi) * (1 + 1e-5);
  chi = os.str();
  set_csv(dir, rows);
  EXPECT_NE(refusal(dir).find(": chi: the window's rows of timeseries.csv average"), std::string::npos) << refusal(dir);
}

// Several folders: one that cannot be restated (no summary; a summary with a malformed count), and
// none is written (exit 2, naming the folder).
TEST(RestateErrors, TheCommandWritesNothingIfOneFolderFails) {
  const std::string good = finished_run("restate_cli");
  nlohmann::json old = summary_of(good);
  old["chi"]["standard_error"] = 0.001;
  set_summary(good, old);
  const std::string bad = fs::path(good).parent_path() / "not_a_run";
  fs::create_directories(bad);
  const auto r = run_drumdem({"restate-errors", good, bad, "--write"}, good + "/../cli.log");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("not_a_run/summary.json: cannot be read"), std::string::npos) << r.output;
  EXPECT_EQ(summary_of(good), old);

  const std::string malformed = fs::path(good).parent_path() / "malformed";
  fs::copy(good, malformed);
  nlohmann::json m = old;
  m["chi"]["samples"] = "twenty";
  set_summary(malformed, m);
  const auto r2 = run_drumdem({"restate-errors", good, malformed, "--write"}, good + "/../cli2.log");
  EXPECT_EQ(r2.status, 2) << r2.output;
  EXPECT_NE(r2.output.find(malformed + ": summary.json is not a finished run's"), std::string::npos) << r2.output;
  EXPECT_EQ(summary_of(good), old);

  const auto ok = run_drumdem({"restate-errors", good, "--write"}, good + "/../cli3.log");
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_NE(ok.output.find("summary.json rewritten"), std::string::npos) << ok.output;
  EXPECT_NE(summary_of(good)["chi"]["standard_error"], 0.001);
}

}  // namespace
}  // namespace drumdem::drum
