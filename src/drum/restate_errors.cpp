#include "src/drum/restate_errors.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

#include "src/build_info.hpp"
#include "src/drum/block_average.hpp"
#include "src/drum/summary_json.hpp"
#include "src/error.hpp"
#include "src/input_file.hpp"
#include "src/output/atomic_output.hpp"
#include "src/output/csv_columns.hpp"

namespace drumdem::drum {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) { return read_input_file(p.string(), "run file", "a finished run's folder"); }

std::string number(double x) {
  std::ostringstream os;
  os.precision(12);
  os << x;
  return os.str();
}

// The rows of timeseries.csv past rotation 0 (the mixed fill's sample) and up to `last_rotations`.
struct Series {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const {
    const std::size_t c = output::find_column(header, name);
    if (c == std::string::npos)
      throw InputError(path + " has no column " + name + "; allowed: the run's timeseries.csv");
    return c;
  }
};

Series read_series(const fs::path& path, double last_rotations) {
  std::istringstream in(slurp(path));
  Series s{path.string(), {}, {}};
  std::string line;
  if (!std::getline(in, line)) throw InputError(s.path + " is empty; allowed: the run's timeseries.csv");
  s.header = output::split_csv_line(line);
  const std::size_t rot = s.column("rotations");
  for (std::size_t line_no = 2; std::getline(in, line); ++line_no) {
    if (line.empty()) continue;
    const std::vector<std::string> f = output::split_csv_line(line);
    if (f.size() != s.header.size())
      throw InputError(s.path + " line " + std::to_string(line_no) + ": " + std::to_string(f.size()) +
                       " fields under a header of " + std::to_string(s.header.size()) +
                       "; allowed: the run's timeseries.csv");
    std::vector<double> row(f.size());
    for (std::size_t k = 0; k < f.size(); ++k) row[k] = std::strtod(f[k].c_str(), nullptr);  // "nan" reads as NaN
    // the CSV rounds the rotations to 10 digits, up to 5e-10 of them past the summary's exact count
    if (row[rot] > 0 && row[rot] <= last_rotations * (1 + 1e-9) + 1e-12) s.rows.push_back(std::move(row));
  }
  return s;
}

std::set<std::string> keys(const nlohmann::json& j) {
  std::set<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.insert(it.key());
  return k;
}

struct Restater {
  const Series& series;
  std::string dir;
  std::size_t first;  // the window's first row: its rows are the last (chi's samples) of the series

  // Restates `avg` (one time average of summary.json) from `column` / `divisor` (the discs, for a
  // count read as a fraction); `unrecorded_allowed`: NaN rows are samples the run did not record.
  void restate(nlohmann::json& avg, const std::string& name, const std::string& column, double divisor,
               bool unrecorded_allowed, RestatedSummary& out) const {
    const std::size_t c = series.column(column);
    const std::size_t want = avg.at("samples").get<std::size_t>();
    std::vector<double> x;
    for (std::size_t i = first; i < series.rows.size(); ++i) {
      const double v = series.rows[i][c];
      if (std::isfinite(v))
        x.push_back(v / divisor);
      else if (!unrecorded_allowed)
        throw InputError(dir + ": " + column + " = " + number(v) + " in the window's row at rotation " +
                         number(series.rows[i][series.column("rotations")]) +
                         "; allowed: finite values (a run's own timeseries.csv)");
    }
    if (x.size() != want)
      throw InputError(dir + ": " + name + " has " + std::to_string(want) + " samples in summary.json, " +
                       std::to_string(x.size()) +
                       " in the window's rows of timeseries.csv; allowed: the run's own timeseries.csv");
    BlockAverage b = block_average(x);
    double largest = 0;
    for (double v : x) largest = std::max(largest, std::abs(v));
    // timeseries.csv holds 10 significant digits: a mean within 1e-9 of the largest sample is the run's
    if (b.mean && !avg.at("mean").is_null()) {
      const double recorded = avg.at("mean").get<double>();
      if (std::abs(*b.mean - recorded) > 1e-9 * largest + 1e-300)
        throw InputError(dir + ": " + name + ": the window's rows of timeseries.csv average " + number(*b.mean) +
                         ", summary.json records " + number(recorded) + "; allowed: the run's own timeseries.csv");
      b.mean = recorded;  // the run's own mean, from its samples at full precision
    }
    nlohmann::json fresh = block_average_json(b);
    if (avg.contains("samples_not_recorded")) fresh["samples_not_recorded"] = avg["samples_not_recorded"];
    RestatedField f{name, std::nullopt, b.standard_error, b.method, b.lag1_autocorrelation};
    if (!avg.at("standard_error").is_null()) f.old_standard_error = avg.at("standard_error").get<double>();
    const bool same_error = f.old_standard_error.has_value() == f.new_standard_error.has_value() &&
                            (!f.new_standard_error ||
                             std::abs(*f.old_standard_error - *f.new_standard_error) <= 1e-6 * *f.new_standard_error);
    if (!same_error || keys(avg) != keys(fresh)) out.changed = true;
    avg = fresh;
    out.fields.push_back(f);
  }
};

