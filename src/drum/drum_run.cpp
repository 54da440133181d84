#include "src/drum/drum_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "integrators/integrator.hpp"
#include "src/drum/drum_setup.hpp"
#include "src/drum/observables.hpp"
#include "src/drum/scene_io.hpp"
#include "src/error.hpp"
#include "src/neighbours.hpp"
#include "src/output/atomic_output.hpp"
#include "src/output/progress.hpp"
#include "src/output/snapshot_png.hpp"
#include "src/output/timeseries_plot.hpp"
#include "src/output/vtk_writer.hpp"
#include "src/system.hpp"

namespace drumdem::drum {
namespace {

namespace fs = std::filesystem;

// Drum turns since the spin-up began, for a linear ramp of duration T to |omega|.
double rotations_since(double t, double t0, double ramp_s, double omega_abs) {
  if (t <= t0) return 0;
  const double u = t - t0;
  const double angle = ramp_s > 0 && u < ramp_s ? omega_abs * u * u / (2 * ramp_s)
                                                 : omega_abs * (u - 0.5 * std::max(ramp_s, 0.0));
  return angle / (2 * std::numbers::pi);
}

double rms_speed(const System& sys) {
  const auto s = sys.state().view();
  double sum = 0;
  for (std::size_t i = 0; i < s.layout.discs; ++i) sum += s.vx()[i] * s.vx()[i] + s.vy()[i] * s.vy()[i];
  return std::sqrt(sum / static_cast<double>(std::max<std::size_t>(1, s.layout.discs)));
}

// Height of the settled bed above the drum bottom: the top of the 99th-percentile disc.
double fill_height_m(const System& sys, double drum_radius) {
  const auto s = sys.state().view();
  std::vector<double> top(s.layout.discs);
  for (std::size_t i = 0; i < top.size(); ++i) top[i] = s.y()[i] + sys.kernel().discs().radius_m[i] + drum_radius;
  if (top.empty()) return 0;
  const std::size_t k = static_cast<std::size_t>(0.99 * static_cast<double>(top.size() - 1));
  std::nth_element(top.begin(), top.begin() + static_cast<std::ptrdiff_t>(k), top.end());
  return top[k];
}

output::Frame frame_of(const System& sys, const Scene& scene, double rotations, double drum_angle) {
  const auto s = sys.state().view();
  const DiscProperties& d = sys.kernel().discs();
  output::Frame f;
  f.t_s = sys.time();
  f.rotations = rotations;
  f.drum_radius_m = drum_radius_m(scene);
  f.drum_angle_rad = drum_angle;
  f.x_m = s.x();
  f.y_m = s.y();
  f.vx_m_s = s.vx();
  f.vy_m_s = s.vy();
  f.spin_rad_s = s.spin();
  f.radius_m = d.radius_m;
  f.species = d.species;
  for (const SpeciesSpec& sp : scene.species) f.styles.push_back({sp.name, sp.colour});
  return f;
}

struct MeanSe {
  double mean = 0, standard_error = 0;
  std::size_t samples = 0;
};
MeanSe mean_se(const std::vector<double>& v) {
  MeanSe m;
  m.samples = v.size();
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - m.mean) * (x - m.mean);
    m.standard_error = std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
  }
  return m;
}

}  // namespace

