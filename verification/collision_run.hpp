#pragma once
// A binary collision run as a real two-body simulation through the force kernel and an
// integrator, its events located inside steps, and its reference values (DESIGN.md "Verification").
//
// Geometry (README "Case files"): at first touch partner j sits at the origin at rest (spin
// omega0_j), disc i at (0, r_i + r_j) (flat wall: (0, r_i) above the wall y = 0; concave wall:
// (0, -(R_drum - r_i)) from the drum centre at the origin), moving with (v sin a, -v cos a) and
// spin omega0; the drum wall turns at drum_omega_rad_s. The run starts flight_steps steps of free
// flight before that touch (exactly back-propagated), so the touch is at t = 0 whatever dt is.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "integrators/integrator.hpp"
#include "src/force_kernel.hpp"
#include "verification/collision_case.hpp"
#include "verification/reference_2d.hpp"
#include "verification/reference_solver.hpp"

namespace drumdem::verification {

struct CollisionOptions {
  std::string integrator = "verlet";
  double steps_per_tc = 200;             // dt = t_c / steps_per_tc, t_c the case's elastic Hertz duration
  std::optional<double> dt_s;            // overrides steps_per_tc
  IntegratorOptions integrator_options;  // tolerances of adaptive integrators
  // Free flight before the touch, in steps (>= 0). The default puts the onset inside a step, as
  // in a drum; 0 starts at the touch.
  double flight_steps = 2.5;
};

struct EnergyBudget {
  double initial_kinetic_J = 0, final_kinetic_J = 0, final_elastic_J = 0;
  double damping_J = 0, friction_J = 0, wall_work_J = 0;
  double residual_J = 0;         // (final kinetic + elastic + dissipated - wall work) - initial
  double residual_relative = 0;  // residual / initial kinetic
};

// The outputs a reference solution gives a case, in the order the case files list them (the
// "outputs" that --write-reference writes, and the rows of the collision table).
inline constexpr const char* kReferenceOutputs[] = {"t_c",
                                                    "xi_max",
                                                    "t_xi_max",
                                                    "e_n",
                                                    "xi_end",
                                                    "e_t",
                                                    "v_i_final_x",
                                                    "v_i_final_y",
                                                    "omega_i_final",
                                                    "v_j_final_x",
                                                    "v_j_final_y",
                                                    "omega_j_final",
                                                    "line_of_centres_turn_rad",
                                                    "wall_work_J"};

// Output names (measured and reference): t_c, xi_max, t_xi_max, xi_end, e_n (normal relative speed
// along the line of centres at the end over that at the start), e_t (minus the slip along
// t = z x n at the end over that at the start), v_s0 and v_s_final (slip along -t, the +x of the
// fixed-normal schema of tests/data/public_cases.json), v_i_final_x, v_i_final_y, omega_i_final,
// v_j_final_x, v_j_final_y, omega_j_final (disc partner), line_of_centres_turn_rad, wall_work_J
// (concave wall), and the fixed-normal schema's v_t_final (= v_i_final_x) and omega_final.
struct CollisionOutcome {
  std::string id;
  bool tangential = false;                                  // oblique or spinning: v_t, omega, v_s, e_t reported
  TangentialLaw tangential_law = TangentialLaw::truncated;  // the case's, run by the kernel and the references
  WallGeometry wall_geometry = WallGeometry::concave;       // of a concave_wall case
  std::map<std::string, double> measured;                   // the simulation
  std::map<std::string, double> reference;                  // the 2-D reference solution (+ closed forms, series)
  std::map<std::string, double> fixed_normal;               // the 1-D (fixed-normal) reference of the same case
  std::map<std::string, double> published;                  // the case file's outputs
  EnergyBudget energy;
  double reference_energy_residual = 0;  // the 2-D reference's own budget (relative), a self-check
  std::optional<double> linear_momentum_error, angular_momentum_error;  // relative; disc–disc only
  double dt_s = 0;
  std::uint64_t steps = 0;
  IntegratorInfo integrator;
  IntegratorStats stats;
};

// The kernel set-up of a case: materials, species and the partner wall; no gravity.
KernelSetup collision_setup(const CollisionCase& c);
// Elastic Hertz duration of the case (docs/verification.md), the time scale of its default step.
double elastic_duration(const CollisionCase& c);
// A such that the case's pair rebounds with restitution e at impact speed v (reference solution).
double dissipation_for_restitution(const CollisionCase& c, double e, double v_m_s);
// The 1-D (fixed-normal) and 2-D reference problems of a case.
ReferenceInputs reference_inputs(const CollisionCase& c);
Reference2dInputs reference_2d_inputs(const CollisionCase& c);

// The simulation alone (measured, energy, momentum; no reference values).
// Throws InputError for dt <= 0, steps_per_tc <= 0 or flight_steps < 0, InstabilityError if the
// run breaks down.
CollisionOutcome simulate_collision(const CollisionCase& c, const CollisionOptions& options);
// Fills reference, fixed_normal and reference_energy_residual of an outcome of case c.
void attach_reference(const CollisionCase& c, CollisionOutcome& outcome);
// simulate_collision + attach_reference.
CollisionOutcome run_collision(const CollisionCase& c, const CollisionOptions& options);

}  // namespace drumdem::verification
