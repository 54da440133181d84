#include "src/output/timeseries_plot.hpp"

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "src/output/atomic_output.hpp"
#include "src/output/csv_columns.hpp"
#include "src/output/gnuplot_runner.hpp"
#include "src/output/plot_style.hpp"

namespace drumdem::output {
namespace {

// gnuplot column numbers (1-based) of what the figure draws.
struct Columns {
  std::size_t x;
  std::string x_label;
  std::vector<std::size_t> h, omega, orbital;  // orbital: 0 where absent
  std::size_t chi;
};

Columns locate_columns(const std::string& csv_path, const std::vector<std::string>& species) {
  const auto header = read_csv_header(csv_path);
  Columns c;
  const bool by_rotations = find_column(header, "rotations") != std::string::npos;
  c.x = 1 + require_column(header, by_rotations ? "rotations" : "t_s", csv_path);
  c.x_label = by_rotations ? "rotations" : "t [s]";
  for (const auto& name : species) {
    c.h.push_back(1 + require_column(header, "h_" + name + "_m", csv_path));
    c.omega.push_back(1 + require_column(header, "omega_" + name + "_rad_s", csv_path));
    const std::size_t orbital = find_column(header, "orbital_" + name + "_rad_s");
    c.orbital.push_back(orbital == std::string::npos ? 0 : orbital + 1);
  }
  c.chi = 1 + require_column(header, "chi", csv_path);
  return c;
}

// One plot clause: data file, `using` expression, colour, dash type, legend title.
// One plot clause: data file, `using` expression, colour, dash type, legend title, axes.
std::string curve(const std::string& data, const std::string& using_expr, const char* colour, int dash,
                  const std::string& title, const char* axes = "x1y1") {
  return gnuplot_quoted(data) + " skip 1 using " + using_expr + " axes " + axes + " with lines lc rgb '" + colour +
         "' dt " + std::to_string(dash) + " title " + gnuplot_quoted(title) + " noenhanced";
}

std::string column_expr(std::size_t x, std::size_t y, const char* scale = "") {
  return std::to_string(x) + ":($" + std::to_string(y) + scale + ")";
}

std::string plot_command(const std::vector<std::string>& clauses) {
  std::string out = "plot ";
  for (std::size_t i = 0; i < clauses.size(); ++i) out += (i ? ", \\\n     " : "") + clauses[i];
  return out + "\n";
}

bool any_orbital(const Columns& c) {
  for (const std::size_t o : c.orbital)
    if (o != 0) return true;
  return false;
}

// The middle panel: spin on the left axis; the orbital angular velocity (near the drum's own
// rate, an order of magnitude larger) dashed on the right axis, so neither flattens the other.
std::string omega_panel(const std::string& csv, const std::vector<std::string>& species, const Columns& c) {
  std::vector<std::string> clauses;
  for (std::size_t p = 0; p < species.size(); ++p) {
    clauses.push_back(curve(csv, column_expr(c.x, c.omega[p]), series_colour(p), 1, species[p] + " spin"));
    if (c.orbital[p] != 0)
      clauses.push_back(
          curve(csv, column_expr(c.x, c.orbital[p]), series_colour(p), 2, species[p] + " orbital", "x1y2"));
  }
  std::string s = "set ylabel 'ω_p spin [rad/s]'\n";
  if (any_orbital(c)) s += "set ytics nomirror\nset y2tics\nset y2label 'orbital ω about centre [rad/s] (dashed)'\n";
  s += plot_command(clauses);
  if (any_orbital(c)) s += "unset y2tics\nunset y2label\nset ytics mirror\n";
  return s;
}

std::string script(const std::string& csv, const std::string& png, const std::vector<std::string>& species,
                   const Columns& c) {
  std::ostringstream s;
  s << "# drumdem time series: h_p, omega_p, chi from " << csv << "\n"
    << pngcairo_terminal(900, 1050) << gnuplot_output_lines(png) << "set datafile separator ','\n"
    << "set grid\nset key outside top center horizontal\nset lmargin 12\nset rmargin 12\n"
    << "set multiplot layout 3,1\nset format x ''\nunset xlabel\n";

  std::vector<std::string> h;
  for (std::size_t p = 0; p < species.size(); ++p)
    h.push_back(curve(csv, column_expr(c.x, c.h[p], "*1000"), series_colour(p), 1, species[p]));
  s << "set ylabel 'h_p [mm] (distance from wall)'\n" << plot_command(h);
  s << omega_panel(csv, species, c);
  s << "set ylabel 'χ = 2(h_b − h_s)/(h_b + h_s)'\nset format x '%g'\nset xlabel " << gnuplot_quoted(c.x_label) << "\n"
    << plot_command({curve(csv, column_expr(c.x, c.chi), "#000000", 1, "χ  (> 0: big inside)"),
                     "0 with lines lc rgb '#999999' dt 3 notitle"});
  s << "unset multiplot\n";
  return s.str();
}

}  // namespace

void plot_timeseries(const std::string& csv_path, const std::string& png_path,
                     const std::vector<std::string>& species_names) {
  if (species_names.empty()) throw std::invalid_argument("plot_timeseries needs at least one species name");
  const Columns c = locate_columns(csv_path, species_names);
  const std::string script_path = std::filesystem::path(png_path).replace_extension(".gp").string();
  // absolute paths, so the kept script reruns from any directory
  const std::string csv_abs = std::filesystem::absolute(csv_path).string();
  const std::string png_abs = std::filesystem::absolute(png_path).string();
  write_text_atomically(script_path, script(csv_abs, png_abs, species_names, c));
  run_gnuplot_to(script_path, png_path);
}

}  // namespace drumdem::output
