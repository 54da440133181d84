#include "src/drum/drum_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>

#include "integrators/integrator.hpp"
#include "src/drum/checkpoint.hpp"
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

// SIGINT and SIGTERM, while a run is in progress, only set a flag; the step loop looks at it after
// every step, writes a checkpoint and stops (docs/checkpoint.md). The previous handlers come back
// when the run ends.
volatile std::sig_atomic_t stop_signal = 0;
void on_stop_signal(int sig) { stop_signal = sig; }

class StopSignals {
 public:
  StopSignals() {
    stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;  // writes in progress go on
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  static int pending() { return stop_signal; }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

bool same_folder(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec);
}

// The resume folder's timeseries.csv must hold at least the `bytes` the checkpoint records (the
// rows written up to it); more is fine (rows written after it, dropped on resume).
void check_timeseries(const RunOptions& opt, std::uint64_t bytes, const std::string& checkpoint_path) {
  const std::string source = (fs::path(opt.resume_dir) / "timeseries.csv").string();
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(source, ec);
  if (ec || size < bytes)
    throw InputError("checkpoint " + checkpoint_path + ": " + source +
                     (ec ? " is missing" : " has " + std::to_string(size) + " bytes") + ", the checkpoint records " +
                     std::to_string(bytes) + "; allowed: the output folder the checkpoint was written in");
}

// Reopens OUT/timeseries.csv for appending with exactly the rows written up to the checkpoint
// (`bytes` long): truncated in place, or copied from the resume folder when --out is another one.
void reopen_timeseries(std::ofstream& csv, const std::string& csv_path, const RunOptions& opt, std::uint64_t bytes,
                       const std::string& checkpoint_path) {
  check_timeseries(opt, bytes, checkpoint_path);
  const std::string source = (fs::path(opt.resume_dir) / "timeseries.csv").string();
  if (same_folder(opt.resume_dir, opt.out_dir)) {
    fs::resize_file(csv_path, bytes);
  } else {
    std::ifstream in(source, std::ios::binary);
    std::string head(bytes, '\0');
    in.read(head.data(), static_cast<std::streamsize>(bytes));
    if (!in) throw std::runtime_error("cannot read " + source);
    output::write_text_atomically(csv_path, head);
  }
  csv.open(csv_path, std::ios::binary | std::ios::app);
  if (!csv) reject("--out", opt.out_dir, "the output folder cannot be written");
}

// A resume into another folder takes the VTK frames written so far along.
void copy_vtk_frames(const RunOptions& opt, const std::vector<PvdEntry>& entries, bool vtk) {
  if (!vtk || same_folder(opt.resume_dir, opt.out_dir)) return;
  fs::create_directories(fs::path(opt.out_dir) / "vtk");
  for (const PvdEntry& e : entries) {
    const fs::path from = fs::path(opt.resume_dir) / "vtk" / e.file;
    std::error_code ec;
    fs::copy_file(from, fs::path(opt.out_dir) / "vtk" / e.file, fs::copy_options::overwrite_existing, ec);
    if (ec) throw InputError("--resume " + opt.resume_dir + ": cannot copy VTK frame " + from.string() + ": " + ec.message());
  }
}

}  // namespace

