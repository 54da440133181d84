#pragma once
// Progress of long work (a drum run, a sweep) on stderr.
//  - stderr is a terminal: one line redrawn in place (\r) at most 5 times a second:
//      [#########...........]  4.2/10 rotations  t = 0.840 s  2.1e+05 steps/s  ETA 1m12s
//    the ETA from the average rate since the Progress was made; the count to two significant
//    digits of the smaller of the total and line_every_units (0.050/0.05 rotations).
//  - otherwise (a log file, a pipe, a batch job) or force_plain: nothing but one line each time
//    another line_every_units complete (a drum run: one line a sample):
//      4/10 rotations  t = 0.800 s  2.1e+05 steps/s  elapsed 53s  ETA 1m19s
// finish() ends the terminal line (drawn once more, then a newline); it is idempotent and the
// destructor calls it.
#include <chrono>
#include <string>

namespace drumdem::output {

class Progress {
 public:
  Progress(double total_units, std::string unit_name, bool force_plain = false, double line_every_units = 1.0);
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress();

  void update(double done_units, double sim_time_s, double steps_per_s);
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  double elapsed_s() const;
  double eta_s() const;  // < 0 while unknown
  void draw_terminal_line();
  void print_unit_line(long lines);

  double total_, line_every_, done_ = 0, sim_time_s_ = 0, steps_per_s_ = 0;
  std::string unit_;
  bool terminal_, finished_ = false, drawn_ = false;
  long lines_printed_ = 0;  // plain mode: lines for done = 1, 2, ... x line_every_ so far
  Clock::time_point start_, last_draw_;
};

// "1h02m", "3m05s", "12s", "0.4s", "?" for a negative or non-finite value.
std::string format_duration_s(double seconds);

}  // namespace drumdem::output
