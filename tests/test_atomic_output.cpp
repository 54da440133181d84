// Atomic output files (src/output/atomic_output.hpp): a failed write is an OutputError naming the
// path and the reason and leaves neither a temporary nor a changed file; SIGINT, SIGTERM and SIGHUP
// remove the temporaries alive at that moment; the temporaries of dead processes are found and
// removed, those of running ones kept.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "src/error.hpp"
#include "src/output/atomic_output.hpp"
#include "tests/process_helpers.hpp"

namespace drumdem::output {
namespace {

namespace fs = std::filesystem;
using drumdem::testing::slurp;
using drumdem::testing::spit;

std::string fresh(const std::string& name) { return drumdem::testing::fresh_dir("drumdem_test_atomic", name); }

std::string output_error(const std::string& path, const std::string& text) {
  try {
    write_text_atomically(path, text);
  } catch (const OutputError& e) {
    return e.what();
  }
  return "";
}

TEST(AtomicOutput, WritesAndReplacesWhole) {
  const std::string dir = fresh("replace");
  write_text_atomically(dir + "/a.txt", "first\n");
  write_text_atomically(dir + "/a.txt", "second\n");
  EXPECT_EQ(slurp(dir + "/a.txt"), "second\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(AtomicOutput, AMissingFolderIsAnOutputErrorNamingThePath) {
  const std::string dir = fresh("missing");
  const std::string msg = output_error(dir + "/no/such/a.txt", "x");
  EXPECT_NE(msg.find("cannot write " + dir + "/no/such/a.txt (creating " + dir + "/no/such/a.txt.tmp."),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("No such file or directory"), std::string::npos) << msg;
}

// A folder where the file should go: the folder and what it holds stay, no temporary is left.
TEST(AtomicOutput, AFolderInTheFilesPlaceStaysAndNoTemporaryIsLeft) {
  const std::string dir = fresh("folder");
  fs::create_directories(dir + "/a.txt/inside");
  const std::string msg = output_error(dir + "/a.txt", "x");
  EXPECT_NE(msg.find("cannot write " + dir + "/a.txt (moving " + dir + "/a.txt.tmp."), std::string::npos) << msg;
  EXPECT_NE(msg.find("Is a directory"), std::string::npos) << msg;
  EXPECT_NE(msg.find("the a.txt there before, if any, is left as it was"), std::string::npos) << msg;
  EXPECT_TRUE(fs::is_directory(dir + "/a.txt/inside"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

// A child holds a live temporary (an AtomicTarget whose file is half written) when `sig` arrives:
// the temporary is gone, and the child ended by that signal as by its default action.
void expect_signal_removes_temporary(int sig) {
  const std::string dir = fresh("signal_" + std::to_string(sig)), path = dir + "/frame.vtu";
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    remove_temporaries_on_fatal_signals();
    AtomicTarget target(path);
    spit(target.temporary_path(), "half a frame");
    const char go = 1;
    if (::write(ready[1], &go, 1) != 1) ::_exit(3);
    for (;;) ::pause();
  }
  char go = 0;
  ASSERT_EQ(::read(ready[0], &go, 1), 1);
  const std::string tmp = path + ".tmp." + std::to_string(child);
  ASSERT_TRUE(fs::exists(tmp));
  ::kill(child, sig);
  const drumdem::testing::Ended e = drumdem::testing::wait_child(child);
  EXPECT_EQ(e.signal, sig);
  EXPECT_FALSE(fs::exists(tmp)) << "signal " << sig << " left " << tmp;
  EXPECT_FALSE(fs::exists(path));
  ::close(ready[0]);
  ::close(ready[1]);
}

TEST(AtomicOutput, SigintRemovesTheLiveTemporaries) { expect_signal_removes_temporary(SIGINT); }
TEST(AtomicOutput, SigtermRemovesTheLiveTemporaries) { expect_signal_removes_temporary(SIGTERM); }
TEST(AtomicOutput, SighupRemovesTheLiveTemporaries) { expect_signal_removes_temporary(SIGHUP); }

// An ignored SIGHUP (nohup) stays ignored: the handlers are installed only over default actions.
TEST(AtomicOutput, AnIgnoredSighupStaysIgnored) {
  const pid_t child = ::fork();
  if (child == 0) {
    ::signal(SIGHUP, SIG_IGN);
    remove_temporaries_on_fatal_signals();
    ::raise(SIGHUP);
    ::_exit(7);
  }
  EXPECT_EQ(drumdem::testing::wait_status(child), 7);
}

TEST(AtomicOutput, StaleTemporariesOfDeadProcessesAreRemovedOthersKept) {
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ASSERT_EQ(drumdem::testing::wait_status(dead), 0);
  const std::string dir = fresh("stale"), self = std::to_string(::getpid());
  const std::string stale = dir + "/checkpoint.bin.tmp." + std::to_string(dead);
  const std::string own_stale = dir + "/summary.json.tmp." + self;                       // this pid, but no live target
  const std::vector<std::string> kept = {dir + "/x.tmp." + std::to_string(::getppid()),  // a running process
                                         dir + "/x.tmp.",
                                         dir + "/x.tmp.0",
                                         dir + "/.tmp.1",
                                         dir + "/x.tmp.99999999999",
                                         dir + "/notes.txt"};
  for (const auto& f : kept) spit(f, "keep");
  spit(stale, "partial");
  spit(own_stale, "partial");
  AtomicTarget live(dir + "/timeseries.png");  // this process's live temporary stays
  spit(live.temporary_path(), "being written");
  const std::vector<std::string> removed = remove_stale_temporaries({dir, dir + "/absent"});
  EXPECT_EQ(removed.size(), 2u);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_FALSE(fs::exists(own_stale));
  EXPECT_TRUE(fs::exists(live.temporary_path()));
  for (const auto& f : kept) EXPECT_TRUE(fs::exists(f)) << f;
}

}  // namespace
}  // namespace drumdem::output
