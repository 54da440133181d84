#pragma once
// The study's observables of one moment (DESIGN.md "Observables", docs/model.md §9):
// per species h_p = mean distance of the disc centres from the drum wall, omega_p = mean spin,
// the mean orbital angular velocity about the drum centre and the kinetic energy; the
// segregation index chi = 2 (h_b - h_s)/(h_b + h_s) with species[0] as b and species[1] as s;
// and health figures: the largest overlap, the torque the discs exert on the wall, the number of
// discs in free flight (touching nothing); and the number of discs moving with the drum (below).
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "src/system.hpp"

namespace drumdem::drum {

struct SpeciesObservables {
  std::size_t count = 0;
  double h_m = 0, spin_rad_s = 0, orbital_rad_s = 0, kinetic_J = 0;
};

// The drum's energy budget at a sample (docs/model.md "Energy and momentum budgets"): the
// mechanical energy (gravity's from the drum centre) and the ledger's sums since the run began.
// budget_J() stays constant but for the integrator's error; its change over a stretch of run, the
// residual, is compared with the wall's work over that stretch, the energy that drives the drum.
struct EnergySample {
  double kinetic_J = 0, gravitational_J = 0, elastic_J = 0;  // elastic: normal and tangential springs
  double damping_J = 0, friction_J = 0, wall_work_J = 0;
  double budget_J() const { return kinetic_J + gravitational_J + elastic_J + damping_J + friction_J - wall_work_J; }
};
EnergySample energy_sample(const System& sys);

struct Observables {
  double t_s = 0, rotations = 0;
  std::vector<SpeciesObservables> species;
  double chi = 0;
  double max_overlap_fraction = 0;
  double wall_torque_N_m = 0;  // about the drum axis, counter-clockwise positive, on the wall
  std::size_t free_flight = 0, contacts = 0;
  // discs moving with the drum (moves_with_drum); empty: not recorded (a sample of a checkpoint
  // older than format 6)
  std::optional<std::size_t> with_drum;
  EnergySample energy;
  // since the first sample (the start of the drum's turning): the budget's change and the wall's
  // work (SampleRecorder::write; NaN for a sample of a checkpoint older than format 5)
  double energy_residual_J = 0, wall_work_since_start_J = 0;
};

// A disc moves with the drum when its velocity differs from the wall's rigid rotation at its
// place, Omega_wall(t) x (r - c), by less than this fraction of the wall speed |Omega_wall(t)| R
// (Omega_wall(t): the wall's current angular velocity, so the spin-up is judged against the wall as
// it turns then). Chosen from the distribution of that difference in a flowing ring at 150 rpm
// and a rigid ring at 300 rpm (docs/scenes.md "Discs moving with the drum").
inline constexpr double with_drum_speed_fraction = 0.005;
// Whether a disc at (x, y) with velocity (vx, vy) moves with `wall` at time t_s; never for a wall
// at rest.
bool moves_with_drum(const DrumWall& wall, double t_s, double x_m, double y_m, double vx_m_s, double vy_m_s);

Observables observe(const System& sys, double rotations);
double segregation_index(double h_b_m, double h_s_m);

// CSV: one row a sample, a header with units; columns located by name by the plot.
void write_csv_header(std::ostream& os, const std::vector<std::string>& species_names);
void write_csv_row(std::ostream& os, const Observables& o);

}  // namespace drumdem::drum
