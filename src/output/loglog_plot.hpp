#pragma once
// A generic log-log figure with one line per series, for work-precision plots (x = CPU seconds,
// y = error), drawn by gnuplot.
//
// The CSV it reads: a header line naming at least the columns series,x,y (found by name, any
// order, extra columns ignored), then one row per point:
//   series,x,y
//   velocity_verlet,0.12,3.4e-05
//   velocity_verlet,0.24,8.5e-06
//   gear5,0.30,2.1e-07
// `series` is a label (no commas); x and y are numbers. Points are joined in file order within a
// series; series appear in the legend in order of first appearance. Non-positive values cannot
// be shown on log axes and are skipped by gnuplot.
#include <string>

namespace drumdem::output {

// Writes `<png stem>.dat` (the points regrouped by series) and `<png stem>.gp` beside the PNG and
// runs gnuplot (pngcairo) to draw `png_path` (atomic). Throws std::runtime_error for a missing
// column, a field that is not a number (with its line), no data rows, or gnuplot missing/failing.
void plot_loglog(const std::string& csv_path, const std::string& png_path, const std::string& title,
                 const std::string& x_label, const std::string& y_label);

}  // namespace drumdem::output
