#pragma once
// A time average of summary.json as JSON: the one form drum_summary.cpp writes and
// restate_errors.cpp rewrites.
#include <nlohmann/json.hpp>

#include "src/drum/block_average.hpp"

namespace drumdem::drum {

// mean, standard_error, samples, n_eff, block_size_samples, plateau; lag1_autocorrelation (the raw
// r; the widening uses phi = (n r + 1)/(n - 3)) and standard_error_method where the lag-1 estimate
// was made; lower_bound (true) where the error is one; reason where there is one.
nlohmann::json block_average_json(const BlockAverage& b);

// summary.json's standard_error_note: how its time averages' errors are estimated (block_average.hpp).
extern const char* const standard_error_note;

}  // namespace drumdem::drum
