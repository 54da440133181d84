// drumdem bench's cache of prepared states (src/bench/prepared_state.hpp): an interrupted or
// killed preparation is never taken for a cache hit; the next call resumes it, and the state it
// leaves is the one an uninterrupted preparation leaves; one that cannot be resumed is prepared
// again from the start. And the thread count a benchmark reports (README "Commands").
#include <gtest/gtest.h>
#include <omp.h>
#include <signal.h>
#include <stdlib.h>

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
// steps), then 100 timed steps, on `threads` threads ("": no --threads).
std::vector<std::string> bench_args(const std::string& cache, const std::string& threads = "1") {
  std::vector<std::string> args = {"bench",     std::string(DRUMDEM_SCENES) + "/small_test.toml",
                                   "--set",     "fill.settle_max_s=0.01",
                                   "--set",     "drum.rotation_rpm=600",
                                   "--set",     "drum.spin_up_s=0.05",
                                   "--steps",   "100",
                                   "--repeats", "1",
                                   "--json",    "--cache",
                                   cache};
  if (!threads.empty()) args.insert(args.end(), {"--threads", threads});
  return args;
}

// The one bench-<hash> folder of a cache ("" while there is none).
std::string entry_of(const std::string& cache) {
  for (const auto& e : fs::directory_iterator(cache))
    if (e.is_directory()) return e.path().string();
  return "";
}

// The JSON result a benchmark printed to `log` (stderr's notes, if any, come first).
nlohmann::json json_of(const std::string& log) {
  const std::string out = slurp(log);
  const auto brace = out.find('{');
  if (brace == std::string::npos) return nlohmann::json::object();
  return nlohmann::json::parse(out.substr(brace), nullptr, false);
}

// Runs the benchmark to its end; its JSON result.
nlohmann::json bench(const std::string& cache, const std::string& log, const std::string& threads = "1") {
  EXPECT_EQ(wait_status(spawn_drumdem(bench_args(cache, threads), log)), 0) << slurp(log);
  return json_of(log);
}

// Starts a benchmark in an empty cache and sends `signal` once its preparation has written its
// first checkpoint (when its rotation starts), as a time limit would; the cache entry's folder.
std::string interrupt_preparation(const std::string& cache, int signal) {
  const std::string log = cache + "_interrupted.log";
  const pid_t pid = spawn_drumdem(bench_args(cache), log);
  EXPECT_GT(pid, 0);
  EXPECT_TRUE(testing::wait_until([&] {
    return !entry_of(cache).empty() && fs::exists(entry_of(cache) + "/checkpoint.bin");
  })) << slurp(log);
  EXPECT_EQ(::kill(pid, signal), 0);
  const testing::Ended e = testing::wait_child(pid);
  if (signal == SIGKILL) {
    EXPECT_EQ(e.signal, SIGKILL) << slurp(log);
  } else {
    EXPECT_EQ(e.exit_status, 128 + signal) << slurp(log);
    EXPECT_NE(slurp(log).find("resumes it"), std::string::npos) << slurp(log);
  }
  const std::string entry = entry_of(cache);
  EXPECT_FALSE(fs::exists(entry + "/prepared.bin"));
  return entry;
}

// The cache entry of a finished preparation: prepared.bin, finished.
void expect_finished_entry(const std::string& entry) {
  const drum::Checkpoint prepared = drum::read_checkpoint(entry + "/prepared.bin");
  EXPECT_EQ(prepared.run.phase, drum::RunPhase::finished);
  EXPECT_GE(prepared.run.rotations, prepared.run.rotations_target);
}

