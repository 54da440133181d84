#pragma once
// Shared by the tests that run the drumdem executable (DRUMDEM_EXE, from CMake) as a child process:
// fresh folders, whole-file reads, spawning, waiting, and the run outputs that must agree between
// two runs (docs/reliability.md).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace drumdem::testing {

// A fresh, empty folder for one test (removed first, so a failed earlier run leaves nothing behind).
inline std::string fresh_dir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

// An empty folder for one test, named after it and the process (removed first).
inline std::string fresh_test_dir(const std::string& name) { return fresh_dir("drumdem_test_" + name, "dir"); }

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void spit(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Starts DRUMDEM_EXE with args in a child process; stdout and stderr go to the file `log`; the
// signals `ignored` are ignored in the child, as nohup does. Returns the child's pid.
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

// Waits until `exists()` is true, for at most `seconds`; returns the last answer.
template <class Exists>
bool wait_until(Exists exists, double seconds = 60) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!exists() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return exists();
}

// How a child ended: its exit status, or the signal that ended it.
struct Ended {
  int exit_status = -1;  // -1 if it did not exit
  int signal = 0;        // 0 if it was not ended by a signal
};
inline Ended wait_child(pid_t pid) {
  int status = 0;
  EXPECT_EQ(::waitpid(pid, &status, 0), pid);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, WIFSIGNALED(status) ? WTERMSIG(status) : 0};
}

// The exit status of a child that must exit normally (not by a signal).
inline int wait_status(pid_t pid) {
  const Ended e = wait_child(pid);
  EXPECT_EQ(e.signal, 0) << "the child was ended by signal " << e.signal;
  return e.exit_status;
}

// Runs drumdem to its end; exit status and everything it printed.
struct Finished {
  int status;
  std::string output;
};
inline Finished run_drumdem(const std::vector<std::string>& args, const std::string& log) {
  const int status = wait_status(spawn_drumdem(args, log));
  return {status, slurp(log)};
}

// summary.json without the two timings of the last invocation (wall_seconds, particle_steps_per_s),
// the only values two runs of one scene may differ in.
inline nlohmann::json summary_without_timings(const std::string& dir) {
  nlohmann::json j = nlohmann::json::parse(slurp(dir + "/summary.json"));
  j.erase("wall_seconds");
  j.erase("particle_steps_per_s");
  if (j.contains("verification")) j["verification"].erase("seconds");  // the gate's own wall time
  return j;
}

// Every output of a finished run that must be the same, byte for byte, in `a` and `b`.
inline void expect_same_run_outputs(const std::string& a, const std::string& b) {
  for (const char* file : {"checkpoint.bin", "timeseries.csv", "scene.toml", "final.png"})
    EXPECT_TRUE(slurp(a + "/" + file) == slurp(b + "/" + file)) << file << " differs between " << a << " and " << b;
  EXPECT_EQ(summary_without_timings(a), summary_without_timings(b)) << "summary.json differs";
}

}  // namespace drumdem::testing
