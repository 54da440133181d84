// Faults through the real executable (docs/reliability.md): a run killed with SIGKILL at random
// moments, and while it writes a checkpoint, always leaves a checkpoint that loads, and resuming
// gives the result of a run never interrupted, bit for bit; a full disk, an unwritable output
// folder and a folder where a file should go end with exit status 4 and a message naming the path,
// and leave earlier output intact; the temporaries a kill leaves are removed by the next run.
#include <gtest/gtest.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/mount.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "src/drum/checkpoint.hpp"
#include "tests/process_helpers.hpp"

namespace drumdem {
namespace {

namespace fs = std::filesystem;
using namespace drumdem::testing;
using Clock = std::chrono::steady_clock;

const std::string small_scene = std::string(DRUMDEM_SCENES) + "/small_test.toml";

std::string fresh(const std::string& name) { return fresh_dir("drumdem_test_faults", name); }

// The fault scene: the small test scene made short (settling 0.02 s, dt = t_c/20, a 0.02 s spin-up,
// 0.15 rotations), with a checkpoint every 0.01 rotation: 15 checkpoints in about 10^4 steps.
std::vector<std::string> fault_run(const std::string& out, const std::string& rotations = "0.15") {
  return {"run",         small_scene,
          "--quiet",
          "--no-verify",  // the gate is not what this tests
          "--threads",   "1",
          "--set",       "fill.settle_max_s=0.02",
          "--set",       "time_step.fraction_of_tc=0.05",
          "--set",       "drum.spin_up_s=0.02",
          "--set",       "output.rotations=" + rotations,
          "--set",       "output.sample_every_rotations=0.03",
          "--set",       "output.checkpoint_every_rotations=0.01",
          "--set",       "output.summary_last_rotations=" + rotations,
          "--out",       out};
}
std::vector<std::string> resume(const std::string& dir) {
  return {"run", "--resume", dir, "--quiet", "--no-verify", "--threads", "1"};
}

// The uninterrupted run of the fault scene, and how long it took.
struct Reference {
  std::string dir;
  double seconds = 0;
};
const Reference& reference() {
  static const Reference r = [] {
    Reference ref{fresh("reference")};
    const auto t0 = Clock::now();
    const Finished f = run_drumdem(fault_run(ref.dir), ref.dir + "/../drumdem_test_faults_reference.log");
    ref.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    EXPECT_EQ(f.status, 0) << f.output;
    return ref;
  }();
  return r;
}

// Files named *.tmp.* under dir.
std::vector<std::string> temporaries(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().filename().string().find(".tmp.") != std::string::npos) out.push_back(it->path().string());
  return out;
}

unsigned env_or(const char* name, unsigned fallback) {
  const char* v = std::getenv(name);
  return v && *v ? static_cast<unsigned>(std::strtoul(v, nullptr, 10)) : fallback;
}

// SIGKILLs pid as soon as it creates its nth checkpoint temporary in dir (watched with inotify, so
// the kill lands while that checkpoint is being written or synced). False if it ended first.
bool kill_at_checkpoint_write(pid_t pid, int inotify_fd, int nth) {
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  int seen = 0;
  alignas(inotify_event) char buf[4096];
  while (Clock::now() < deadline) {
    pollfd p{inotify_fd, POLLIN, 0};
    if (::poll(&p, 1, 20) > 0) {
      const ssize_t n = ::read(inotify_fd, buf, sizeof buf);
      for (ssize_t at = 0; at < n;) {
        const auto* e = reinterpret_cast<const inotify_event*>(buf + at);
        if (e->len && std::string(e->name).starts_with("checkpoint.bin.tmp.") && ++seen == nth)
          return ::kill(pid, SIGKILL) == 0;
        at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
      }
    }
    siginfo_t info{};
    if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid)
      return false;  // it has ended (left to be reaped by the caller)
  }
  return false;
}

