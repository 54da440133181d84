// The files a person looks at: the PNG snapshot (read back with cairo), the .vtu/.pvd files (read
// back with the real VTK reader, python3-vtk9), the gnuplot figures and the plain progress lines.
#include <cairo.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "src/output/frame.hpp"
#include "src/output/loglog_plot.hpp"
#include "src/output/progress.hpp"
#include "src/output/snapshot_png.hpp"
#include "src/output/timeseries_plot.hpp"
#include "src/output/vtk_writer.hpp"
#include "tests/terminal_helpers.hpp"

namespace fs = std::filesystem;
using namespace drumdem::output;

namespace {

// Debian's interpreter: python3-vtk9 installs vtk for it only (a python3 earlier on PATH, e.g.
// from pyenv, does not see it).
const char* const kPython = "/usr/bin/python3";

// Three discs in a 0.1 m drum centred at (0.2, 0.1): two "big" (red), one "small" (blue).
struct SampleFrame {
  std::vector<double> x{0.23, 0.15, 0.2}, y{0.12, 0.05, 0.16}, vx{0.1, -0.2, 0.3}, vy{0.0, 0.4, -0.5},
      spin{1.5, -2.5, 3.5}, radius{0.01, 0.01, 0.005};
  std::vector<std::uint32_t> species{0, 0, 1};
  Frame frame() const {
    Frame f;
    f.t_s = 1.25;
    f.rotations = 3.125;
    f.drum_cx_m = 0.2;
    f.drum_cy_m = 0.1;
    f.drum_radius_m = 0.1;
    f.drum_angle_rad = 0.7;
    f.x_m = x;
    f.y_m = y;
    f.vx_m_s = vx;
    f.vy_m_s = vy;
    f.spin_rad_s = spin;
    f.radius_m = radius;
    f.species = species;
    f.styles = {{"big", "#ff0000"}, {"small", "#0000ff"}};
    return f;
  }
};

class OutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("drumdem_test_output_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // No temporary files left behind by the atomic writes.
  void expect_no_temporaries() const {
    for (const auto& e : fs::directory_iterator(dir_))
      EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
  fs::path dir_;
};

struct Ran {
  int status;
  std::string output;
};

Ran run(const std::string& command) {
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int st = ::pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

// Runs a python script with VTK; fails the test (not skips) if python3-vtk9 is missing.
std::string run_python(const std::string& script_path, const std::string& args) {
  const Ran r = run(std::string(kPython) + " " + script_path + " " + args);
  EXPECT_EQ(r.status, 0) << "python3 with vtk (Debian python3-vtk9, installed by scripts/setup.sh) failed:\n"
                         << r.output;
  return r.output;
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

bool has_png_signature(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && std::string(sig, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

// 0xRRGGBB of an RGB24/ARGB32 image pixel.
std::uint32_t pixel_rgb(cairo_surface_t* s, double x_px, double y_px) {
  const int x = static_cast<int>(std::floor(x_px)), y = static_cast<int>(std::floor(y_px));
  const unsigned char* row = cairo_image_surface_get_data(s) + y * cairo_image_surface_get_stride(s);
  return reinterpret_cast<const std::uint32_t*>(row)[x] & 0xffffffu;
}

// ---- snapshot PNG ----------------------------------------------------------------------------

TEST_F(OutputTest, SnapshotIsAPngWithDiscsInTheirSpeciesColour) {
  const SampleFrame sample;
  const Frame f = sample.frame();
  const std::string png = path("snap.png");
  write_snapshot_png(png, f, 600);
  ASSERT_TRUE(has_png_signature(png));
  expect_no_temporaries();

  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  const SnapshotLayout L = snapshot_layout(f, 600);
  EXPECT_EQ(cairo_image_surface_get_width(s), 600);
  EXPECT_EQ(cairo_image_surface_get_height(s), L.height_px);
  cairo_surface_flush(s);
  EXPECT_EQ(pixel_rgb(s, L.to_x_px(sample.x[0]), L.to_y_px(sample.y[0])), 0xff0000u);
  EXPECT_EQ(pixel_rgb(s, L.to_x_px(sample.x[1]), L.to_y_px(sample.y[1])), 0xff0000u);
  EXPECT_EQ(pixel_rgb(s, L.to_x_px(sample.x[2]), L.to_y_px(sample.y[2])), 0x0000ffu);
  // to scale: a point 1.5 radii from the small disc's centre is not blue
  EXPECT_NE(pixel_rgb(s, L.to_x_px(sample.x[2] + 1.5 * sample.radius[2]), L.to_y_px(sample.y[2])), 0x0000ffu);
  cairo_surface_destroy(s);
}

TEST_F(OutputTest, SnapshotRejectsAnInconsistentFrame) {
  SampleFrame sample;
  Frame f = sample.frame();
  f.styles[1].colour = "blue";
  EXPECT_THROW(write_snapshot_png(path("a.png"), f), std::invalid_argument);
  f = sample.frame();
  f.radius_m = f.radius_m.first(2);
  EXPECT_THROW(write_snapshot_png(path("b.png"), f), std::invalid_argument);
  f = sample.frame();
  f.styles.pop_back();  // species 1 has no style
  EXPECT_THROW(write_snapshot_png(path("c.png"), f), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path("a.png")) || fs::exists(path("b.png")) || fs::exists(path("c.png")));
}

// ---- VTK -------------------------------------------------------------------------------------

TEST_F(OutputTest, VtuIsReadByTheVtkReader) {
  const SampleFrame sample;
  const std::string vtu = path("frame_000000.vtu");
  write_vtu(vtu, sample.frame());
  expect_no_temporaries();
  write(path("read.py"), R"(import sys, vtk
r = vtk.vtkXMLUnstructuredGridReader()
r.SetFileName(sys.argv[1])
r.Update()
if r.GetErrorCode() != 0: sys.exit("reader error %d" % r.GetErrorCode())
g = r.GetOutput()
pd = g.GetPointData()
print(g.GetNumberOfPoints(), g.GetNumberOfCells(), g.GetCellType(2))
print(repr(g.GetPoint(1)[0]), repr(g.GetPoint(1)[1]), g.GetPoint(1)[2])
print(pd.GetArray("species").GetDataTypeAsString(), pd.GetArray("species").GetValue(2))
print(repr(pd.GetArray("radius").GetValue(2)))
v = pd.GetArray("velocity")
print(v.GetNumberOfComponents(), repr(v.GetComponent(1, 1)))
print(repr(pd.GetArray("spin").GetValue(1)))
print(repr(g.GetFieldData().GetArray("TimeValue").GetValue(0)))
)");
  std::istringstream out(run_python(path("read.py"), vtu));
  std::size_t points = 0, cells = 0;
  int cell_type = 0, species = -1, components = 0;
  double x = 0, y = 0, z = 1, radius = 0, vy = 0, spin = 0, time = 0;
  std::string species_type;
  out >> points >> cells >> cell_type >> x >> y >> z >> species_type >> species >> radius >> components >> vy >> spin >>
      time;
  ASSERT_TRUE(out) << out.str();
  EXPECT_EQ(points, 3u);
  EXPECT_EQ(cells, 3u);
  EXPECT_EQ(cell_type, 1);    // VTK_VERTEX
  EXPECT_EQ(x, sample.x[1]);  // exact: written in shortest round-trip form
  EXPECT_EQ(y, sample.y[1]);
  EXPECT_EQ(z, 0.0);
  EXPECT_EQ(species_type, "int");
  EXPECT_EQ(species, 1);
  EXPECT_EQ(radius, sample.radius[2]);
  EXPECT_EQ(components, 3);
  EXPECT_EQ(vy, sample.vy[1]);
  EXPECT_EQ(spin, sample.spin[1]);
  EXPECT_EQ(time, 1.25);
}

TEST_F(OutputTest, PvdListsEveryFrameAndIsValidAfterEachAdd) {
  const SampleFrame sample;
  // Debian's VTK 9.1 has no .pvd reader (vtkXMLCollectionReader is ParaView's), so the index is
  // parsed as XML and every data set it names is read with the VTK reader.
  write(path("read_pvd.py"), R"(import sys, os, vtk
import xml.etree.ElementTree as ET
pvd = sys.argv[1]
sets = ET.parse(pvd).getroot().find("Collection").findall("DataSet")
print(len(sets))
for d in sets:
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(os.path.join(os.path.dirname(pvd), d.get("file")))
    r.Update()
    print(d.get("timestep"), r.GetOutput().GetNumberOfPoints())
print(ET.parse(pvd).getroot().get("type"))
)");
  PvdIndex index(path("run.pvd"));
  EXPECT_EQ(run_python(path("read_pvd.py"), path("run.pvd")).substr(0, 2), "0\n");  // valid while empty

  Frame f = sample.frame();
  write_vtu(path(vtu_frame_name(0)), f);
  index.add(0.0, vtu_frame_name(0));
  f.t_s = 0.5;
  f.x_m = f.x_m.first(2);
  f.y_m = f.y_m.first(2);
  f.vx_m_s = f.vx_m_s.first(2);
  f.vy_m_s = f.vy_m_s.first(2);
  f.spin_rad_s = f.spin_rad_s.first(2);
  f.radius_m = f.radius_m.first(2);
  f.species = f.species.first(2);
  write_vtu(path(vtu_frame_name(1)), f);
  index.add(0.5, vtu_frame_name(1));
  EXPECT_EQ(vtu_frame_name(1), "frame_000001.vtu");
  expect_no_temporaries();

  EXPECT_EQ(run_python(path("read_pvd.py"), path("run.pvd")), "2\n0 3\n0.5 2\nCollection\n");
}

// ---- plots -----------------------------------------------------------------------------------

std::string timeseries_csv() {
  std::ostringstream os;
  os << "t_s,rotations,h_big_m,h_small_m,omega_big_rad_s,omega_small_rad_s,orbital_big_rad_s,"
        "orbital_small_rad_s,chi,extra_column\n";
  for (int k = 0; k <= 40; ++k) {
    const double rot = 0.25 * k, hb = 0.03 + 0.01 * (1 - std::exp(-rot / 3)), hs = 0.02;
    os << 0.4 * rot << "," << rot << "," << hb << "," << hs << "," << -2 * std::exp(-rot / 4) << ","
       << 1 - std::exp(-rot / 2) << "," << 15.0 << "," << 15.5 << "," << 2 * (hb - hs) / (hb + hs) << ",7\n";
  }
  return os.str();
}

TEST_F(OutputTest, TimeseriesPlotDrawsAPng) {
  write(path("series.csv"), timeseries_csv());
  plot_timeseries(path("series.csv"), path("series.png"), {"big", "small"});
  ASSERT_TRUE(has_png_signature(path("series.png")));
  EXPECT_GT(fs::file_size(path("series.png")), 20000u);
  EXPECT_TRUE(fs::exists(path("series.gp")));  // kept beside the figure, rerunnable by hand
  expect_no_temporaries();
}

TEST_F(OutputTest, TimeseriesPlotNamesAMissingColumn) {
  write(path("series.csv"), "t_s,rotations,h_big_m,chi\n0,0,0.01,0\n");
  try {
    plot_timeseries(path("series.csv"), path("series.png"), {"big"});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("omega_big_rad_s"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path("series.png")));
}

TEST_F(OutputTest, PlotsSayWhenGnuplotIsMissing) {
  write(path("series.csv"), timeseries_csv());
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", dir_.c_str(), 1);  // a PATH without gnuplot
  std::string message;
  try {
    plot_timeseries(path("series.csv"), path("series.png"), {"big", "small"});
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_NE(message.find("gnuplot-nox"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(path("series.png")));
}

TEST_F(OutputTest, LogLogPlotDrawsOneLinePerSeries) {
  std::ostringstream csv;
  csv << "x,series,y,note\n";
  for (int k = 0; k < 6; ++k) {
    const double dt = std::pow(2.0, -k);
    csv << 0.1 / dt << ",velocity_verlet," << 1e-3 * dt * dt << ",a\n";
    csv << 0.25 / dt << ",gear5," << 1e-4 * std::pow(dt, 4) << ",b\n";
  }
  write(path("wp.csv"), csv.str());
  plot_loglog(path("wp.csv"), path("wp.png"), "work-precision", "CPU time [s]", "error in x [m]");
  ASSERT_TRUE(has_png_signature(path("wp.png")));
  EXPECT_GT(fs::file_size(path("wp.png")), 10000u);
  std::ifstream dat(path("wp.dat"));
  const std::string text{std::istreambuf_iterator<char>(dat), {}};
  EXPECT_NE(text.find("# velocity_verlet"), std::string::npos);
  EXPECT_NE(text.find("# gear5"), std::string::npos);
}

TEST_F(OutputTest, LogLogPlotNamesABadField) {
  write(path("wp.csv"), "series,x,y\na,1,2\na,oops,3\n");
  try {
    plot_loglog(path("wp.csv"), path("wp.png"), "t", "x", "y");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
}

// ---- progress --------------------------------------------------------------------------------

// The lines a Progress in plain mode writes to stderr for the given updates (done, done * t_per_unit).
std::vector<std::string> plain_lines(Progress&& p, const std::vector<double>& updates, double t_per_unit) {
  ::testing::internal::CaptureStderr();
  for (const double done : updates) p.update(done, t_per_unit * done, 1.5e5);
  p.finish();
  const std::string out = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out.find('\r'), std::string::npos);
  std::istringstream lines(out);
  std::vector<std::string> got;
  for (std::string l; std::getline(lines, l);) got.push_back(l);
  return got;
}

TEST(Progress, PlainModePrintsOneLinePerWholeUnit) {
  const std::vector<std::string> got =
      plain_lines(Progress(3, "rotations", /*force_plain=*/true), {0.2, 0.5, 0.99, 1.0, 1.4, 2.6, 2.9, 3.0}, 0.4);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].rfind("1/3 rotations  t = 0.400 s  1.5e+05 steps/s", 0), 0u) << got[0];
  EXPECT_EQ(got[1].rfind("2/3 rotations  t = 1.040 s", 0), 0u) << got[1];
  EXPECT_EQ(got[2].rfind("3/3 rotations  t = 1.200 s", 0), 0u) << got[2];
  EXPECT_NE(got[2].find("ETA 0.0s"), std::string::npos) << got[2];
}

// A drum run's progress to a log: one line per sample (line_every_units = the sample interval) at
// most; updates that skip a sample print the latest one only.
TEST(Progress, PlainModePrintsAtMostOneLinePerSample) {
  const std::vector<std::string> got =
      plain_lines(Progress(1, "rotations", /*force_plain=*/true, /*line_every_units=*/0.25),
                  {0.1, 0.26, 0.3, 0.74, 0.76, 0.9, 1.0}, 1.0);
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[0].rfind("0.25/1 rotations  t = 0.260 s", 0), 0u) << got[0];
  EXPECT_EQ(got[1].rfind("0.5/1 rotations  t = 0.740 s", 0), 0u) << got[1];
  EXPECT_EQ(got[2].rfind("0.75/1 rotations  t = 0.760 s", 0), 0u) << got[2];
  EXPECT_EQ(got[3].rfind("1/1 rotations  t = 1.000 s", 0), 0u) << got[3];
}

// On a terminal: one live bar, redrawn in place (\r, at most 5 times a second), ended by one
// newline, never the plain lines; the count as fine as the total (0.050/0.05, not 0.1/0.05).
TEST(Progress, TerminalModeRedrawsOneLiveBar) {
  DRUMDEM_REQUIRE_PSEUDO_TERMINAL();
  const std::string out = drumdem::testing::stderr_on_terminal([] {
    Progress p(0.05, "rotations", /*force_plain=*/false, /*line_every_units=*/0.01);
    for (const double done : {0.01, 0.02, 0.03, 0.04, 0.05}) p.update(done, done, 1.5e5);
    p.finish();
  });
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.front(), '\r') << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_EQ(out.back(), '\n') << out;
  EXPECT_EQ(out.find("elapsed"), std::string::npos) << out;  // a plain line's word
  const std::string last = out.substr(out.rfind('\r'));
  EXPECT_EQ(last.rfind("\r[########################] 0.050/0.05 rotations  t = 0.050 s", 0), 0u) << last;
}

TEST(Progress, DurationsReadAsAPersonWritesThem) {
  EXPECT_EQ(format_duration_s(0.42), "0.4s");
  EXPECT_EQ(format_duration_s(42), "42s");
  EXPECT_EQ(format_duration_s(185), "3m05s");
  EXPECT_EQ(format_duration_s(3725), "1h02m");
  EXPECT_EQ(format_duration_s(-1), "?");
}

}  // namespace
