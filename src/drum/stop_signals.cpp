// The signals that stop a drum run cleanly (stop_signals.hpp).
#include "src/drum/stop_signals.hpp"

namespace drumdem::drum {
namespace {

volatile std::sig_atomic_t stop_signal = 0;
void on_stop_signal(int sig) { stop_signal = sig; }

}  // namespace

namespace {

// Catches sig (the disposition found is kept in `old`), unless keep_ignored and it is ignored.
void catch_signal(int sig, struct sigaction& old, bool keep_ignored) {
  sigaction(sig, nullptr, &old);
  if (keep_ignored && old.sa_handler == SIG_IGN) return;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // writes in progress go on
  sigaction(sig, &sa, nullptr);
}

}  // namespace

StopSignals::StopSignals() {
  stop_signal = 0;
  catch_signal(SIGINT, old_int_, false);
  catch_signal(SIGTERM, old_term_, false);
  catch_signal(SIGHUP, old_hup_, true);  // nohup ignores it: the user wants the run to go on
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
  sigaction(SIGHUP, &old_hup_, nullptr);
}

int StopSignals::pending() { return stop_signal; }

std::string signal_name(int sig) {
  switch (sig) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "signal " + std::to_string(sig);
  }
}

}  // namespace drumdem::drum
