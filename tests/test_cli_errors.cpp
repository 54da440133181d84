// The real executable: bad input gets exit status 2, a message naming the key and the value, and
// no output file written; `run` says (and uses) its thread count, and --quiet keeps it quiet.
#include <gtest/gtest.h>
#include <omp.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/terminal_helpers.hpp"
#include "tests/test_helpers.hpp"

namespace {

struct Result {
  int status;
  std::string output;
};

// drumdem with args (after `prefix`, e.g. an environment setting), stdout and stderr together.
Result run(const std::string& args, const std::string& prefix = "", const std::string& more_args = "") {
  const std::string cmd = prefix + " " + std::string(DRUMDEM_EXE) + " " + args + " " + more_args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A copy of the public cases with one input of P1 replaced by raw JSON text.
std::string mutated_cases(const std::string& key, const std::string& raw_value) {
  std::string text = read(drumdem::testing::data_path("public_cases.json"));
  const std::regex re("\"" + key + "\": [^,\\n}]+");
  // the key is written out again rather than as $1: "$1" followed by a digit would read as $10
  text = std::regex_replace(text, re, "\"" + key + "\": " + raw_value, std::regex_constants::format_first_only);
  // one file per test: ctest runs the tests in parallel
  const std::string path =
      ::testing::TempDir() + "cases_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".json";
  std::ofstream(path) << text;
  return path;
}

void expect_rejected(const std::string& cases, const std::string& key, const std::string& value) {
  const std::string out_json = ::testing::TempDir() + "never_written_" +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".json";
  std::filesystem::remove(out_json);
  const Result r = run("collide --cases " + cases + " --json " + out_json);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(key), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(value), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out_json));
}

TEST(CliErrors, ZeroRadius) { expect_rejected(mutated_cases("r_i", "0.0"), "r_i", "0"); }
TEST(CliErrors, NegativeRadius) { expect_rejected(mutated_cases("r_j", "-0.001"), "r_j", "-0.001"); }
TEST(CliErrors, PoissonTooLarge) { expect_rejected(mutated_cases("nu_i", "0.5"), "nu_i", "0.5"); }
TEST(CliErrors, PoissonTooSmall) { expect_rejected(mutated_cases("nu_i", "-1.0"), "nu_i", "-1"); }
TEST(CliErrors, ZeroModulus) { expect_rejected(mutated_cases("E_i", "0"), "E_i", "0"); }
TEST(CliErrors, NegativeDissipation) { expect_rejected(mutated_cases("A", "-1e-6"), "A", "-1e-06"); }
TEST(CliErrors, UnknownPartner) { expect_rejected(mutated_cases("partner", "\"sphere\""), "partner", "sphere"); }
TEST(CliErrors, UnknownEndCriterion) {
  expect_rejected(mutated_cases("end_criterion", "\"velocity\""), "end_criterion", "velocity");
}
TEST(CliErrors, MissingKey) {
  std::string text = read(drumdem::testing::data_path("public_cases.json"));
  text = std::regex_replace(text, std::regex("\"rho_i\": [^,]+,"), "", std::regex_constants::format_first_only);
  const std::string path = ::testing::TempDir() + "cases_missing.json";
  std::ofstream(path) << text;
  expect_rejected(path, "rho_i", "missing");
}
// JSON leaves a repeated key to the reader; the case file's reader refuses it (the last one won).
TEST(CliErrors, KeyGivenTwice) { expect_rejected(mutated_cases("r_i", "0.001, \"r_i\": 0.002"), "\"r_i\"", "twice"); }
TEST(CliErrors, UnreadableFile) { expect_rejected("/nonexistent/cases.json", "--cases", "/nonexistent/cases.json"); }
TEST(CliErrors, NotJson) {
  const std::string path = ::testing::TempDir() + "not_json.json";
  std::ofstream(path) << "{ cases: [ oops";
  expect_rejected(path, path, "JSON");
}

TEST(CliErrors, NonPositiveStep) {
  for (const char* dt : {"0", "-1e-7"}) {
    const std::string out_json = ::testing::TempDir() + "never_written_dt.json";
    std::filesystem::remove(out_json);
    const Result r = run("collide --cases " + drumdem::testing::data_path("public_cases.json") + " --dt " + dt +
                         " --json " + out_json);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--dt"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out_json));
  }
}

TEST(CliErrors, UnknownIntegrator) {
  const Result r = run("collide --cases " + drumdem::testing::data_path("public_cases.json") + " --integrator rk99");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("rk99"), std::string::npos) << r.output;
}

TEST(Cli, JsonOutputHasTheSchemaNames) {
  const std::string out_json = ::testing::TempDir() + "p1.json";
  const Result r = run("collide --cases " + drumdem::testing::data_path("public_cases.json") +
                       " --id P1 --id P7 --json " + out_json);
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string j = read(out_json);
  for (const char* key : {"\"P1\"", "\"P7\"", "\"t_c\"", "\"e_n\"", "\"xi_max\"", "\"reference\"", "\"energy\"",
                          "\"momentum_error\"", "\"e_t\"", "\"v_s_final\""})
    EXPECT_NE(j.find(key), std::string::npos) << key;
}

