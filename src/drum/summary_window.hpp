#pragma once
// Which samples summary.json averages: those of the last output.summary_last_rotations.
#include <algorithm>

namespace drumdem::drum {

// The window of the last `last_rotations` of a run now at `rotations`, measured from the run's
// nominal end `total_rotations` (output.rotations) once it is reached. A sample is taken at the
// first step end at or past its nominal rotation count (src/drum/drum_rotate.cpp), and so is the
// run's end, so both overshoot by up to one step of the drum (dt x rpm / 60, ~8e-6 rotations at
// t_c/50); measured from the end's actual count, the window's first sample could fall before its
// start and be left out (a 500-rotation D-type run: 480.0000040 against 500.0000066 - 20). No
// sample falls short of its nominal count by more than the sampling test's 1e-12, so from the
// nominal end the window holds its first sample whatever the overshoots, and no earlier one.
// A run stopped early (stop_after_steps) is measured from where it stopped.
struct SummaryWindow {
  double start_rotations;
  double length_rotations;
  bool contains(double sample_rotations) const { return sample_rotations >= start_rotations - 1e-9; }
};

inline SummaryWindow summary_window(double rotations, double total_rotations, bool finished, double last_rotations) {
  const double end = finished ? total_rotations : rotations;
  const double length = std::min(last_rotations, end);
  return {end - length, length};
}

}  // namespace drumdem::drum
