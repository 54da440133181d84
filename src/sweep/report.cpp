// sweep.json and the chi figure of a sweep (docs/sweep.md "Report").
#include "src/sweep/report.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "src/output/atomic_output.hpp"
#include "src/output/gnuplot_runner.hpp"
#include "src/output/plot_style.hpp"
#include "src/sweep/point_record.hpp"

namespace drumdem::sweep {

namespace fs = std::filesystem;

namespace {

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  return nlohmann::json::parse(in, nullptr, false);
}

nlohmann::json point_entry(const Plan& plan, const std::string& out_dir, std::size_t k, const std::string& scene) {
  const std::string folder = point_folder(plan, out_dir, k);
  nlohmann::json e;
  e["index"] = k;
  e["folder"] = (fs::path("points") / fs::path(folder).filename()).string();
  e["values"] = point_values_json(plan, k);
  const std::string base = point_base(plan, k);
  e["base"] = base.empty() ? nlohmann::json(nullptr) : nlohmann::json(base);
  const PointStatus st = point_status(folder, scene);  // one read of the folder's record and summary
  const nlohmann::json& record = st.record;
  const nlohmann::json& summary = st.summary;
  e["status"] = st.word;
  const bool finished = e["status"] == "finished";
  if (e["status"] == "to extend" && summary.contains("rotations"))  // a shorter run, to be extended
    e["rotations"] = summary["rotations"];
  if (record.contains("last")) {  // `last` an object (read_point_record)
    const nlohmann::json& last = record["last"];
    e["exit_code"] = last.value("exit_code", nlohmann::json());
    e["wall_seconds"] = last.value("wall_seconds", nlohmann::json());
    e["attempts"] = record.contains("attempts") ? record["attempts"].size() : 0;
  }
  if (!finished) return e;
  for (const char* key : {"rotations", "window_rotations", "discs", "dt_s", "chi", "h_m", "omega_rad_s",
                          "orbital_rad_s", "free_flight_fraction", "with_drum_fraction"})
    if (summary.contains(key)) e[key] = summary[key];
  return e;
}

struct Figure {
  int x = -1, curves = -1;  // axis indices; curves -1: one curve
  std::string note;
};

Figure choose_axes(const Plan& plan) {
  Figure f;
  auto find = [&](const std::string& key) {
    for (std::size_t a = 0; a < plan.axes.size(); ++a)
      if (plan.axes[a].key == key) return static_cast<int>(a);
    return -1;
  };
  auto numeric = [&](int a) {
    for (const AxisValue& v : plan.axes[a].values)
      if (!v.number) return false;
    return true;
  };
  auto candidate = [&](int a) { return plan.axes[a].key != "fill.seed" && plan.axes[a].values.size() >= 2; };
  if (point_count(plan) < 2) {
    f.note = "one point: no figure";
    return f;
  }
  f.x = plan.report_x.empty() ? -1 : find(plan.report_x);
  for (int a = 0; f.x < 0 && a < static_cast<int>(plan.axes.size()); ++a)
    if (candidate(a) && numeric(a)) f.x = a;
  if (f.x < 0 || !numeric(f.x)) {
    f.note = f.x < 0 ? "no numeric axis with two or more values (fill.seed aside) to put along x: no figure"
                     : "report.x = \"" + plan.axes[f.x].key + "\" is not numeric: no figure";
    f.x = -1;
    return f;
  }
  f.curves = plan.report_curves.empty() ? -1 : find(plan.report_curves);
  for (int a = 0; plan.report_curves.empty() && f.curves < 0 && a < static_cast<int>(plan.axes.size()); ++a)
    if (a != f.x && candidate(a)) f.curves = a;
  return f;
}

struct Marker {
  std::vector<double> chi, se;
};

// chi.dat: one gnuplot block per curve (x, mean chi, error bar, points), blocks two blank lines apart.
std::string figure_data(const Plan& plan, const nlohmann::json& points, const Figure& f,
                        std::vector<std::string>& titles) {
  const std::size_t ncurves = f.curves < 0 ? 1 : plan.axes[f.curves].values.size();
  std::vector<std::map<std::size_t, Marker>> curves(ncurves);
  for (const nlohmann::json& p : points) {
    if (p["status"] != "finished" || !p["chi"]["mean"].is_number() || !p["chi"]["standard_error"].is_number())
      continue;  // not finished, or no samples in its window (chi written as null)
    const std::vector<std::size_t> c = point_choice(plan, p["index"].get<std::size_t>());
    Marker& m = curves[f.curves < 0 ? 0 : c[f.curves]][c[f.x]];
    m.chi.push_back(p["chi"]["mean"].get<double>());
    m.se.push_back(p["chi"]["standard_error"].get<double>());
  }
  std::ostringstream os;
  os.precision(10);
  for (std::size_t i = 0; i < ncurves; ++i) {
    titles.push_back(f.curves < 0 ? "chi" : plan.axes[f.curves].key + " = " + plan.axes[f.curves].values[i].label);
    os << "# " << titles.back() << "\n# x chi error_bar points\n";
    for (const auto& [xi, m] : curves[i]) {
      const double n = static_cast<double>(m.chi.size());
      double mean = 0, ss = 0;
      for (const double c : m.chi) mean += c / n;
      for (const double c : m.chi) ss += (c - mean) * (c - mean);
      const double err = m.chi.size() > 1 ? std::sqrt(ss / (n - 1) / n) : m.se[0];  // standard error over the points
      os << *plan.axes[f.x].values[xi].number << " " << mean << " " << err << " " << m.chi.size() << "\n";
    }
    os << (curves[i].empty() ? "nan nan nan 0\n" : "") << "\n\n";
  }
  return os.str();
}

std::string figure_script(const Plan& plan, const Figure& f, const std::string& dat, const std::string& png,
                          const std::vector<std::string>& titles) {
  std::ostringstream s;
  s << "# drumdem sweep " << plan.name << ": chi against " << plan.axes[f.x].key << "\n"
    << output::pngcairo_terminal(900, 600) << output::gnuplot_output_lines(png) << "set grid\nset key outside right\n"
    << "set title " << output::gnuplot_quoted("sweep " + plan.name) << " noenhanced\n"
    << "set xlabel " << output::gnuplot_quoted(plan.axes[f.x].key) << " noenhanced\n"
    << "set ylabel 'χ = 2(h_b − h_s)/(h_b + h_s)'\nset offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\nplot ";
  for (std::size_t i = 0; i < titles.size(); ++i)
    s << (i ? ", \\\n     " : "") << output::gnuplot_quoted(dat) << " index " << i
      << " using 1:2:3 with yerrorlines lc rgb '" << output::series_colour(i) << "' pt 7 title "
      << output::gnuplot_quoted(titles[i]) << " noenhanced";
  s << ", \\\n     0 with lines lc rgb '#999999' dt 3 notitle\n";
  return s.str();
}

}  // namespace

