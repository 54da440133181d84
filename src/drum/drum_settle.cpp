// Step 1 of a drum run: settling with the drum at rest (drum_phases.hpp).
#include <algorithm>
#include <cmath>
#include <vector>

#include "src/drum/drum_phases.hpp"
#include "src/drum/stop_signals.hpp"

namespace drumdem::drum {
namespace {

double rms_speed(const System& sys) {
  const auto s = sys.state().view();
  double sum = 0;
  for (std::size_t i = 0; i < s.layout.discs; ++i) sum += s.vx()[i] * s.vx()[i] + s.vy()[i] * s.vy()[i];
  return std::sqrt(sum / static_cast<double>(std::max<std::size_t>(1, s.layout.discs)));
}

// Height of the settled bed above the drum bottom: the top of the 99th-percentile disc.
double fill_height_m(const System& sys, double drum_radius) {
  const auto s = sys.state().view();
  std::vector<double> top(s.layout.discs);
  for (std::size_t i = 0; i < top.size(); ++i) top[i] = s.y()[i] + sys.kernel().discs().radius_m[i] + drum_radius;
  if (top.empty()) return 0;
  const std::size_t k = static_cast<std::size_t>(0.99 * static_cast<double>(top.size() - 1));
  std::nth_element(top.begin(), top.begin() + static_cast<std::ptrdiff_t>(k), top.end());
  return top[k];
}

}  // namespace

void settle(DrumRun& run) {
  RunCounters& rc = run.rc;
  if (rc.phase != RunPhase::settling) return;
  const double min_settle_s = 0.05;
  constexpr std::uint64_t settle_chunk = 500;
  while (rc.settle_chunk_steps != 0 || run.sys.time() < run.scene.fill.settle_max_s) {
    run.step();
    if (++rc.settle_chunk_steps == settle_chunk) {
      rc.settle_chunk_steps = 0;
      if (run.sys.time() > min_settle_s && rms_speed(run.sys) < run.scene.fill.settle_speed_m_s) break;
    }
    if (StopSignals::pending()) throw run.interrupted(RunPhase::settling);
  }
  rc.settle_speed_m_s = rms_speed(run.sys);
  rc.settled_fill_height_m = fill_height_m(run.sys, run.radius_m);
}

}  // namespace drumdem::drum
