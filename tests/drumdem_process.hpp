#pragma once
// The drumdem executable run from a test as a child process: its output in a log file, signals
// sent to it, its exit status; and files waited for and read.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

namespace drumdem::testing {

// Starts DRUMDEM_EXE with args; stdout and stderr go to the file `log`; the signals `ignored` are
// ignored in the child, as nohup does. Returns the child's pid.
inline pid_t spawn_drumdem(const std::vector<std::string>& args, const std::string& log,
                           const std::vector<int>& ignored = {}) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (const int sig : ignored) ::signal(sig, SIG_IGN);
    if (std::FILE* f = std::fopen(log.c_str(), "w")) {
      ::dup2(::fileno(f), 1);
      ::dup2(::fileno(f), 2);
    }
    std::string exe = DRUMDEM_EXE;
    std::vector<std::string> copy = args;
    std::vector<char*> argv{exe.data()};
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

// The child's exit status; -1 (and a test failure) if it did not exit normally.
inline int exit_status(pid_t pid) {
  int status = 0;
  EXPECT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status)) << "the child did not exit normally (status " << status << ")";
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Waits until `exists()` is true, for at most `seconds`; returns the last answer.
template <class Exists>
bool wait_until(Exists exists, double seconds = 60) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!exists() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return exists();
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// An empty folder for one test, named after it and the process (removed first).
inline std::string fresh_test_dir(const std::string& name) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("drumdem_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

}  // namespace drumdem::testing
