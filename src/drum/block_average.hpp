#pragma once
// The mean of a time series and its standard error allowing for correlation between samples, by
// block averaging (Flyvbjerg & Petersen, "Error estimates on averages of correlated data",
// J. Chem. Phys. 91, 461 (1989)): the series is halved repeatedly by averaging neighbouring pairs;
// the naive standard error of the blocked series rises with the block size until the blocks are
// longer than the correlation time, where it levels off at the true standard error of the mean.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace drumdem::drum {

struct BlockLevel {
  std::size_t block_size = 1, blocks = 0;
  double standard_error = 0, error_of_error = 0;  // sqrt(c0 / (n' - 1)) and its error, s / sqrt(2 (n' - 1))
};

struct BlockAverage {
  std::size_t samples = 0;
  std::optional<double> mean;            // empty for no samples
  std::optional<double> standard_error;  // empty for fewer than 2 samples (reason says why)
  std::size_t block_size = 0;            // samples per block at the chosen level
  std::optional<double> n_eff;           // effective independent samples: n (naive SE / SE)^2
  bool plateau = false;  // the chosen level is followed by levels that agree with it within their errors
  std::string reason;    // why there is no standard error, or why the plateau was not reached
  std::vector<BlockLevel> levels;
};

// Levels with at least kMinBlocks blocks are considered; the chosen level is the first whose
// estimate plus its error bar lies above every later considered level's estimate minus its error
// bar (Flyvbjerg & Petersen's plateau: later levels agree with it within their errors). Without a plateau the last
// considered level is taken and plateau = false. With fewer than 2 * kMinBlocks samples only block size 1 is
// considered.
constexpr std::size_t kMinBlocks = 4;
BlockAverage block_average(const std::vector<double>& series);

}  // namespace drumdem::drum
