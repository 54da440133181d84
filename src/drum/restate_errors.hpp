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
  nlohmann::json summary;  // the summary to write: its errors restated, with the record errors_restated
  std::vector<RestatedField> fields;
  bool changed = false;  // an error, a field's record or the standard_error_note differs from the file's
};

// Reads DIR/summary.json and DIR/timeseries.csv. The window's samples are the last `samples`
// (chi's count) rows past rotation 0 and up to the summary's `rotations` (rows a later,
// unfinished resume appended are not the summary's); with_drum's non-recorded (NaN) rows are
// skipped as the run skipped them, any other non-finite value is refused. Each average's mean over
// its rows must be the recorded mean to the CSV's 10 digits, or the series is not the run's. The
// returned summary carries errors_restated: the build, the errors this restating replaced, and
// the run's own errors and note (kept from the first restating on). Every problem is an InputError
// naming the folder; nothing is written.
RestatedSummary restate_errors(const std::string& dir);

// Writes r.summary to DIR/summary.json atomically.
void write_restated(const RestatedSummary& r);

}  // namespace drumdem::drum
