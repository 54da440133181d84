#pragma once
// Observed order of convergence: least-squares slope of log(error) against log(step).
#include <vector>

namespace drumdem::verification {

struct OrderFit {
  double order = 0;  // slope
  double log_constant = 0;
  double r_squared = 0;
};

// Points with a zero error are skipped (round-off floor). Throws std::invalid_argument when fewer
// than two usable points remain.
OrderFit fit_order(const std::vector<double>& step, const std::vector<double>& error);

}  // namespace drumdem::verification
