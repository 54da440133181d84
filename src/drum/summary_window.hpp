#pragma once
// Which samples summary.json averages: those of the last output.summary_last_rotations.

namespace drumdem::drum {

// Whether a sample taken at `sample_rotations` lies in the window of the last `window_rotations`
// of a run that ended at `run_rotations`. Samples and the run's end fall on step ends, so each
// count overshoots its nominal value (a whole number of sample intervals) by up to one step of the
// drum, `step_rotations` = dt x rpm / 60; the window's first sample, nominally at the run's end
// minus the window, can therefore lie up to one step before that difference (a 500-rotation
// D-type run: 480.0000040 against 500.0000066 - 20), and is kept. One step is far below any
// sample interval, so no earlier sample is let in.
inline bool in_summary_window(double sample_rotations, double run_rotations, double window_rotations,
                              double step_rotations) {
  return sample_rotations >= run_rotations - window_rotations - step_rotations;
}

}  // namespace drumdem::drum