RunResult run_drum(const Scene& scene, const RunOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  validate(scene);
  const KernelSetup setup = kernel_setup(scene);
  const double dt = time_step_s(scene, setup);
  check_time_step(scene, dt, smallest_contact_time_s(scene, setup));
  const std::vector<std::size_t> counts = disc_counts(scene);
  const std::vector<Disc> discs = initial_placement(scene, counts);
  std::vector<std::uint32_t> species;
  for (const Disc& d : discs) species.push_back(static_cast<std::uint32_t>(d.species));
  auto integrator = make_integrator(scene.integrator);

  fs::create_directories(opt.out_dir);
  const std::string resolved = to_toml(scene);
  output::write_text_atomically((fs::path(opt.out_dir) / "scene.toml").string(), resolved);
  std::cerr << "drumdem run: scene \"" << scene.name << "\", " << discs.size() << " discs (";
  for (std::size_t k = 0; k < counts.size(); ++k) std::cerr << (k ? ", " : "") << counts[k] << " " << scene.species[k].name;
  std::cerr << "), dt = " << dt << " s, integrator " << scene.integrator << ", output " << opt.out_dir << "\n"
            << "---- resolved scene ----\n" << resolved << "------------------------\n";

  System sys(ForceKernel(setup, species), discs, PairList{});
  NeighbourList nl(scene.neighbour_skin_m);
  maintain_neighbours(sys, nl);
  const double radius = drum_radius_m(scene), omega = drum_omega_rad_s(scene);
  std::vector<std::string> names;
  for (const SpeciesSpec& sp : scene.species) names.push_back(sp.name);
  RunResult result;
  result.discs = discs.size();
  result.dt_s = dt;

  auto step = [&] {
    integrator->advance(sys, dt);
    maintain_neighbours(sys, nl);
    ++result.steps;
  };

  // 1. Settling with the drum at rest (PHYSICS.md §11: the discs fall under gravity).
  const double min_settle_s = 0.05;
  while (sys.time() < scene.fill.settle_max_s) {
    for (int k = 0; k < 500; ++k) step();
    if (sys.time() > min_settle_s && rms_speed(sys) < scene.fill.settle_speed_m_s) break;
  }
  const double settle_speed = rms_speed(sys);
  result.settled_fill_height_m = fill_height_m(sys, radius);
  const Observables settled = observe(sys, 0.0);
  result.chi_baseline = settled.chi;
  std::cerr << "drumdem run: settled at t = " << sys.time() << " s (rms speed " << settle_speed
            << " m/s), fill height " << 1e3 * result.settled_fill_height_m << " mm = "
            << result.settled_fill_height_m / scene.drum.diameter_m << " D, chi of the mixed fill " << settled.chi
            << "\n";
  if (settle_speed >= scene.fill.settle_speed_m_s)
    std::cerr << "drumdem run: warning: not settled within fill.settle_max_s = " << scene.fill.settle_max_s << " s\n";

  // 2. Spin-up and rotation.
  const double t0 = sys.time();
  sys.set_drum_motion(0, omega, t0, scene.drum.spin_up_s);
  const std::string csv_path = (fs::path(opt.out_dir) / "timeseries.csv").string();
  std::ofstream csv(csv_path);
  if (!csv) reject("--out", opt.out_dir, "the output folder cannot be written");
  write_csv_header(csv, names);
  std::vector<Observables> samples;
  std::unique_ptr<output::PvdIndex> pvd;
  if (scene.output.vtk) {
    fs::create_directories(fs::path(opt.out_dir) / "vtk");
    pvd = std::make_unique<output::PvdIndex>((fs::path(opt.out_dir) / "vtk" / "frames.pvd").string());
  }
  auto write_frame = [&](const Observables& o) {  // a CSV row, and a VTK frame when asked
    write_csv_row(csv, o);
    csv.flush();
    samples.push_back(o);
    if (!pvd) return;
    const std::string name = output::vtu_frame_name(pvd->size());
    output::write_vtu((fs::path(opt.out_dir) / "vtk" / name).string(),
                      frame_of(sys, scene, o.rotations, omega * (sys.time() - t0)));
    pvd->add(sys.time(), name);
  };
  write_frame(settled);

  const double omega_abs = std::abs(omega), total = scene.output.rotations;
  output::Progress progress(total, "rotations", !opt.progress);
  double next_sample = scene.output.sample_every_rotations;
  double next_fine = scene.output.fine_sample_s > 0 ? t0 + scene.output.fine_sample_s : INFINITY;
  std::vector<double> snaps = scene.output.snapshot_rotations;
  std::sort(snaps.begin(), snaps.end());
  std::size_t next_snap = 0;
  const auto loop_start = std::chrono::steady_clock::now();
  std::uint64_t loop_steps = 0;
  double rot = 0;
  while (rot < total) {
    step();
    ++loop_steps;
    rot = rotations_since(sys.time(), t0, scene.drum.spin_up_s, omega_abs);
    const bool rotation_sample = rot >= next_sample - 1e-12 || rot >= total;
    if (rotation_sample || sys.time() >= next_fine) {
      write_frame(observe(sys, rot));
      if (rotation_sample) next_sample += scene.output.sample_every_rotations;
      if (sys.time() >= next_fine) next_fine += scene.output.fine_sample_s;
    }
    while (next_snap < snaps.size() && rot >= snaps[next_snap]) {
      std::ostringstream name;
      name << "snapshot_rot" << std::fixed << std::setprecision(2) << snaps[next_snap] << ".png";
      output::write_snapshot_png((fs::path(opt.out_dir) / name.str()).string(),
                                 frame_of(sys, scene, rot, omega * (sys.time() - t0)));
      ++next_snap;
    }
    if (loop_steps % 2000 == 0 || rot >= total) {
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
      progress.update(std::min(rot, total), sys.time(), secs > 0 ? static_cast<double>(loop_steps) / secs : 0);
    }
    if (opt.stop_after_steps && loop_steps >= opt.stop_after_steps) break;
  }
  progress.finish();
  result.finished = rot >= total;

  // 3. What a person looks at, and the summary.
  output::write_snapshot_png((fs::path(opt.out_dir) / "final.png").string(),
                             frame_of(sys, scene, rot, omega * (sys.time() - t0)));
  csv.close();
  try {
    output::plot_timeseries(csv_path, (fs::path(opt.out_dir) / "timeseries.png").string(), names);
  } catch (const std::exception& e) {
    std::cerr << "drumdem run: warning: no time-series plot: " << e.what() << "\n";
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double loop_secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();

  nlohmann::json summary;
  summary["scene"] = scene.name;
  summary["discs"] = result.discs;
  summary["counts"] = counts;
  summary["species"] = names;
  summary["dt_s"] = dt;
  summary["rotations"] = rot;
  summary["simulated_time_s"] = sys.time();
  summary["steps"] = result.steps;
  summary["wall_seconds"] = result.wall_seconds;
  summary["particle_steps_per_s"] = loop_secs > 0 ? static_cast<double>(loop_steps * result.discs) / loop_secs : 0;
  summary["settled_fill_height_m"] = result.settled_fill_height_m;
  summary["settled_fill_height_over_D"] = result.settled_fill_height_m / scene.drum.diameter_m;
  summary["chi_baseline_mixed_fill"] = result.chi_baseline;
  const double window = std::min(scene.output.summary_last_rotations, rot);
  std::vector<double> chi;
  std::vector<std::vector<double>> h(names.size()), w(names.size()), orb(names.size());
  for (const Observables& o : samples) {
    if (o.rotations < rot - window - 1e-9 || o.rotations <= 0) continue;
    chi.push_back(o.chi);
    for (std::size_t k = 0; k < names.size(); ++k) {
      h[k].push_back(o.species[k].h_m);
      w[k].push_back(o.species[k].spin_rad_s);
      orb[k].push_back(o.species[k].orbital_rad_s);
    }
  }
  auto js = [](const MeanSe& m) { return nlohmann::json{{"mean", m.mean}, {"standard_error", m.standard_error}, {"samples", m.samples}}; };
  summary["window_rotations"] = window;
  summary["chi"] = js(mean_se(chi));
  for (std::size_t k = 0; k < names.size(); ++k) {
    summary["h_m"][names[k]] = js(mean_se(h[k]));
    summary["omega_rad_s"][names[k]] = js(mean_se(w[k]));
    summary["orbital_rad_s"][names[k]] = js(mean_se(orb[k]));
  }
  summary["standard_error_note"] = "standard error of the samples in the window, treated as independent";
  output::write_text_atomically((fs::path(opt.out_dir) / "summary.json").string(), summary.dump(2) + "\n");
  std::cerr << "drumdem run: " << rot << " rotations in " << result.wall_seconds << " s; chi = " << mean_se(chi).mean
            << " (mixed-fill baseline " << result.chi_baseline << "); outputs in " << opt.out_dir << "\n";
  return result;
}

}  // namespace drumdem::drum
