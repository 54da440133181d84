#pragma once
// The signals that stop a drum run cleanly: SIGINT (Ctrl-C), SIGTERM (kill, a batch system's time
// limit) and SIGHUP (the terminal or the SSH session closed). While a StopSignals lives they only
// set a flag; the step loop looks at it after every step, writes a checkpoint and stops with
// RunInterrupted (docs/checkpoint.md), and drumdem exits with 128 + signal (130, 143, 129).
// A SIGHUP ignored when the StopSignals is made stays ignored (`nohup drumdem run` goes on after
// a hang-up). The previous handlers come back when the StopSignals is destroyed.
#include <csignal>
#include <string>

namespace drumdem::drum {

class StopSignals {
 public:
  StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  ~StopSignals();
  // The signal received since construction, 0 if none.
  static int pending();

 private:
  struct sigaction old_int_ {
  }, old_term_{}, old_hup_{};
};

// "SIGINT", "SIGTERM", "SIGHUP", else "signal N".
std::string signal_name(int signal_number);

}  // namespace drumdem::drum
