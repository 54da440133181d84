// summary.json's window: the samples of the last output.summary_last_rotations, whatever the
// overshoot of the step ends on which samples and the run's end fall (src/drum/summary_window.hpp).
#include <gtest/gtest.h>

#include "src/drum/summary_window.hpp"

namespace {

using drumdem::drum::in_summary_window;

// The D-type run of plans/four_systems_500.toml: dt = 3.2136 us at 150 rpm, 500 rotations with a
// window of 20, a sample every rotation; its first window sample lies 2.6e-6 rotations before the
// run's end minus 20 and was left out (20 samples where a 100-rotation run had 21).
constexpr double kStepRotations = 3.2135616470225806e-06 * 150.0 / 60.0;
constexpr double kRunEnd = 500.00000664862824;

TEST(SummaryWindow, KeepsTheFirstSampleOfTheWindowThatFellBeforeTheNominalStart) {
  EXPECT_LT(480.000004, kRunEnd - 20.0);  // the case: the difference alone would drop it
  EXPECT_TRUE(in_summary_window(480.000004, kRunEnd, 20.0, kStepRotations));
}

TEST(SummaryWindow, LeavesOutTheSampleBeforeTheWindow) {
  EXPECT_FALSE(in_summary_window(479.000004, kRunEnd, 20.0, kStepRotations));
  // a fine sample a tenth of a rotation before the window (output.fine_sample_s) stays out too
  EXPECT_FALSE(in_summary_window(479.9, kRunEnd, 20.0, kStepRotations));
}

TEST(SummaryWindow, CountsOneSamplePerIntervalPlusOneWhateverTheOvershoots) {
  // samples at k + e_k and the end at 500 + e_end, each e up to one step: always 21 in 20 rotations
  const double overshoots[] = {0.0, 0.3, 0.999};
  for (double end_share : overshoots)
    for (double sample_share : overshoots) {
      const double end = 500.0 + end_share * kStepRotations;
      int in_window = 0;
      for (int k = 0; k <= 500; ++k)
        in_window += in_summary_window(k + sample_share * kStepRotations, end, 20.0, kStepRotations);
      EXPECT_EQ(in_window, 21) << "end overshoot " << end_share << ", sample overshoot " << sample_share;
    }
}

}  // namespace
