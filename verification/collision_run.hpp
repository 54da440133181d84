#pragma once
// A binary collision run as a real two-body simulation through the force kernel and an
// integrator, its events located inside steps, and its reference values (DESIGN.md "Verification").
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "integrators/integrator.hpp"
#include "src/force_kernel.hpp"
#include "verification/collision_case.hpp"
#include "verification/reference_solver.hpp"

namespace drumdem::verification {

struct CollisionOptions {
  std::string integrator = "verlet";
  double steps_per_tc = 200;      // dt = t_c / steps_per_tc, t_c the case's elastic Hertz duration
  std::optional<double> dt_s;     // overrides steps_per_tc
  IntegratorOptions integrator_options;  // tolerances of adaptive integrators
};

struct EnergyBudget {
  double initial_kinetic_J = 0, final_kinetic_J = 0, final_elastic_J = 0;
  double damping_J = 0, friction_J = 0;
  double residual_J = 0;          // (final kinetic + elastic + dissipated) - initial
  double residual_relative = 0;   // residual / initial kinetic
};

struct CollisionOutcome {
  std::string id;
  bool tangential = false;                   // oblique or spinning: v_t, omega, v_s, e_t reported
  std::map<std::string, double> measured;    // schema output names
  std::map<std::string, double> reference;   // built-in reference solution (+ closed forms, series)
  std::map<std::string, double> published;   // the case file's outputs
  EnergyBudget energy;
  std::optional<double> linear_momentum_error, angular_momentum_error;  // relative; disc–disc only
  double dt_s = 0;
  std::uint64_t steps = 0;
  IntegratorInfo integrator;
  IntegratorStats stats;
};

// The kernel set-up of a case: materials, species and the partner wall; no gravity.
KernelSetup collision_setup(const CollisionCase& c);
// Elastic Hertz duration of the case (PHYSICS.md §2), the time scale of its default step.
double elastic_duration(const CollisionCase& c);
// A such that the case's pair rebounds with restitution e at impact speed v (reference solution).
double dissipation_for_restitution(const CollisionCase& c, double e, double v_m_s);
ReferenceInputs reference_inputs(const CollisionCase& c);

// Throws InputError for dt <= 0 or steps_per_tc <= 0, InstabilityError if the run breaks down.
CollisionOutcome run_collision(const CollisionCase& c, const CollisionOptions& options);

}  // namespace drumdem::verification
