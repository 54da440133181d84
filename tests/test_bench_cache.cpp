// drumdem bench's cache of prepared states (src/bench/prepared_state.hpp): an interrupted
// preparation is never taken for a cache hit; the next call resumes it, and the state it leaves
// is the one an uninterrupted preparation leaves.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/drum/checkpoint.hpp"
#include "tests/process_helpers.hpp"

namespace drumdem {
namespace {

namespace fs = std::filesystem;
using testing::fresh_test_dir;
using testing::slurp;
using testing::spawn_drumdem;
using testing::wait_status;

// A quick preparation: a short settling, the spin-up and one rotation at 600 rpm (about 60,000
// steps), then 100 timed steps.
std::vector<std::string> bench_args(const std::string& cache) {
  return {"bench",     std::string(DRUMDEM_SCENES) + "/small_test.toml",
          "--set",     "fill.settle_max_s=0.01",
          "--set",     "drum.rotation_rpm=600",
          "--set",     "drum.spin_up_s=0.05",
          "--steps",   "100",
          "--repeats", "1",
          "--threads", "1",
          "--json",    "--cache",
          cache};
}

// The one bench-<hash> folder of a cache ("" while there is none).
std::string entry_of(const std::string& cache) {
  for (const auto& e : fs::directory_iterator(cache))
    if (e.is_directory()) return e.path().string();
  return "";
}

// Runs the benchmark to its end; its JSON result.
nlohmann::json bench(const std::string& cache, const std::string& log) {
  EXPECT_EQ(wait_status(spawn_drumdem(bench_args(cache), log)), 0) << slurp(log);
  const std::string out = slurp(log);
  const auto brace = out.find('{');  // stderr's notes (if any) come first
  if (brace == std::string::npos) return nlohmann::json::object();
  return nlohmann::json::parse(out.substr(brace), nullptr, false);
}

TEST(BenchCache, AnInterruptedPreparationIsResumedNotTakenForACacheHit) {
  const std::string cache = fresh_test_dir("bench_cache"), log = cache + ".log";
  const pid_t pid = spawn_drumdem(bench_args(cache), log);
  ASSERT_GT(pid, 0);
  // The preparation's first checkpoint is written when its rotation starts: stop it there, as a
  // time limit (SIGTERM) would.
  ASSERT_TRUE(testing::wait_until([&] {
    return !entry_of(cache).empty() && fs::exists(entry_of(cache) + "/checkpoint.bin");
  })) << slurp(log);
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  EXPECT_EQ(wait_status(pid), 143) << slurp(log);
  EXPECT_NE(slurp(log).find("resumes it"), std::string::npos) << slurp(log);
  const std::string entry = entry_of(cache);
  EXPECT_FALSE(fs::exists(entry + "/prepared.bin"));
  EXPECT_NE(drum::read_checkpoint(entry + "/checkpoint.bin").run.phase, drum::RunPhase::finished);

  const nlohmann::json resumed = bench(cache, cache + "_resumed.log");
  EXPECT_EQ(resumed.value("cache_hit", true), false) << resumed;
  EXPECT_EQ(resumed.value("prepared_state", ""), "resumed") << resumed;
  const drum::Checkpoint prepared = drum::read_checkpoint(entry + "/prepared.bin");
  EXPECT_EQ(prepared.run.phase, drum::RunPhase::finished);
  EXPECT_GE(prepared.run.rotations, prepared.run.rotations_target);

  const nlohmann::json cached = bench(cache, cache + "_cached.log");
  EXPECT_EQ(cached.value("cache_hit", false), true) << cached;
  EXPECT_EQ(cached.value("prepared_state", ""), "cached") << cached;

  // Verlet resumes bit for bit: the resumed preparation is the uninterrupted one.
  const std::string other = fresh_test_dir("bench_cache_whole");
  const nlohmann::json whole = bench(other, other + ".log");
  EXPECT_EQ(whole.value("prepared_state", ""), "new") << whole;
  EXPECT_TRUE(slurp(entry_of(other) + "/prepared.bin") == slurp(entry + "/prepared.bin"))
      << "the resumed preparation differs from an uninterrupted one";
}

}  // namespace
}  // namespace drumdem