// SIGKILL at random moments, every other one the moment a checkpoint write begins, each killed run
// resumed (and killed again) until it finishes; every finished run must equal the uninterrupted one.
// DRUMDEM_KILL_TRIALS (default 24) sets the number of kills, DRUMDEM_KILL_SEED the random seed.
TEST(Faults, KilledRunsAlwaysResumeToTheUninterruptedResult) {
  const Reference& ref = reference();
  ASSERT_GT(ref.seconds, 0);
  const unsigned trials = env_or("DRUMDEM_KILL_TRIALS", 24), seed = env_or("DRUMDEM_KILL_SEED", std::random_device{}());
  std::cout << "kill trials " << trials << ", DRUMDEM_KILL_SEED=" << seed << ", uninterrupted run " << ref.seconds
            << " s\n";
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> moment(0.0, 1.1 * ref.seconds);
  unsigned kills = 0, at_write = 0, temporary_left = 0, before_first_checkpoint = 0, finished = 0, chain = 0;
  std::string dir = fresh("chain0");
  bool has_checkpoint = false;
  std::uint64_t last_steps = 0;  // of the chain's last checkpoint: a kill never takes a run back
  auto next_chain = [&] {
    dir = fresh("chain" + std::to_string(++chain));
    has_checkpoint = false;
    last_steps = 0;
  };
  auto check_finished = [&](const Finished& f) {
    ASSERT_EQ(f.status, 0) << f.output;
    for (const std::string& t : temporaries(dir)) ADD_FAILURE() << "left behind: " << t;
    expect_same_run_outputs(ref.dir, dir);
    ++finished;
  };
  while (kills < trials) {
    SCOPED_TRACE("kill " + std::to_string(kills) + " in " + dir + " (seed " + std::to_string(seed) + ")");
    const bool during_write = kills % 2 == 1;
    const int watch = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    ASSERT_GE(watch, 0);
    ASSERT_GE(::inotify_add_watch(watch, dir.c_str(), IN_CREATE), 0);
    const std::string log = dir + "/run_" + std::to_string(kills) + ".log";  // beside the outputs
    const pid_t pid = spawn_drumdem(has_checkpoint ? resume(dir) : fault_run(dir), log);
    ASSERT_GT(pid, 0);
    if (during_write) {
      kill_at_checkpoint_write(pid, watch, 2 + static_cast<int>(rng() % 2));  // the 2nd or 3rd: progress each time
    } else {
      std::this_thread::sleep_for(std::chrono::duration<double>(moment(rng)));
      ::kill(pid, SIGKILL);  // a no-op if it has ended
    }
    ::close(watch);
    const Ended e = wait_child(pid);
    if (e.signal != SIGKILL) {  // it finished before the kill
      check_finished({e.exit_status, slurp(log)});
      next_chain();
      continue;
    }
    ++kills;
    const bool left = !temporaries(dir).empty();
    if (during_write) {
      ++at_write;
      temporary_left += left;
    }
    const std::string path = dir + "/checkpoint.bin";
    if (!fs::exists(path)) {  // killed before the first checkpoint (settling): nothing to resume
      ++before_first_checkpoint;
      next_chain();
      continue;
    }
    drum::Checkpoint c;
    ASSERT_NO_THROW(c = drum::read_checkpoint(path)) << "the last checkpoint does not load";
    if (c.run.phase != drum::RunPhase::settling) {
      EXPECT_GE(fs::file_size(dir + "/timeseries.csv"), c.run.csv_bytes);
    }
    EXPECT_GE(c.run.steps, last_steps) << "the checkpoint went back";
    last_steps = c.run.steps;
    has_checkpoint = true;
  }
  if (has_checkpoint) {  // the last chain to its end
    const std::string log = dir + "/run_last.log";
    const Finished f = run_drumdem(resume(dir), log);
    check_finished(f);
  }
  std::cout << kills << " kills (" << at_write << " as a checkpoint write began, " << temporary_left
            << " of them leaving its temporary; " << before_first_checkpoint << " before the first checkpoint); "
            << finished << " resumed runs finished, each identical to the uninterrupted run\n";
  EXPECT_GE(kills, 20u);
  EXPECT_GE(finished, 1u);
  EXPECT_GE(temporary_left, 1u) << "no kill landed inside a checkpoint write";
}

// ---------------------------------------------------------------------------------------------
// A full disk and unwritable folders.

// A tmpfs of `bytes` mounted at a fresh folder, in a mount namespace of this test process alone (it
// goes away with the process); empty if this process may not mount (not root, no CAP_SYS_ADMIN).
std::string private_tmpfs(const std::string& name, std::size_t bytes) {
  static const bool unshared =
      ::unshare(CLONE_NEWNS) == 0 && ::mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) == 0;
  if (!unshared) return "";
  const std::string dir = fresh(name);
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, ("size=" + std::to_string(bytes)).c_str()) != 0) return "";
  return dir;
}

