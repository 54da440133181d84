#pragma once
// The time series figure of a drum run (as the study's Fig. 2b): three stacked panels against
// rotations (or time) — h_p per species [mm], omega_p per species [rad/s] (orbital angular
// velocity dashed when present), and chi.
//
// The CSV it reads (written by the drum observer), one header line of column names, then one row
// per sample; columns are found by name, so their order is free and extra columns are ignored:
//   rotations            drum turns since spin-up (the x axis; if absent, t_s is used)
//   t_s                  time [s]
//   h_<name>_m           mean distance from the wall of species <name> [m] (plotted in mm)
//   omega_<name>_rad_s   mean spin of species <name> [rad/s]
//   orbital_<name>_rad_s mean orbital angular velocity about the drum centre [rad/s] (optional)
//   chi                  2 (h_b - h_s) / (h_b + h_s) [-]
// where <name> runs over species_names, e.g. "big", "small":
//   t_s,rotations,h_big_m,h_small_m,omega_big_rad_s,omega_small_rad_s,orbital_big_rad_s,orbital_small_rad_s,chi
// An empty field or "nan" is a gap in the curve.
#include <string>
#include <vector>

namespace drumdem::output {

// Writes a gnuplot script beside the PNG (same name, extension .gp; rerunnable by hand) and runs
// gnuplot (pngcairo) to draw `png_path` (atomic). Throws std::runtime_error naming the problem:
// a missing column, gnuplot missing (Debian: gnuplot-nox) or failing.
void plot_timeseries(const std::string& csv_path, const std::string& png_path,
                     const std::vector<std::string>& species_names);

}  // namespace drumdem::output
