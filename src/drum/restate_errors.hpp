#pragma once
// The error bars of a finished run's summary.json, stated again by this build's estimator
// (block_average.hpp) over the same samples, read back from the run's timeseries.csv: summaries
// written before an estimator change (the lag-1 widening of 6b1648d) then carry the error the
// code gives today, and the means, the window and everything else the run measured stay as
// written (docs/verification.md "Error bars of time averages").
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace drumdem::drum {

struct RestatedField {
  std::string name;  // "chi", "h_m.big", ...
  std::optional<double> old_standard_error, new_standard_error;
  std::string new_method;                      // standard_error_method of the new estimate
  std::optional<double> lag1_autocorrelation;  // of the samples about their mean
};

struct RestatedSummary {
  std::string dir;
  nlohmann::json summary;  // the summary with its time averages' errors restated
  std::vector<RestatedField> fields;
  bool changed = false;  // some field's error or its record differs from what the file holds
};

// Reads DIR/summary.json and DIR/timeseries.csv. Each time average's samples are the last
// `samples` rows past rotation 0 (the summary's own count; with_drum's non-recorded rows
// skipped); their mean must be the recorded mean to the CSV's 10 digits, or the series is not the
// run's and an InputError names the folder, the field and both means. Writes nothing.
RestatedSummary restate_errors(const std::string& dir);

// Writes r.summary to DIR/summary.json atomically, with a record `errors_restated` of the build
// and the errors it replaced.
void write_restated(const RestatedSummary& r);

}  // namespace drumdem::drum