// Fills the file system of dir with 4 KiB files until it is full, then frees `pages` of them.
void fill_leaving_pages(const std::string& dir, int pages) {
  const std::string block(4096, 'x');
  std::vector<std::string> files;
  for (int k = 0;; ++k) {
    const std::string f = dir + "/filler_" + std::to_string(k);
    std::FILE* out = std::fopen(f.c_str(), "wb");
    if (!out) break;
    const bool whole = std::fwrite(block.data(), 1, block.size(), out) == block.size();
    if (std::fclose(out) != 0 || !whole) {
      fs::remove(f);
      break;
    }
    files.push_back(f);
  }
  ASSERT_GT(files.size(), static_cast<std::size_t>(pages));
  for (int k = 0; k < pages; ++k) fs::remove(files[files.size() - 1 - static_cast<std::size_t>(k)]);
}

void remove_fillers(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().starts_with("filler_")) fs::remove(e.path());
}

// The disk fills up while a run is in progress: the next checkpoint cannot be written. Exit status
// 4 naming the checkpoint and the reason; the previous checkpoint is untouched and no temporary is
// left; once there is room again, resuming gives the uninterrupted result.
TEST(Faults, AFullDiskStopsTheRunWithExitFourAndLosesNothing) {
  const std::string mnt = private_tmpfs("full", 2u << 20);
  if (mnt.empty()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root or CAP_SYS_ADMIN)";
  const std::string out = mnt + "/out";
  fs::create_directories(out);
  const pid_t pid = spawn_drumdem(fault_run(out), mnt + "/first.log");
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while (!fs::exists(out + "/checkpoint.bin") && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(fs::exists(out + "/checkpoint.bin"));
  ::kill(pid, SIGTERM);  // stops after the step in progress, with a checkpoint (exit 143)
  ASSERT_EQ(wait_status(pid), 143) << slurp(mnt + "/first.log");
  const std::string before = slurp(out + "/checkpoint.bin");

  fill_leaving_pages(mnt, 3);  // room for scene.toml and a few rows, not for a checkpoint
  const Finished full = run_drumdem(resume(out), mnt + "/../drumdem_test_faults_full.log");
  EXPECT_EQ(full.status, 4) << full.output;
  EXPECT_NE(full.output.find("drumdem: output error: cannot write " + out + "/checkpoint.bin (writing " + out +
                             "/checkpoint.bin.tmp."),
            std::string::npos)
      << full.output;
  EXPECT_NE(full.output.find("No space left on device"), std::string::npos) << full.output;
  EXPECT_NE(full.output.find("the checkpoint.bin there before, if any, is left as it was"), std::string::npos);
  EXPECT_TRUE(slurp(out + "/checkpoint.bin") == before) << "the previous checkpoint changed";
  EXPECT_NO_THROW(drum::read_checkpoint(out + "/checkpoint.bin"));
  EXPECT_TRUE(temporaries(out).empty());

  remove_fillers(mnt);
  const Finished again = run_drumdem(resume(out), mnt + "/../drumdem_test_faults_full_again.log");
  ASSERT_EQ(again.status, 0) << again.output;
  expect_same_run_outputs(reference().dir, out);
}

// `collide --json` onto a full disk keeps the earlier file.
TEST(Faults, CollideJsonOntoAFullDiskIsExitFourAndKeepsTheEarlierFile) {
  const std::string mnt = private_tmpfs("full_json", 1u << 20);
  if (mnt.empty()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root or CAP_SYS_ADMIN)";
  const std::vector<std::string> collide = {
      "collide", "--cases",       std::string(DRUMDEM_TEST_DATA) + "/public_cases.json", "--id", "P1",
      "--json",  mnt + "/p1.json"};
  ASSERT_EQ(run_drumdem(collide, mnt + "/../drumdem_test_faults_json1.log").status, 0);
  const std::string earlier = slurp(mnt + "/p1.json");
  fill_leaving_pages(mnt, 0);
  const Finished f = run_drumdem(collide, mnt + "/../drumdem_test_faults_json2.log");
  EXPECT_EQ(f.status, 4) << f.output;
  EXPECT_NE(f.output.find("cannot write " + mnt + "/p1.json"), std::string::npos) << f.output;
  EXPECT_NE(f.output.find("No space left on device"), std::string::npos) << f.output;
  EXPECT_TRUE(slurp(mnt + "/p1.json") == earlier);
  EXPECT_TRUE(temporaries(mnt).empty());
}

// --out under a regular file, and (where a read-only tmpfs can be mounted) on a read-only folder
// holding an earlier run: exit 4 naming the folder; the earlier run is untouched.
TEST(Faults, AnUnwritableOutputFolderIsExitFourNamingIt) {
  const std::string dir = fresh("unwritable");
  spit(dir + "/a_file", "not a folder\n");
  Finished f = run_drumdem(fault_run(dir + "/a_file/out"), dir + "/../drumdem_test_faults_notdir.log");
  EXPECT_EQ(f.status, 4) << f.output;
  EXPECT_NE(f.output.find("drumdem: output error: cannot create directories: Not a directory [" + dir + "/a_file/out]"),
            std::string::npos)
      << f.output;

  if (::geteuid() != 0) {  // root writes through permissions; a read-only mount stops it below
    fs::create_directories(dir + "/locked");
    fs::permissions(dir + "/locked", fs::perms::owner_read | fs::perms::owner_exec);
    f = run_drumdem(fault_run(dir + "/locked"), dir + "/../drumdem_test_faults_locked.log");
    EXPECT_EQ(f.status, 4) << f.output;
    EXPECT_NE(f.output.find("cannot write " + dir + "/locked/scene.toml"), std::string::npos) << f.output;
    EXPECT_NE(f.output.find("Permission denied"), std::string::npos) << f.output;
  }

  const std::string mnt = private_tmpfs("readonly", 4u << 20);
  if (mnt.empty()) GTEST_SKIP() << "cannot mount a tmpfs here: the read-only case is not tried";
  fs::copy(reference().dir, mnt + "/earlier", fs::copy_options::recursive);
  ASSERT_EQ(::mount(nullptr, mnt.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr), 0);
  const std::string earlier = slurp(mnt + "/earlier/checkpoint.bin");
  f = run_drumdem(resume(mnt + "/earlier"), dir + "/../drumdem_test_faults_ro.log");
  EXPECT_EQ(f.status, 4) << f.output;
  EXPECT_NE(f.output.find("cannot write " + mnt + "/earlier/scene.toml"), std::string::npos) << f.output;
  EXPECT_NE(f.output.find("Read-only file system"), std::string::npos) << f.output;
  EXPECT_TRUE(slurp(mnt + "/earlier/checkpoint.bin") == earlier);
  f = run_drumdem(fault_run(mnt + "/new"), dir + "/../drumdem_test_faults_ro_new.log");
  EXPECT_EQ(f.status, 4) << f.output;
  EXPECT_NE(f.output.find("Read-only file system [" + mnt + "/new]"), std::string::npos) << f.output;
}

// `collide --json` into a missing folder, or onto a folder: exit 4 naming the path; the folder stays.
TEST(Faults, CollideJsonToAnUnwritablePathIsExitFour) {
  const std::string dir = fresh("collide_json");
  fs::create_directories(dir + "/a_folder/inside");
  for (const std::string& target : {dir + "/missing/p1.json", dir + "/a_folder"}) {
    SCOPED_TRACE(target);
    const Finished f = run_drumdem(
        {"collide", "--cases", std::string(DRUMDEM_TEST_DATA) + "/public_cases.json", "--id", "P1", "--json", target},
        dir + "/../drumdem_test_faults_collide.log");
    EXPECT_EQ(f.status, 4) << f.output;
    EXPECT_NE(f.output.find("drumdem: output error: cannot write " + target + " ("), std::string::npos) << f.output;
  }
  EXPECT_TRUE(fs::is_directory(dir + "/a_folder/inside"));
  EXPECT_TRUE(temporaries(dir).empty());
}

// A folder named checkpoint.bin in the output folder: the run stops at its first checkpoint with
// exit 4 naming it, and leaves no temporary; a resume from that folder is refused (exit 2).
TEST(Faults, ACheckpointPathThatIsAFolderIsExitFour) {
  const std::string dir = fresh("checkpoint_folder");
  fs::create_directories(dir + "/checkpoint.bin");
  Finished f = run_drumdem(fault_run(dir), dir + "/../drumdem_test_faults_ckdir.log");
  EXPECT_EQ(f.status, 4) << f.output;
  EXPECT_NE(f.output.find("drumdem: output error: cannot write " + dir + "/checkpoint.bin (moving " + dir +
                          "/checkpoint.bin.tmp."),
            std::string::npos)
      << f.output;
  EXPECT_NE(f.output.find("Is a directory"), std::string::npos) << f.output;
  EXPECT_TRUE(temporaries(dir).empty());
  f = run_drumdem(resume(dir), dir + "/../drumdem_test_faults_ckdir_resume.log");
  EXPECT_EQ(f.status, 2) << f.output;
  EXPECT_NE(f.output.find("checkpoint " + dir + "/checkpoint.bin: is a folder, not a checkpoint"), std::string::npos)
      << f.output;
}

// Defect 6 of issue 12: the temporaries a kill left (of processes no longer running) are removed by
// the next run in that folder, in vtk/ too; those of a running process and other files stay.
TEST(Faults, ARunRemovesTheTemporariesOfDeadProcesses) {
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ASSERT_EQ(wait_status(dead), 0);
  const std::string dir = fresh("stale"), d = std::to_string(dead), alive = std::to_string(::getpid());
  fs::create_directories(dir + "/vtk");
  const std::vector<std::string> stale = {dir + "/checkpoint.bin.tmp." + d, dir + "/timeseries.gp.tmp." + d,
                                          dir + "/vtk/frame_000001.vtu.tmp." + d};
  const std::vector<std::string> kept = {dir + "/notes.tmp." + alive, dir + "/data.tmp.txt", dir + "/other.tmp.12x"};
  for (const auto& f : stale) spit(f, "partial");
  for (const auto& f : kept) spit(f, "keep");
  const Finished f = run_drumdem(fault_run(dir, "0.01"), dir + "/../drumdem_test_faults_stale.log");
  ASSERT_EQ(f.status, 0) << f.output;
  for (const auto& s : stale) {
    EXPECT_FALSE(fs::exists(s)) << s;
    EXPECT_NE(f.output.find("drumdem run: removed " + s + ", left by an interrupted drumdem"), std::string::npos)
        << f.output;
  }
  for (const auto& k : kept) EXPECT_TRUE(fs::exists(k)) << k;
}

// A run killed while gnuplot draws its picture takes gnuplot with it: a plotter left running would
// write its temporary after the next run had swept the stale ones (a failure CI saw once). A fake
// gnuplot first on PATH announces itself, sleeps, then writes the image: if it outlives the killed
// run, the image's temporary appears.
TEST(Faults, AKilledRunLeavesNoPlotterWritingBehind) {
  const std::string dir = fresh("plotter"), bin = dir + "/bin", out = dir + "/out", marker = dir + "/plotting";
  fs::create_directories(bin);
  spit(bin + "/gnuplot",
       "#!/bin/sh\n"
       "touch '" +
           marker +
           "'\n"
           "sleep 1\n"
           "tmp=$(printf '%s' \"$2\" | sed \"s/^out = '\\(.*\\)'$/\\1/\")\n"
           "printf 'png' > \"$tmp\"\n");
  fs::permissions(bin + "/gnuplot", fs::perms::owner_all);
  const char* old_path = std::getenv("PATH");
  const std::string saved = old_path ? old_path : "";
  ::setenv("PATH", (bin + ":" + saved).c_str(), 1);
  const pid_t pid = spawn_drumdem(fault_run(out, "0.01"), dir + "/run.log");
  ::setenv("PATH", saved.c_str(), 1);
  ASSERT_GT(pid, 0);
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while (!fs::exists(marker) && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_TRUE(fs::exists(marker)) << slurp(dir + "/run.log");
  ::kill(pid, SIGKILL);
  ASSERT_EQ(wait_child(pid).signal, SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // past the fake plotter's sleep
  for (const std::string& t : temporaries(out)) ADD_FAILURE() << "written after the run was killed: " << t;
}

}  // namespace
}  // namespace drumdem
