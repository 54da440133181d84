#include "src/output/loglog_plot.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "src/output/atomic_output.hpp"
#include "src/output/csv_columns.hpp"
#include "src/output/gnuplot_runner.hpp"
#include "src/output/plot_style.hpp"

namespace drumdem::output {
namespace {

struct Series {
  std::string name;
  std::vector<std::pair<double, double>> points;
};

double parse_number(const std::string& field, const std::string& path, std::size_t line_no) {
  double v = 0;
  const auto r = std::from_chars(field.data(), field.data() + field.size(), v);
  if (field.empty() || r.ec != std::errc() || r.ptr != field.data() + field.size())
    throw std::runtime_error("CSV " + path + " line " + std::to_string(line_no) + ": \"" + field +
                             "\" is not a number");
  return v;
}

std::vector<Series> read_series(const std::string& path) {
  const auto header = read_csv_header(path);
  const std::size_t is = require_column(header, "series", path), ix = require_column(header, "x", path),
                    iy = require_column(header, "y", path);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // the header
  std::vector<Series> series;
  for (std::size_t line_no = 2; std::getline(in, line); ++line_no) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto f = split_csv_line(line);
    if (f.size() < header.size())
      throw std::runtime_error("CSV " + path + " line " + std::to_string(line_no) + " has " + std::to_string(f.size()) +
                               " fields, the header " + std::to_string(header.size()));
    Series* s = nullptr;
    for (auto& e : series)
      if (e.name == f[is]) s = &e;
    if (!s) s = &series.emplace_back(Series{f[is], {}});
    s->points.emplace_back(parse_number(f[ix], path, line_no), parse_number(f[iy], path, line_no));
  }
  if (series.empty()) throw std::runtime_error("CSV " + path + " has no data rows");
  return series;
}

// gnuplot data blocks, one per series, separated by two blank lines (selected with `index`).
std::string data_blocks(const std::vector<Series>& series) {
  std::ostringstream os;
  os.precision(17);
  for (const auto& s : series) {
    os << "# " << s.name << "\n";
    for (const auto& [x, y] : s.points) os << x << " " << y << "\n";
    os << "\n\n";
  }
  return os.str();
}

std::string script(const std::string& data, const std::string& png, const std::vector<Series>& series,
                   const std::string& title, const std::string& x_label, const std::string& y_label) {
  std::ostringstream s;
  s << pngcairo_terminal(900, 700) << gnuplot_output_lines(png) << "set title " << gnuplot_quoted(title)
    << " noenhanced\nset xlabel " << gnuplot_quoted(x_label) << " noenhanced\nset ylabel " << gnuplot_quoted(y_label)
    << " noenhanced\n"
    << "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\n"
    << "set grid xtics ytics lc rgb '#bbbbbb'\nset key below horizontal\n"
    << "plot ";
  for (std::size_t i = 0; i < series.size(); ++i)
    s << (i ? ", \\\n     " : "") << gnuplot_quoted(data) << " index " << i
      << " using 1:2 with linespoints pt 7 ps 0.8 lc rgb '" << series_colour(i) << "' title "
      << gnuplot_quoted(series[i].name) << " noenhanced";
  s << "\n";
  return s.str();
}

}  // namespace

void plot_loglog(const std::string& csv_path, const std::string& png_path, const std::string& title,
                 const std::string& x_label, const std::string& y_label) {
  const auto series = read_series(csv_path);
  const std::filesystem::path png_abs = std::filesystem::absolute(png_path);
  const std::string data_path = std::filesystem::path(png_abs).replace_extension(".dat").string();
  const std::string script_path = std::filesystem::path(png_abs).replace_extension(".gp").string();
  write_text_atomically(data_path, data_blocks(series));
  write_text_atomically(script_path, script(data_path, png_abs.string(), series, title, x_label, y_label));
  run_gnuplot_to(script_path, png_path);
}

}  // namespace drumdem::output
