#pragma once
// The sweep's child processes: each point is `drumdem run ...` in a process of its own
// (posix_spawn), so a crash of one point does not take the sweep down, and SIGINT/SIGTERM/SIGHUP to
// the sweep are caught and passed on to the children, which checkpoint and stop.
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace drumdem::sweep {

// Starts this same program again, `argv0 args...`, with stdout and stderr appended to log_path
// (created if absent). It is started as /proc/self/exe, the running binary, so that a rebuild of its
// file while a sweep runs changes no point's build (and no resume's arithmetic). Throws
// std::runtime_error if it cannot be started.
pid_t spawn_self(const std::string& argv0, const std::vector<std::string>& args, const std::string& log_path);

// How a child ended.
struct ChildExit {
  int exit_code = -1;  // its exit status, or -1 if a signal ended it
  int signal = 0;      // the signal that ended it, or 0
};

// The child's exit if it has ended (reaped), nothing if it still runs. Does not block.
std::optional<ChildExit> try_reap(pid_t pid);

// The path of the running executable (/proc/self/exe), so that points run the sweep's own build.
std::string own_executable();

// While alive, SIGINT, SIGTERM and SIGHUP only set a flag that pending() reports (the last signal
// caught, 0 if none); the previous handlers come back when it goes. A SIGHUP ignored when it is
// made (`nohup drumdem sweep`) stays ignored, as for a run (src/drum/stop_signals.hpp).
class SignalLatch {
 public:
  SignalLatch();
  SignalLatch(const SignalLatch&) = delete;
  SignalLatch& operator=(const SignalLatch&) = delete;
  ~SignalLatch();
  static int pending();
};

// Sleeps a short while (the period of the sweep's polling loops); a signal cuts it short.
void poll_pause();

}  // namespace drumdem::sweep
