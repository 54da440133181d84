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
  if (!b.reason.empty()) j["reason"] = b.reason;
  return j;
}

}  // namespace drumdem::drum
