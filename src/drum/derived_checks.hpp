#pragma once
// Checks of the quantities a run derives from a validated scene, made where they are computed
// (drum_setup.cpp, drum_context.cpp): each input can be finite and in its own range while what
// follows from it overflows or underflows (a Young's modulus of 1e308 gives k_n = nan, a density of
// 1e-300 a mass of 3e-309 kg). Each failure is an InputError naming the input key most likely to
// blame (the one furthest, on a log scale, from its default), its value, the other keys the
// quantity depends on, and the allowed range of the derived quantity (docs/reliability.md).
#include <cstdint>
#include <string>

#include "src/drum/scene.hpp"
#include "src/force_kernel.hpp"

namespace drumdem::drum {

// The disc masses rho pi r^2 delta and moments of inertia m r^2 / 2 of every species
// (src/pair_table.hpp disc_mass, docs/model.md "Bodies"): finite and within [1e-100, 1e100] kg
// (kg m^2): the kernel divides by them and multiplies them by k_n.
void check_species_masses(const Scene& s);

// Every pair law of the scene's table (disc-disc and disc-wall): k_n within [1e-100, 1e100]
// N/m^1.5, eta_n, the k_t factor finite, and the contact time t_c at time_step.tc_impact_speed_m_s
// finite and > 0 (docs/model.md "Normal force", "Tangential force"). With damping false the
// materials' A is not yet known (before the restitution is calibrated) and eta_n is not checked.
void check_pair_laws(const Scene& s, const KernelSetup& k, bool damping);

// How long a run is: an upper bound on its steps (settling for at most fill.settle_max_s, then the
// spin-up and output.rotations turns) and an estimate of its wall time.
struct RunLength {
  double simulated_s = 0;  // fill.settle_max_s + the time to turn output.rotations
  double steps = 0;        // simulated_s / dt
  double discs = 0;
  double estimated_wall_s = 0;  // steps x discs x kNsPerParticleStep
};
// Stated cost of one disc for one step: 18.7 ns, Verlet on one thread in established flow
// (docs/performance.md "The S-type scene"), rounded to 20 ns. Other integrators cost more (Gear-6
// about 4x, adaptive ones far more), so the estimate is a lower bound.
inline constexpr double kNsPerParticleStep = 20.0;
// A run estimated longer than this prints its estimate as it starts (drum_run.cpp).
inline constexpr double kLongRunWarningS = 3600.0;
RunLength run_length(const Scene& s, double dt_s);

// Refuses a step dt_s (t_c the smallest contact time) that is not finite and > 0, with which the
// drum wall moves more than the smallest disc radius in one step (a contact would be stepped over:
// the 1e12 rpm that ends a run in one step), or with which the run would need more than 1e15 steps
// or an estimated year (the dt of 6e-68 s that tc_impact_speed_m_s = 1e308 gives, a spin-up of
// 1e308 s). The message names the keys that set dt (time_step.dt_s, or fraction_of_tc and
// tc_impact_speed_m_s) and the run length.
void check_run_length(const Scene& s, double dt_s, double smallest_tc_s);

// "time_step.dt_s = 1e-06 s" or "time_step.fraction_of_tc = 0.02 of t_c = ... s at
// time_step.tc_impact_speed_m_s = 1 m/s": what set dt, for messages.
std::string time_step_source(const Scene& s, double smallest_tc_s);

}  // namespace drumdem::drum
