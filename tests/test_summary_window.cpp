// summary.json's window: the samples of the last output.summary_last_rotations, measured from the
// run's nominal end, whatever the overshoot of the step ends on which samples and the end fall
// (src/drum/summary_window.hpp).
#include <gtest/gtest.h>

#include <algorithm>

#include "src/drum/summary_window.hpp"

namespace {

using drumdem::drum::summary_window;

// The D-type run of plans/four_systems_500.toml: dt = 3.2136 us at 150 rpm, so one step turns the
// drum by 8.03e-6; 500 rotations with a window of 20, a sample every rotation. Its first window
// sample lies 2.6e-6 rotations before the end's actual count minus 20, and the rule before this
// one (the actual count minus the window) left it out: 20 samples where the window holds 21.
constexpr double kStepRotations = 3.2135616470225806e-06 * 150.0 / 60.0;
constexpr double kRunEnd = 500.00000664862824;

TEST(SummaryWindow, KeepsTheFirstSampleThatFellBeforeTheActualEndMinusTheWindow) {
  EXPECT_LT(480.000004, kRunEnd - 20.0);  // the case: measured from the actual end it drops out
  EXPECT_TRUE(summary_window(kRunEnd, 500, true, 20).contains(480.000004));
  EXPECT_DOUBLE_EQ(summary_window(kRunEnd, 500, true, 20).length_rotations, 20);
}

TEST(SummaryWindow, LeavesOutEverySampleBeforeTheWindow) {
  const auto w = summary_window(kRunEnd, 500, true, 20);
  EXPECT_FALSE(w.contains(479.000004));
  EXPECT_FALSE(w.contains(479.9999));  // a fine sample (output.fine_sample_s) just before it
  EXPECT_FALSE(w.contains(480.0 - 1e-8));
}

TEST(SummaryWindow, HoldsOneSamplePerIntervalPlusOneWhateverTheOvershoots) {
  // a run of 200 sample intervals, a window of 20: samples at k x interval + e_k and the end at
  // 200 x interval + e_end, the overshoots e below one step and differing from sample to sample,
  // intervals from a quarter rotation down to two steps of the drum: always 21 samples
  const double shares[] = {0.0, 0.3, 0.999};
  for (const double interval : {0.25, 2 * kStepRotations}) {
    const double overshoot_step = std::min(kStepRotations, interval / 2);  // a sample stays on its own interval
    for (const double end_share : shares) {
      const double total = 200 * interval;
      const auto w = summary_window(total + end_share * overshoot_step, total, true, 20 * interval);
      int in_window = 0;
      for (int k = 0; k <= 200; ++k) in_window += w.contains(k * interval + shares[k % 3] * overshoot_step);
      EXPECT_EQ(in_window, 21) << "interval " << interval << ", end overshoot " << end_share;
    }
  }
}

TEST(SummaryWindow, AWindowOfTheWholeRunStartsAtTheMixedFillSample) {
  const auto w = summary_window(6.0000041, 6, true, 6);
  EXPECT_TRUE(w.contains(0.0));  // the energy budget then starts where the drum starts turning
  EXPECT_DOUBLE_EQ(w.length_rotations, 6);
}

TEST(SummaryWindow, ARunStoppedEarlyIsMeasuredFromWhereItStopped) {
  const auto w = summary_window(250.3, 500, false, 20);
  EXPECT_NEAR(w.start_rotations, 230.3, 1e-12);
  EXPECT_FALSE(w.contains(230.0));
  EXPECT_TRUE(w.contains(231.0));
  EXPECT_DOUBLE_EQ(summary_window(3.5, 500, false, 20).length_rotations, 3.5);  // shorter than the window
}

}  // namespace
