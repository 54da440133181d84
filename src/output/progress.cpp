#include "src/output/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace drumdem::output {
namespace {

constexpr double kRedrawInterval_s = 0.2;  // at most 5 redraws a second
constexpr int kBarWidth = 24;

std::string bar(double fraction) {
  const int filled = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * kBarWidth);
  std::string s(kBarWidth + 2, '.');  // built in place: GCC 12 misreports "[" + ... (-Wrestrict)
  s.front() = '[';
  s.back() = ']';
  std::fill_n(s.begin() + 1, filled, '#');
  return s;
}

void write_stderr(const std::string& s) {
  std::fputs(s.c_str(), stderr);
  std::fflush(stderr);
}

}  // namespace

std::string format_duration_s(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  char buf[32];
  if (seconds < 10) {
    std::snprintf(buf, sizeof buf, "%.1fs", seconds);
    return buf;
  }
  const long s = std::lround(seconds);
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%lds", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  return buf;
}

Progress::Progress(double total_units, std::string unit_name, bool force_plain, double line_every_units)
    : total_(total_units),
      line_every_(line_every_units > 0 && std::isfinite(line_every_units) ? line_every_units : 1.0),
      unit_(std::move(unit_name)),
      terminal_(!force_plain && ::isatty(2) == 1),
      start_(Clock::now()),
      last_draw_(start_) {}

Progress::~Progress() { finish(); }

double Progress::elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

double Progress::eta_s() const {
  const double elapsed = elapsed_s();
  if (done_ <= 0 || elapsed <= 0) return -1;
  return std::max(0.0, total_ - done_) * elapsed / done_;  // average rate since the start
}

void Progress::update(double done_units, double sim_time_s, double steps_per_s) {
  if (finished_) return;
  done_ = done_units;
  sim_time_s_ = sim_time_s;
  steps_per_s_ = steps_per_s;
  if (terminal_) {
    const auto now = Clock::now();
    if (!drawn_ || std::chrono::duration<double>(now - last_draw_).count() >= kRedrawInterval_s) {
      draw_terminal_line();
      last_draw_ = now;
    }
    return;
  }
  const long lines = static_cast<long>(std::floor(done_units / line_every_ + 1e-9));
  if (lines > lines_printed_) print_unit_line(lines);
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (terminal_ && drawn_) {
    draw_terminal_line();
    write_stderr("\n");
  }
}

void Progress::draw_terminal_line() {
  // Decimals for two significant digits of the smaller of the total and the line interval, so that
  // 0.05 of 0.05 rotations reads 0.050/0.05, not 0.1/0.05; at least one, as in 4.2/10.
  const double finest = std::min(total_ > 0 ? total_ : 1.0, line_every_);
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(finest))) + 1, 1, 6);
  char buf[256];
  std::snprintf(buf, sizeof buf, "\r%s %5.*f/%g %s  t = %.3f s  %.3g steps/s  ETA %s\x1b[K",
                bar(total_ > 0 ? done_ / total_ : 0).c_str(), decimals, done_, total_, unit_.c_str(), sim_time_s_,
                steps_per_s_, format_duration_s(eta_s()).c_str());
  write_stderr(buf);
  drawn_ = true;
}

void Progress::print_unit_line(long lines) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%g/%g %s  t = %.3f s  %.3g steps/s  elapsed %s  ETA %s\n",
                static_cast<double>(lines) * line_every_, total_, unit_.c_str(), sim_time_s_, steps_per_s_,
                format_duration_s(elapsed_s()).c_str(), format_duration_s(eta_s()).c_str());
  write_stderr(buf);
  lines_printed_ = lines;
}

}  // namespace drumdem::output