RunResult run_drum(const Scene& scene, const RunOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  validate(scene);
  const std::string resolved = to_toml(scene);
  std::optional<Checkpoint> resumed;
  std::string resume_path;
  if (!opt.resume_dir.empty()) {
    resume_path = (fs::path(opt.resume_dir) / checkpoint_file_name).string();
    resumed = read_checkpoint(resume_path);
    if (resumed->scene_toml != resolved) {
      const SceneDifference d = first_scene_difference(resumed->scene_toml, resolved);
      throw InputError("--resume " + opt.resume_dir + ": the scene differs from the checkpoint's at " +
                       (d.key.empty() ? std::string("(formatting)") : d.key) + " (checkpoint " + d.checkpoint_value +
                       ", given " + d.given_value +
                       "); allowed: the checkpoint's own scene (resume without a scene file or --set)");
    }
    if (resumed->run.phase != RunPhase::settling) check_timeseries(opt, resumed->run.csv_bytes, resume_path);
  }
  const KernelSetup setup = kernel_setup(scene);
  const double dt = time_step_s(scene, setup);
  check_time_step(scene, dt, smallest_contact_time_s(scene, setup));
  const std::vector<std::size_t> counts = disc_counts(scene);
  const std::vector<Disc> discs = initial_placement(scene, counts);
  std::vector<std::uint32_t> species;
  for (const Disc& d : discs) species.push_back(static_cast<std::uint32_t>(d.species));
  auto integrator = make_integrator(scene.integrator);

  fs::create_directories(opt.out_dir);
  for (const std::string& f : output::remove_stale_temporaries({opt.out_dir, (fs::path(opt.out_dir) / "vtk").string()}))
    std::cerr << "drumdem run: removed " << f << ", left by an interrupted drumdem\n";
  output::write_text_atomically((fs::path(opt.out_dir) / "scene.toml").string(), resolved);
  std::cerr << "drumdem run: scene \"" << scene.name << "\", " << discs.size() << " discs (";
  for (std::size_t k = 0; k < counts.size(); ++k) std::cerr << (k ? ", " : "") << counts[k] << " " << scene.species[k].name;
  std::cerr << "), dt = " << dt << " s, integrator " << scene.integrator << ", output " << opt.out_dir << "\n"
            << "---- resolved scene ----\n" << resolved << "------------------------\n";

  System sys(ForceKernel(setup, species), discs, PairList{});
  NeighbourList nl(scene.neighbour_skin_m);
  const double radius = drum_radius_m(scene), omega = drum_omega_rad_s(scene);
  std::vector<std::string> names;
  for (const SpeciesSpec& sp : scene.species) names.push_back(sp.name);
  RunResult result;
  result.discs = discs.size();
  result.dt_s = dt;
  const double every = scene.output.checkpoint_every_rotations;
  RunCounters rc;
  rc.rotations_target = scene.output.rotations;

  if (resumed) {
    auto refuse = [&](const std::string& what) {
      throw InputError("checkpoint " + resume_path + ": " + what + "; allowed: a checkpoint of this scene");
    };
    if (resumed->system.state.layout().discs != discs.size())
      refuse("it holds " + std::to_string(resumed->system.state.layout().discs) + " discs, the scene places " +
             std::to_string(discs.size()));
    if (resumed->integrator != scene.integrator) refuse("integrator \"" + resumed->integrator + "\", the scene's is \"" + scene.integrator + "\"");
    if (resumed->neighbour_skin_m != scene.neighbour_skin_m) refuse("a different neighbour skin");
    try {
      sys.restore(resumed->system);
    } catch (const std::invalid_argument& e) {
      refuse(e.what());
    }
    nl.restore(resumed->neighbours);
    result.resumed_exactly = integrator->restore_state(sys, resumed->integrator_state);
    rc = resumed->run;
    std::cerr << "drumdem run: resuming from " << resume_path << " at t = " << sys.time() << " s ("
              << (rc.phase == RunPhase::settling ? "settling" : "rotation " + std::to_string(rc.rotations)) << ", "
              << rc.steps << " steps)\n";
    if (!result.resumed_exactly)
      std::cerr << "drumdem run: note: integrator " << scene.integrator
                << " cannot restore its internal state exactly; it restarts from the checkpointed state, so this "
                   "resumed run is not bit-identical to an uninterrupted one\n";
    resumed->system = {};  // the large arrays are in sys now
  } else {
    maintain_neighbours(sys, nl);
  }

  // Health: every step the commit checks for NaN and deep overlaps; every 1000 steps the energy
  // budget (kinetic + elastic + potential + dissipated - wall work) must not have grown by more
  // than 10 % of the energy in play. Either failure stops the run naming dt against t_c.
  const double tc_min = smallest_contact_time_s(scene, setup);
  auto budget = [&] {
    const MechanicalEnergy e = sys.kernel().energy(sys.state().view(), sys.pairs(), sys.history());
    const EnergyLedger& l = sys.ledger();
    return e.total() + l.damping_J + l.friction_J - l.wall_work_J;
  };
  auto energy_in_play = [&] {
    const auto v = sys.state().view();
    const DiscProperties& d = sys.kernel().discs();
    double e = 0;
    for (std::size_t i = 0; i < d.size(); ++i)
      e += d.mass_kg[i] * (0.5 * (v.vx()[i] * v.vx()[i] + v.vy()[i] * v.vy()[i]) + scene.gravity_m_s2 * (v.y()[i] + radius));
    return e + std::abs(sys.ledger().wall_work_J);
  };
  const double budget0 = budget();
  auto step = [&] {
    try {
      integrator->advance(sys, dt);
      maintain_neighbours(sys, nl);
      ++rc.steps;
      if (rc.steps % 1000 == 0 && budget() - budget0 > 0.1 * energy_in_play())
        throw InstabilityError("t = " + std::to_string(sys.time()) + " s: the energy budget grew by more than 10 % of the energy in play");
    } catch (const InstabilityError& e) {
      std::ostringstream os;
      os << e.what() << " (dt = " << dt << " s is " << dt / tc_min << " x the smallest contact time t_c = " << tc_min
         << " s; try a smaller time_step.fraction_of_tc)";
      throw InstabilityError(os.str());
    }
  };

  const std::string checkpoint_path = (fs::path(opt.out_dir) / checkpoint_file_name).string();
  auto save_checkpoint = [&](RunPhase phase) {
    rc.phase = phase;
    Checkpoint c;
    c.scene_toml = resolved;
    c.run = rc;
    c.system = sys.snapshot();
    c.neighbour_skin_m = scene.neighbour_skin_m;
    c.neighbours = nl.snapshot();
    c.integrator = scene.integrator;
    integrator->save_state(c.integrator_state);
    write_checkpoint(checkpoint_path, c);
  };
  std::optional<StopSignals> signals(std::in_place);
  auto interrupted = [&](RunPhase phase) {
    const int sig = StopSignals::pending();
    save_checkpoint(phase);
    const std::string name = sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "signal " + std::to_string(sig);
    std::ostringstream os;
    os << "interrupted by " << name << " at t = " << sys.time() << " s after " << rc.steps << " steps; checkpoint "
       << checkpoint_path << " written; continue with: drumdem run --resume " << opt.out_dir;
    return RunInterrupted(sig, os.str());
  };

  // 1. Settling with the drum at rest (PHYSICS.md §11: the discs fall under gravity), in chunks of
  // 500 steps, each begun only while t < fill.settle_max_s and ended by the speed test.
  const double min_settle_s = 0.05;
  constexpr std::uint64_t settle_chunk = 500;
  if (rc.phase == RunPhase::settling) {
    while (rc.settle_chunk_steps != 0 || sys.time() < scene.fill.settle_max_s) {
      step();
      if (++rc.settle_chunk_steps == settle_chunk) {
        rc.settle_chunk_steps = 0;
        if (sys.time() > min_settle_s && rms_speed(sys) < scene.fill.settle_speed_m_s) break;
      }
      if (StopSignals::pending()) throw interrupted(RunPhase::settling);
    }
    rc.settle_speed_m_s = rms_speed(sys);
    rc.settled_fill_height_m = fill_height_m(sys, radius);
  }
  result.settled_fill_height_m = rc.settled_fill_height_m;
  std::cerr << "drumdem run: settled" << (resumed && rc.phase != RunPhase::settling ? " (before the checkpoint)" : "")
            << " at t = " << (rc.phase == RunPhase::settling ? sys.time() : rc.t0_s) << " s (rms speed "
            << rc.settle_speed_m_s << " m/s), fill height " << 1e3 * rc.settled_fill_height_m
            << " mm = " << rc.settled_fill_height_m / scene.drum.diameter_m << " D";
  if (rc.settle_speed_m_s >= scene.fill.settle_speed_m_s)
    std::cerr << "\ndrumdem run: warning: not settled within fill.settle_max_s = " << scene.fill.settle_max_s << " s";

  // 2. Spin-up and rotation.
  const std::string csv_path = (fs::path(opt.out_dir) / "timeseries.csv").string();
  std::ofstream csv;
  std::unique_ptr<output::PvdIndex> pvd;
  auto open_pvd = [&] {
    if (!scene.output.vtk) return;
    fs::create_directories(fs::path(opt.out_dir) / "vtk");
    pvd = std::make_unique<output::PvdIndex>((fs::path(opt.out_dir) / "vtk" / "frames.pvd").string());
    for (const PvdEntry& e : rc.pvd) pvd->add(e.t_s, e.file);
  };
  auto write_frame = [&](const Observables& o) {  // a CSV row, and a VTK frame when asked
    std::ostringstream row;
    write_csv_row(row, o);
    const std::string text = row.str();
    csv.write(text.data(), static_cast<std::streamsize>(text.size()));
    csv.flush();
    if (!csv) throw std::runtime_error("error while writing " + csv_path);
    rc.csv_bytes += text.size();
    rc.samples.push_back(o);
    if (!pvd) return;
    const std::string name = output::vtu_frame_name(pvd->size());
    output::write_vtu((fs::path(opt.out_dir) / "vtk" / name).string(),
                      frame_of(sys, scene, o.rotations, omega * (sys.time() - rc.t0_s)));
    pvd->add(sys.time(), name);
    rc.pvd.push_back({sys.time(), name});
  };

  std::vector<double> snaps = scene.output.snapshot_rotations;
  std::sort(snaps.begin(), snaps.end());
  if (rc.phase == RunPhase::settling) {
    const Observables settled = observe(sys, 0.0);
    rc.chi_baseline = settled.chi;
    std::cerr << ", chi of the mixed fill " << settled.chi << "\n";
    rc.t0_s = sys.time();
    sys.set_drum_motion(0, omega, rc.t0_s, scene.drum.spin_up_s);
    csv.open(csv_path, std::ios::binary | std::ios::trunc);
    if (!csv) reject("--out", opt.out_dir, "the output folder cannot be written");
    std::ostringstream header;
    write_csv_header(header, names);
    csv << header.str();
    rc.csv_bytes = header.str().size();
    rc.pvd.clear();
    rc.samples.clear();
    open_pvd();
    write_frame(settled);
    rc.rotations = 0;
    rc.next_sample_rotations = scene.output.sample_every_rotations;
    rc.next_fine_sample_s = scene.output.fine_sample_s > 0 ? rc.t0_s + scene.output.fine_sample_s : INFINITY;
    rc.next_snapshot = 0;
    rc.next_checkpoint_rotations = every > 0 ? every : INFINITY;
    save_checkpoint(RunPhase::rotating);  // a restart point after settling
  } else {
    std::cerr << ", chi of the mixed fill " << rc.chi_baseline << "\n";
    reopen_timeseries(csv, csv_path, opt, rc.csv_bytes, resume_path);
    copy_vtk_frames(opt, rc.pvd, scene.output.vtk);
    open_pvd();
  }
  result.chi_baseline = rc.chi_baseline;
  const double t0 = rc.t0_s;

  const double omega_abs = std::abs(omega), total = scene.output.rotations;
  output::Progress progress(total, "rotations", !opt.progress);
  const auto loop_start = std::chrono::steady_clock::now();
  std::uint64_t loop_steps = 0;
  double& rot = rc.rotations;
  while (rot < total) {
    step();
    ++loop_steps;
    rot = rotations_since(sys.time(), t0, scene.drum.spin_up_s, omega_abs);
    const bool rotation_sample = rot >= rc.next_sample_rotations - 1e-12 || rot >= total;
    if (rotation_sample || sys.time() >= rc.next_fine_sample_s) {
      write_frame(observe(sys, rot));
      if (rotation_sample) rc.next_sample_rotations += scene.output.sample_every_rotations;
      if (sys.time() >= rc.next_fine_sample_s) rc.next_fine_sample_s += scene.output.fine_sample_s;
    }
    while (rc.next_snapshot < snaps.size() && rot >= snaps[rc.next_snapshot]) {
      std::ostringstream name;
      name << "snapshot_rot" << std::fixed << std::setprecision(2) << snaps[rc.next_snapshot] << ".png";
      output::write_snapshot_png((fs::path(opt.out_dir) / name.str()).string(),
                                 frame_of(sys, scene, rot, omega * (sys.time() - t0)));
      ++rc.next_snapshot;
    }
    if (loop_steps % 2000 == 0 || rot >= total) {
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
      progress.update(std::min(rot, total), sys.time(), secs > 0 ? static_cast<double>(loop_steps) / secs : 0);
    }
    if (rot >= rc.next_checkpoint_rotations - 1e-12 && rot < total) {
      while (rc.next_checkpoint_rotations <= rot + 1e-12) rc.next_checkpoint_rotations += every;
      save_checkpoint(RunPhase::rotating);
    }
    if (opt.stop_after_steps && loop_steps >= opt.stop_after_steps && rot < total) {
      save_checkpoint(RunPhase::rotating);
      break;
    }
    if (StopSignals::pending()) {
      progress.finish();
      throw interrupted(rot >= total ? RunPhase::finished : RunPhase::rotating);
    }
  }
  progress.finish();
  result.finished = rot >= total;
  if (result.finished) save_checkpoint(RunPhase::finished);
  signals.reset();  // nothing left to save: a signal from here on has its usual effect
  result.steps = rc.steps;
  const std::vector<Observables>& samples = rc.samples;

  // 3. What a person looks at, and the summary.
  output::write_snapshot_png((fs::path(opt.out_dir) / "final.png").string(),
                             frame_of(sys, scene, rot, omega * (sys.time() - t0)));
  csv.close();
  if (!csv) throw std::runtime_error("error while writing " + csv_path);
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
  {
    const IntegratorStats st = integrator->stats();
    std::cerr << "drumdem run: integrator " << integrator->info().name << ": " << st.steps << " steps, "
              << st.rejected_steps << " rejected, " << st.force_evaluations << " force evaluations; "
              << nl.builds() << " neighbour-list builds\n";
  }
  std::cerr << "drumdem run: " << rot << " rotations in " << result.wall_seconds << " s; chi = " << mean_se(chi).mean
            << " (mixed-fill baseline " << result.chi_baseline << "); outputs in " << opt.out_dir << "\n";
  return result;
}

}  // namespace drumdem::drum
