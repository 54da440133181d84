// Stop signals (src/drum/stop_signals.hpp, docs/checkpoint.md): SIGHUP stops a run as SIGTERM
// does, with a checkpoint and exit status 129, and the run resumes; the handlers are the run's
// only while it runs.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "src/drum/checkpoint.hpp"
#include "src/drum/drum_run.hpp"
#include "src/drum/scene_io.hpp"
#include "src/drum/stop_signals.hpp"
#include "tests/process_helpers.hpp"

namespace drumdem::drum {
namespace {

namespace fs = std::filesystem;
using testing::fresh_test_dir;
using testing::slurp;
using testing::spawn_drumdem;
using testing::wait_status;

const std::string small_scene = std::string(DRUMDEM_SCENES) + "/small_test.toml";

void (*handler_of(int sig))(int) {
  struct sigaction sa {};
  sigaction(sig, nullptr, &sa);
  return sa.sa_handler;
}

TEST(StopSignals, CatchSighupSigtermSigintAndRestoreTheHandlers) {
  for (const int sig : {SIGHUP, SIGTERM, SIGINT}) {
    const auto before = ::signal(sig, SIG_DFL);  // as in a shell's foreground job
    {
      const StopSignals stop;
      EXPECT_EQ(StopSignals::pending(), 0);
      ASSERT_EQ(::raise(sig), 0);  // would end the test process without the handler
      EXPECT_EQ(StopSignals::pending(), sig);
    }
    EXPECT_EQ(handler_of(sig), SIG_DFL) << signal_name(sig);
    ::signal(sig, before);
  }
  EXPECT_EQ(signal_name(SIGHUP), "SIGHUP");
  EXPECT_EQ(RunInterrupted(SIGHUP, "").exit_status(), 129);
}

// SIGHUP during the rotation (the terminal closed): exit status 129, a checkpoint of the rotating
// phase with timeseries.csv complete to it, and a resume that finishes.
TEST(StopSignals, SighupWritesACheckpointAndTheRunResumes) {
  const std::string dir = fresh_test_dir("sighup"), log = dir + ".log";
  const pid_t pid = spawn_drumdem({"run", small_scene, "--set", "fill.settle_max_s=0.02", "--set",
                                   "output.rotations=0.5", "--quiet", "--no-verify", "--out", dir},
                                  log);
  ASSERT_GT(pid, 0);
  // The first checkpoint is written when the rotation starts.
  ASSERT_TRUE(testing::wait_until([&] { return fs::exists(dir + "/checkpoint.bin"); })) << slurp(log);
  ASSERT_EQ(::kill(pid, SIGHUP), 0);
  EXPECT_EQ(wait_status(pid), 129) << slurp(log);
  EXPECT_NE(slurp(log).find("interrupted by SIGHUP"), std::string::npos) << slurp(log);
  const Checkpoint c = read_checkpoint(dir + "/checkpoint.bin");
  EXPECT_EQ(c.run.phase, RunPhase::rotating);
  EXPECT_LT(c.run.rotations, 0.5);
  EXPECT_EQ(fs::file_size(dir + "/timeseries.csv"), c.run.csv_bytes);

  const pid_t resume = spawn_drumdem({"run", "--resume", dir, "--quiet", "--no-verify"}, dir + "/resume.log");
  EXPECT_EQ(wait_status(resume), 0) << slurp(dir + "/resume.log");
  EXPECT_EQ(read_checkpoint(dir + "/checkpoint.bin").run.phase, RunPhase::finished);
}

TEST(StopSignals, AnIgnoredSighupStaysIgnored) {
  const auto before = ::signal(SIGHUP, SIG_IGN);
  {
    const StopSignals stop;
    EXPECT_EQ(handler_of(SIGHUP), SIG_IGN);
    ASSERT_EQ(::raise(SIGHUP), 0);
    EXPECT_EQ(StopSignals::pending(), 0);
  }
  EXPECT_EQ(handler_of(SIGHUP), SIG_IGN);
  ::signal(SIGHUP, before);
}

// `nohup drumdem run`: a hang-up leaves the run going; SIGTERM still stops it with a checkpoint.
TEST(StopSignals, UnderNohupSighupDoesNotStopTheRun) {
  const std::string dir = fresh_test_dir("nohup"), log = dir + ".log";
  const pid_t pid = spawn_drumdem({"run", small_scene, "--set", "fill.settle_max_s=0.02", "--set", "output.rotations=1",
                                   "--quiet", "--no-verify", "--out", dir},
                                  log, {SIGHUP});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(testing::wait_until([&] { return fs::exists(dir + "/checkpoint.bin"); })) << slurp(log);
  ASSERT_EQ(::kill(pid, SIGHUP), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  EXPECT_EQ(wait_status(pid), 143) << slurp(log);
  EXPECT_EQ(slurp(log).find("SIGHUP"), std::string::npos) << slurp(log);
}

TEST(StopSignals, ARunLeavesTheHandlersAsItFoundThem) {
  const std::string dir = fresh_test_dir("handlers");
  RunOptions o;
  o.out_dir = dir;
  o.quiet = true;
  void (*before[3])(int) = {handler_of(SIGHUP), handler_of(SIGTERM), handler_of(SIGINT)};
  run_drum(
      load_scene(small_scene, {"fill.settle_max_s=0", "output.rotations=0.002", "output.summary_last_rotations=0.002"}),
      o);
  EXPECT_EQ(handler_of(SIGHUP), before[0]);
  EXPECT_EQ(handler_of(SIGTERM), before[1]);
  EXPECT_EQ(handler_of(SIGINT), before[2]);
}

}  // namespace
}  // namespace drumdem::drum