// ---- run: threads, --quiet, progress -------------------------------------------------------

// A run of a few milliseconds of simulated time: no settling, 0.02 rotations sampled every 0.005,
// at t_c/100, a step that passes the gate (test_gate.cpp) that `run` runs first.
std::string quick_run(const std::string& name) {
  const std::string out = ::testing::TempDir() + "quick_run_" + name;
  std::filesystem::remove_all(out);
  return "run " + std::string(DRUMDEM_SCENES) +
         "/small_test.toml --set fill.settle_max_s=0 --set output.rotations=0.02 --set time_step.fraction_of_tc=0.01 " +
         "--set output.sample_every_rotations=0.005 --set output.summary_last_rotations=0.01 --out " + out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

TEST(Cli, ThreadsHelpSaysEveryCoreByDefault) {
  for (const char* command : {"run", "bench"}) {
    const Result r = run(std::string(command) + " --help");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto at = r.output.find("--threads");
    ASSERT_NE(at, std::string::npos) << r.output;
    const std::string help = r.output.substr(at, r.output.find('\n', r.output.find('\n', at) + 1) - at);
    EXPECT_NE(help.find("OMP_NUM_THREADS, else every core"), std::string::npos) << help;
    EXPECT_EQ(help.find("default 1"), std::string::npos) << help;
  }
}

// As the help says: every core (OpenMP's count of processors) unless OMP_NUM_THREADS or --threads.
TEST(Cli, RunUsesEveryCoreUnlessTold) {
  const Result every = run("", "env -u OMP_NUM_THREADS", quick_run("every"));
  ASSERT_EQ(every.status, 0) << every.output;
  EXPECT_NE(every.output.find(", " + std::to_string(omp_get_num_procs()) + " thread(s)"), std::string::npos)
      << every.output;
  const Result env = run("", "OMP_NUM_THREADS=1", quick_run("env"));
  EXPECT_NE(env.output.find(", 1 thread(s)"), std::string::npos) << env.output;
  const Result flag = run("", "env -u OMP_NUM_THREADS", quick_run("flag") + " --threads 1");
  EXPECT_NE(flag.output.find(", 1 thread(s)"), std::string::npos) << flag.output;
}

// --quiet: errors, warnings and the final one-line result only.
TEST(Cli, QuietRunPrintsTheResultLineOnly) {
  const Result r = run(quick_run("quiet") + " --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<std::string> lines = lines_of(r.output);
  ASSERT_EQ(lines.size(), 1u) << r.output;
  EXPECT_EQ(lines[0].rfind("drumdem run: 0.02", 0), 0u) << r.output;
  EXPECT_NE(lines[0].find("rotations in"), std::string::npos) << r.output;
}

// --quiet on a terminal as well: no bar, no scene, the result line only.
TEST(Cli, QuietRunOnATerminalPrintsTheResultLineOnly) {
  DRUMDEM_REQUIRE_PSEUDO_TERMINAL();
  const auto r =
      drumdem::testing::run_on_terminal(std::string(DRUMDEM_EXE) + " " + quick_run("quiet_tty") + " --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  const std::vector<std::string> lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("drumdem run: 0.02", 0), 0u) << r.err;
}

// Without --quiet on a terminal: the scene, then the live bar redrawn in place, no plain lines.
TEST(Cli, RunOnATerminalDrawsTheLiveBar) {
  DRUMDEM_REQUIRE_PSEUDO_TERMINAL();
  const auto r = drumdem::testing::run_on_terminal(std::string(DRUMDEM_EXE) + " " + quick_run("tty"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("---- resolved scene ----"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\r[########################] 0.0200/0.02 rotations"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("elapsed"), std::string::npos) << r.err;  // a plain progress line's word
}

// Without --quiet and with stderr not a terminal (here a pipe): the resolved scene, then at most
// one progress line per sample (every 0.005 rotations), never a redrawn bar.
TEST(Cli, RunToAPipePrintsAtMostOneProgressLinePerSample) {
  const Result r = run(quick_run("pipe"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("---- resolved scene ----"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << r.output;
  std::vector<double> done;
  for (const std::string& l : lines_of(r.output))
    if (l.find("/0.02 rotations") != std::string::npos) done.push_back(std::stod(l));
  ASSERT_GE(done.size(), 1u) << r.output;
  EXPECT_LE(done.size(), 4u) << r.output;
  for (std::size_t k = 0; k < done.size(); ++k) {
    EXPECT_NEAR(std::remainder(done[k], 0.005), 0.0, 1e-12) << done[k];  // at a sample
    if (k > 0) {
      EXPECT_GT(done[k], done[k - 1]);
    }
  }
}

}  // namespace