ReportResult write_report(const Plan& plan, const std::string& out_dir, const std::vector<std::string>& scenes) {
  ReportResult r;
  r.points = point_count(plan);
  nlohmann::json j;
  j["plan"] = fs::absolute(plan.path).string();
  j["name"] = plan.name;
  j["base"] = plan.base_scene.empty() ? nlohmann::json(nullptr) : nlohmann::json(plan.base_scene);
  j["set"] = plan.fixed;
  j["axes"] = nlohmann::json::array();
  for (const Axis& a : plan.axes) {
    nlohmann::json values = nlohmann::json::array();
    for (const AxisValue& v : a.values) values.push_back(value_json(v));
    j["axes"].push_back({{"key", a.key}, {"values", values}});
  }
  j["points"] = nlohmann::json::array();
  for (std::size_t k = 0; k < r.points; ++k) {
    j["points"].push_back(point_entry(plan, out_dir, k, scenes.at(k)));
    if (j["points"].back()["status"] == "finished") ++r.finished;
  }
  const Figure f = choose_axes(plan);
  if (f.x >= 0 && r.finished == 0) {
    r.plot_note = "no finished point yet: no figure";
  } else if (f.x >= 0) {
    const fs::path png = fs::absolute(fs::path(out_dir) / "chi.png");
    const fs::path dat = fs::path(png).replace_extension(".dat"), gp = fs::path(png).replace_extension(".gp");
    std::vector<std::string> titles;
    output::write_text_atomically(dat.string(), figure_data(plan, j["points"], f, titles));
    output::write_text_atomically(gp.string(), figure_script(plan, f, dat.string(), png.string(), titles));
    try {
      output::run_gnuplot_to(gp.string(), png.string());
      r.plot_path = png.string();
      r.plot_note = "chi against " + plan.axes[f.x].key +
                    (f.curves >= 0 ? ", one curve per " + plan.axes[f.curves].key : std::string(""));
    } catch (const std::exception& e) {
      r.plot_note = std::string("warning: no figure: ") + e.what();
    }
  } else {
    r.plot_note = f.note;
  }
  j["figure"] = r.plot_path.empty() ? nlohmann::json(nullptr)
                                    : nlohmann::json{{"file", "chi.png"},
                                                     {"x", plan.axes[f.x].key},
                                                     {"curves", f.curves >= 0 ? nlohmann::json(plan.axes[f.curves].key)
                                                                              : nlohmann::json(nullptr)}};
  j["figure_note"] = r.plot_note;
  r.json_path = (fs::path(out_dir) / "sweep.json").string();
  fs::create_directories(out_dir);
  output::write_text_atomically(r.json_path, j.dump(2) + "\n");
  return r;
}

nlohmann::json read_report(const std::string& out_dir) { return read_json(fs::path(out_dir) / "sweep.json"); }

}  // namespace drumdem::sweep
