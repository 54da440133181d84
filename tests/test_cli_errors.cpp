// Bad input through the real executable: exit status 2, a message naming the key and the value,
// and no output file written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "tests/test_helpers.hpp"

namespace {

struct Result {
  int status;
  std::string output;
};

Result run(const std::string& args) {
  const std::string cmd = std::string(DRUMDEM_EXE) + " " + args + " 2>&1";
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
  const std::string path = ::testing::TempDir() + "cases_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".json";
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
  const Result r = run("collide --cases " + drumdem::testing::data_path("public_cases.json") + " --id P1 --id P7 --json " + out_json);
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string j = read(out_json);
  for (const char* key : {"\"P1\"", "\"P7\"", "\"t_c\"", "\"e_n\"", "\"xi_max\"", "\"reference\"", "\"energy\"",
                          "\"momentum_error\"", "\"e_t\"", "\"v_s_final\""})
    EXPECT_NE(j.find(key), std::string::npos) << key;
}

}  // namespace