nlohmann::json errors_of(const std::vector<RestatedField>& fields) {
  nlohmann::json e = nlohmann::json::object();
  for (const RestatedField& f : fields)
    e[f.name] = f.old_standard_error ? nlohmann::json(*f.old_standard_error) : nlohmann::json(nullptr);
  return e;
}

void restate_summary(const std::string& dir, const fs::path& csv, RestatedSummary& out) {
  nlohmann::json& s = out.summary;
  if (!s.is_object() || !s.contains("chi") || !s.contains("h_m") || !s.contains("discs"))
    throw InputError(dir + ": summary.json has no chi, h_m or discs; allowed: a finished run's summary.json");
  const double last = s.contains("rotations") ? s["rotations"].get<double>() : INFINITY;
  const Series series = read_series(csv, last);
  const std::size_t window_rows = s["chi"].at("samples").get<std::size_t>();
  if (window_rows > series.rows.size())
    throw InputError(dir + ": summary.json averages " + std::to_string(window_rows) + " samples, " + series.path +
                     " has " + std::to_string(series.rows.size()) +
                     " past rotation 0; allowed: the run's own timeseries.csv");
  const Restater r{series, dir, series.rows.size() - window_rows};
  const double discs = s["discs"].get<double>();
  r.restate(s["chi"], "chi", "chi", 1.0, false, out);
  if (s.contains("free_flight_fraction"))
    r.restate(s["free_flight_fraction"], "free_flight_fraction", "free_flight", discs, false, out);
  if (s.contains("with_drum_fraction"))  // NaN: a sample of a checkpoint older than format 6
    r.restate(s["with_drum_fraction"], "with_drum_fraction", "with_drum", discs, true, out);
  for (const auto& [group, prefix, suffix] :
       {std::tuple{"h_m", "h_", "_m"}, {"omega_rad_s", "omega_", "_rad_s"}, {"orbital_rad_s", "orbital_", "_rad_s"}})
    if (s.contains(group))
      for (auto& [species, avg] : s[group].items())
        r.restate(avg, std::string(group) + "." + species, prefix + species + suffix, 1.0, false, out);
  const nlohmann::json old_note = s.value("standard_error_note", nlohmann::json(nullptr));
  if (old_note != standard_error_note) out.changed = true;
  // The run's own errors and note, from the first restating on; and what this one replaces.
  const nlohmann::json run = s.contains("errors_restated") ? s["errors_restated"].at("run")
                                                           : nlohmann::json{{"standard_error", errors_of(out.fields)},
                                                                            {"standard_error_note", old_note}};
  s["standard_error_note"] = standard_error_note;
  s["errors_restated"] = {
      {"by", build_json()},
      {"what",
       "the time averages' standard errors (and n_eff, block sizes, lag-1 autocorrelations) recomputed by the build "
       "'by' from the same samples in timeseries.csv (drumdem restate-errors); the means and all else as the run "
       "wrote them"},
      {"replaced_standard_error", errors_of(out.fields)},
      {"run", run}};
}

}  // namespace

RestatedSummary restate_errors(const std::string& dir) {
  const fs::path summary_path = fs::path(dir) / "summary.json", csv = fs::path(dir) / "timeseries.csv";
  RestatedSummary out;
  out.dir = dir;
  try {
    out.summary = nlohmann::json::parse(slurp(summary_path));
    restate_summary(dir, csv, out);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(
        dir + ": summary.json is not a finished run's (" + std::string(e.what()) +
        "); allowed: a summary with chi, h_m, discs and time averages of mean, standard_error and samples");
  }
  return out;
}

void write_restated(const RestatedSummary& r) {
  output::write_text_atomically((fs::path(r.dir) / "summary.json").string(), r.summary.dump(2) + "\n");
}

}  // namespace drumdem::drum
