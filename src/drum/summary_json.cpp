#include "src/drum/summary_json.hpp"

namespace drumdem::drum {

nlohmann::json block_average_json(const BlockAverage& b) {
  auto opt = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); };
  nlohmann::json j = {{"mean", opt(b.mean)},   {"standard_error", opt(b.standard_error)}, {"samples", b.samples},
                      {"n_eff", opt(b.n_eff)}, {"block_size_samples", b.block_size},      {"plateau", b.plateau}};
  if (b.lag1_autocorrelation) {
    j["lag1_autocorrelation"] = *b.lag1_autocorrelation;
    j["standard_error_method"] = b.method;
  }
  if (b.lower_bound) j["lower_bound"] = true;  // written only when true: older summaries stay as they were
  if (!b.reason.empty()) j["reason"] = b.reason;
  return j;
}

const char* const standard_error_note =
    "standard errors of the samples in the window (the last window_rotations, sampled every "
    "output.sample_every_rotations and output.fine_sample_s): the larger of block averaging's (Flyvbjerg & "
    "Petersen, J. Chem. Phys. 91, 461 (1989); block_size_samples is its chosen block) and the naive error widened "
    "by sqrt((1 + phi)/(1 - phi)), phi the lag-1 autocorrelation r corrected for its small-sample bias, "
    "(n r + 1)/(n - 3), taken in [0, 0.95] (blocking cannot see a correlation in a window of a few tens of "
    "samples); standard_error_method says which; n_eff = samples (naive SE / SE)^2; a "
    "single sample has none (null)";

}  // namespace drumdem::drum
