#pragma once
// Small many-disc scenes for work–precision and stability runs of the integrators: a granular
// gas (hundreds of discs colliding in a resting drum, no gravity) and a dense loaded pile
// (discs settled under gravity). Both use the study's material (E = 1e7 Pa, nu = 0.3, A for
// e = 0.9 at 1 m/s, mu = 0.5) and disc sizes (r = 1.0 and 1.5 mm, equal areas).
#include <cstdint>
#include <string>
#include <vector>

#include "integrators/integrator.hpp"
#include "src/force_kernel.hpp"
#include "src/state.hpp"

namespace drumdem::verification {

struct ManyDiscScene {
  std::string name;
  KernelSetup setup;
  std::vector<Disc> discs;
  double skin_m = 1e-3;
  double contact_time_s = 0;  // smallest elastic t_c at 1 m/s, the unit of dt in reports
  double energy_scale_J = 0;  // kinetic + potential above the drum bottom at the start
};

// area_fraction: of the drum covered by discs (random sequential addition jams near 0.547).
ManyDiscScene granular_gas(std::size_t discs, std::uint64_t seed = 7, double area_fraction = 0.3);
ManyDiscScene loaded_pile(std::size_t discs, std::uint64_t seed = 7);

struct ManyDiscRun {
  std::vector<double> final_state;  // flat [x|y|vx|vy|spin] of the discs at t_end
  IntegratorStats stats;
  double cpu_s = 0;
  double energy_residual_relative = 0;  // (E + dissipated - wall work - E0) / energy_scale
  double max_overlap_fraction = 0;
  std::string failure;  // empty when the run survived; else why it broke
};

// Runs a scene to t_end. With stop_on_energy_gain, a budget residual above +10 % of the energy
// scale counts as a failure (checked every 100 steps); InstabilityError is caught into failure.
ManyDiscRun run_many_disc(const ManyDiscScene& scene, const std::string& integrator, const IntegratorOptions& options,
                          double dt_s, double t_end_s);

// RMS difference of positions (relative to the smallest radius) between two final states.
double position_error(const ManyDiscRun& a, const ManyDiscRun& reference, double r_min_m);

}  // namespace drumdem::verification
