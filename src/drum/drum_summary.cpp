// Step 4 of a drum run: what a person looks at, and the summary (drum_phases.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "src/build_info.hpp"
#include "src/drum/block_average.hpp"
#include "src/drum/drum_phases.hpp"
#include "src/drum/summary_json.hpp"
#include "src/drum/summary_window.hpp"
#include "src/output/atomic_output.hpp"
#include "src/output/timeseries_plot.hpp"

namespace drumdem::drum {
namespace {

namespace fs = std::filesystem;

// The energy budget over the window, from its first sample to its last (docs/model.md "Energy and
// momentum budgets"): the change of each term, the wall's work, and the residual (the budget's
// change) relative to that work.
nlohmann::json energy_window(const Observables& first, const Observables& last) {
  const EnergySample &a = first.energy, &b = last.energy;
  const double wall_work = b.wall_work_J - a.wall_work_J, residual = b.budget_J() - a.budget_J();
  return {{"from_rotations", first.rotations},
          {"to_rotations", last.rotations},
          {"kinetic_change_J", b.kinetic_J - a.kinetic_J},
          {"gravitational_change_J", b.gravitational_J - a.gravitational_J},
          {"elastic_change_J", b.elastic_J - a.elastic_J},
          {"damping_J", b.damping_J - a.damping_J},
          {"friction_J", b.friction_J - a.friction_J},
          {"wall_work_J", wall_work},
          {"residual_J", residual},
          {"residual_over_wall_work", wall_work != 0 ? nlohmann::json(residual / wall_work) : nlohmann::json(nullptr)}};
}

}  // namespace

double summarise(DrumRun& run, SampleRecorder& record, const RotationLoop& loop,
                 std::chrono::steady_clock::time_point wall_start) {
  const Scene& scene = run.scene;
  const RunCounters& rc = run.rc;
  const std::vector<std::string>& names = run.species_names;
  const std::string& out_dir = run.options.out_dir;
  const double rot = rc.rotations;
  const std::size_t discs = run.sys.state().layout().discs;

  record.finish(rot);
  try {
    output::plot_timeseries(record.csv_path(), (fs::path(out_dir) / "timeseries.png").string(), names);
  } catch (const std::exception& e) {
    std::cerr << "drumdem run: warning: no time-series plot: " << e.what() << "\n";
  }
  const double wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  nlohmann::json summary;
  summary["scene"] = scene.name;
  summary["drumdem"] = build_json();  // the build that wrote this summary (a resumed run: the last one)
  summary["discs"] = discs;
  summary["counts"] = run.counts;
  summary["species"] = names;
  summary["dt_s"] = run.dt_s;
  summary["rotations"] = rot;
  summary["simulated_time_s"] = run.sys.time();
  summary["steps"] = rc.steps;
  summary["wall_seconds"] = wall_seconds;
  summary["particle_steps_per_s"] = loop.seconds > 0 ? static_cast<double>(loop.steps * discs) / loop.seconds : 0;
  summary["settled_fill_height_m"] = rc.settled_fill_height_m;
  summary["settled_fill_height_over_D"] = rc.settled_fill_height_m / scene.drum.diameter_m;
  summary["chi_baseline_mixed_fill"] = rc.chi_baseline;
  // The samples of the window: the last summary_last_rotations (the mixed-fill sample excluded).
  const SummaryWindow window =
      summary_window(rot, scene.output.rotations, loop.finished, scene.output.summary_last_rotations);
  std::vector<double> chi, free_flight, with_drum;  // the fractions: of all discs
  std::size_t with_drum_not_recorded = 0;
  std::vector<std::vector<double>> h(names.size()), spin(names.size()), orbital(names.size());
  const Observables* energy_from = nullptr;  // the window's first sample, the mixed fill's included
  for (const Observables& o : rc.samples) {
    if (!window.contains(o.rotations)) continue;
    if (!energy_from) energy_from = &o;
    if (o.rotations <= 0) continue;
    chi.push_back(o.chi);
    const double n = static_cast<double>(discs);
    free_flight.push_back(static_cast<double>(o.free_flight) / n);
    if (o.with_drum)
      with_drum.push_back(static_cast<double>(*o.with_drum) / n);
    else
      ++with_drum_not_recorded;
    for (std::size_t k = 0; k < names.size(); ++k) {
      h[k].push_back(o.species[k].h_m);
      spin[k].push_back(o.species[k].spin_rad_s);
      orbital[k].push_back(o.species[k].orbital_rad_s);
    }
  }
  summary["window_rotations"] = window.length_rotations;
  const BlockAverage chi_average = block_average(chi);
  summary["chi"] = block_average_json(chi_average);
  // The flow regime (docs/scenes.md "Discs moving with the drum"); a sample of a checkpoint older
  // than format 6 has no with-drum count and is left out of its average.
  summary["free_flight_fraction"] = block_average_json(block_average(free_flight));
  summary["with_drum_fraction"] = block_average_json(block_average(with_drum));
  if (with_drum_not_recorded) summary["with_drum_fraction"]["samples_not_recorded"] = with_drum_not_recorded;
  if (energy_from) summary["energy"] = energy_window(*energy_from, rc.samples.back());
  for (std::size_t k = 0; k < names.size(); ++k) {
    summary["h_m"][names[k]] = block_average_json(block_average(h[k]));
    summary["omega_rad_s"][names[k]] = block_average_json(block_average(spin[k]));
    summary["orbital_rad_s"][names[k]] = block_average_json(block_average(orbital[k]));
  }
  // The gate (drumdem verify --quick) that `drumdem run` passes first, or why there was none.
  summary["verified"] = !run.options.verification_json.empty();
  summary["verification"] = run.options.verification_json.empty()
                                ? nlohmann::json{{"skipped", "the gate was not run (--no-verify, or a run from code)"}}
                                : nlohmann::json::parse(run.options.verification_json);
  summary["standard_error_note"] = standard_error_note;
  output::write_text_atomically((fs::path(out_dir) / "summary.json").string(), summary.dump(2) + "\n");

  const IntegratorStats st = run.integrator->stats();
  run.log << "drumdem run: integrator " << run.integrator->info().name << ": " << st.steps << " steps, "
          << st.rejected_steps << " rejected, " << st.force_evaluations << " force evaluations; "
          << run.neighbours.builds() << " neighbour-list builds\n";
  std::cerr << "drumdem run: " << rot << " rotations in " << wall_seconds
            << " s; chi = " << chi_average.mean.value_or(NAN) << " (mixed-fill baseline " << rc.chi_baseline
            << "); outputs in " << out_dir << "\n";
  return wall_seconds;
}

}  // namespace drumdem::drum
