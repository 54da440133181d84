#pragma once
// A time average of summary.json as JSON: the one form drum_summary.cpp writes and
// restate_errors.cpp rewrites.
#include <nlohmann/json.hpp>

#include "src/drum/block_average.hpp"

namespace drumdem::drum {

// mean, standard_error, samples, n_eff, block_size_samples, plateau; lag1_autocorrelation and
// standard_error_method where the lag-1 estimate was made; reason where there is one.
nlohmann::json block_average_json(const BlockAverage& b);

}  // namespace drumdem::drum