TEST(BenchCache, AnInterruptedPreparationIsResumedNotTakenForACacheHit) {
  const std::string cache = fresh_test_dir("bench_cache");
  const std::string entry = interrupt_preparation(cache, SIGTERM);
  EXPECT_NE(drum::read_checkpoint(entry + "/checkpoint.bin").run.phase, drum::RunPhase::finished);

  const nlohmann::json resumed = bench(cache, cache + "_resumed.log");
  EXPECT_EQ(resumed.value("cache_hit", true), false) << resumed;
  EXPECT_EQ(resumed.value("prepared_state", ""), "resumed") << resumed;
  expect_finished_entry(entry);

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

// A kill (a time limit's SIGKILL, a crash) writes nothing more; the last checkpoint is resumed.
TEST(BenchCache, AKilledPreparationIsResumedNotTakenForACacheHit) {
  const std::string cache = fresh_test_dir("bench_cache_killed");
  const std::string entry = interrupt_preparation(cache, SIGKILL);
  const nlohmann::json resumed = bench(cache, cache + "_resumed.log");
  EXPECT_EQ(resumed.value("cache_hit", true), false) << resumed;
  EXPECT_EQ(resumed.value("prepared_state", ""), "resumed") << resumed;
  expect_finished_entry(entry);
}

// Interrupts a preparation, damages its folder (damage(entry)) so that it cannot be resumed, and
// expects the next call to say `note` and prepare it again from the start, not refuse the folder
// as a run folder with results in it.
template <class Damage>
void expect_prepared_again_from_the_start(const std::string& name, Damage damage, const std::string& note) {
  const std::string cache = fresh_test_dir(name);
  const std::string entry = interrupt_preparation(cache, SIGTERM);
  damage(entry);
  const nlohmann::json again = bench(cache, cache + "_again.log");
  EXPECT_NE(slurp(cache + "_again.log").find(note), std::string::npos) << slurp(cache + "_again.log");
  EXPECT_EQ(again.value("prepared_state", ""), "new") << again;
  expect_finished_entry(entry);
}

// Its checkpoint cut short (as of an older format: unreadable).
TEST(BenchCache, AnUnreadableCheckpointIsPreparedAgainFromTheStart) {
  expect_prepared_again_from_the_start(
      "bench_cache_unreadable",
      [](const std::string& entry) {
        testing::spit(entry + "/checkpoint.bin", slurp(entry + "/checkpoint.bin").substr(0, 100));
      },
      "ignoring an unusable cached state");
}

// Its time series gone: drumdem run refuses to resume such a checkpoint.
TEST(BenchCache, APreparationThatCannotBeResumedIsPreparedAgainFromTheStart) {
  expect_prepared_again_from_the_start(
      "bench_cache_no_series", [](const std::string& entry) { fs::remove(entry + "/timeseries.csv"); },
      "cannot be resumed");
}

// A prepared.bin that is not a finished preparation (here unreadable) is never a hit: the finished
// preparation beside it is taken over and written as the entry again.
TEST(BenchCache, AnUnusableEntryIsNeverACacheHit) {
  const std::string cache = fresh_test_dir("bench_cache_entry");
  EXPECT_EQ(bench(cache, cache + "_first.log").value("prepared_state", ""), "new");
  const std::string entry = entry_of(cache);
  testing::spit(entry + "/prepared.bin", "not a checkpoint");
  const nlohmann::json again = bench(cache, cache + "_again.log");
  EXPECT_EQ(again.value("cache_hit", true), false) << again;
  EXPECT_EQ(again.value("prepared_state", ""), "resumed") << again;
  expect_finished_entry(entry);
  EXPECT_EQ(bench(cache, cache + "_cached.log").value("prepared_state", ""), "cached");
}

// Two benchmarks of one scene at once (as one per integrator would be: both time the same
// Verlet-prepared flow): one prepares, the other waits for it and takes the finished entry.
TEST(BenchCache, TwoBenchesOfOneSceneAtOnceRunOnePreparation) {
  const std::string cache = fresh_test_dir("bench_cache_two");
  const pid_t first = spawn_drumdem(bench_args(cache), cache + "_first.log");
  std::vector<std::string> arkode = bench_args(cache);
  arkode.insert(arkode.end(), {"--set", "integrator=arkode"});
  ASSERT_TRUE(testing::wait_until([&] { return !entry_of(cache).empty(); }));  // the first is preparing
  const pid_t second = spawn_drumdem(arkode, cache + "_second.log");
  EXPECT_EQ(wait_status(first), 0) << slurp(cache + "_first.log");
  EXPECT_EQ(wait_status(second), 0) << slurp(cache + "_second.log");
  EXPECT_EQ(json_of(cache + "_first.log").value("prepared_state", ""), "new") << slurp(cache + "_first.log");
  EXPECT_EQ(json_of(cache + "_second.log").value("prepared_state", ""), "cached") << slurp(cache + "_second.log");
  expect_finished_entry(entry_of(cache));
}

// As the README says: every core unless --threads N or OMP_NUM_THREADS says otherwise.
TEST(BenchCache, BenchUsesEveryCoreUnlessTold) {
  const std::string cache = fresh_test_dir("bench_cache_threads");
  const char* was = std::getenv("OMP_NUM_THREADS");
  const std::string saved = was ? was : "";
  ::unsetenv("OMP_NUM_THREADS");
  EXPECT_EQ(bench(cache, cache + "_every.log", "").value("threads", 0), omp_get_num_procs());
  EXPECT_EQ(bench(cache, cache + "_flag.log", "1").value("threads", 0), 1);
  ::setenv("OMP_NUM_THREADS", "1", 1);
  EXPECT_EQ(bench(cache, cache + "_env.log", "").value("threads", 0), 1);
  if (was)
    ::setenv("OMP_NUM_THREADS", saved.c_str(), 1);
  else
    ::unsetenv("OMP_NUM_THREADS");
}

}  // namespace
}  // namespace drumdem
