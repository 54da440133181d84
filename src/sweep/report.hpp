#pragma once
// The sweep's report (`--report`, and at the end of a full run): OUT/sweep.json with every
// point's values, status and results (read from its summary.json and sweep-point.json), and
// OUT/chi.png, chi against one axis with one curve per value of another.
//
// Which axes the figure uses: [report] x and curves if the plan gives them; else x is the first
// numeric axis (in point order) with two or more values other than fill.seed, and curves the
// next such axis (any type). Points that share x and curve (other axes, e.g. seeds) are one
// marker: the mean of their chi, with the standard error over them as the error bar (or, for a
// single point, its own summary's standard error). No figure for a plan of one point, or
// without a numeric axis to put along x: the report says so and writes sweep.json alone.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/sweep/plan.hpp"

namespace drumdem::sweep {

struct ReportResult {
  std::string json_path;
  std::string plot_path;  // "" if no figure
  std::string plot_note;  // why there is no figure, or what it shows
  std::size_t finished = 0, points = 0;
};

// Writes OUT/sweep.json (atomically) and, where the plan allows one, OUT/chi.png (.dat and .gp
// beside it). A gnuplot failure is a warning in plot_note, not an error. `scenes` are the points'
// resolved scenes (check_points): a point whose summary.json belongs to a run of the same scene
// with a smaller output.rotations (the plan raised it; the sweep extends the run) is "to extend",
// with its run's rotations but not its results, never "finished".
ReportResult write_report(const Plan& plan, const std::string& out_dir, const std::vector<std::string>& scenes);

// OUT/sweep.json as written by write_report; null when it is missing or damaged.
nlohmann::json read_report(const std::string& out_dir);

}  // namespace drumdem::sweep
