#pragma once
// Ladders of runs for one integrator on one collision case: a dt ladder for fixed-step
// integrators, a tolerance ladder for adaptive ones. Each point records the errors against the
// built-in reference, the CPU time and the force evaluations, so the same data gives the
// measured order (drumdem collide --convergence) and the work–precision table (drumdem workprecision).
#include <map>
#include <string>
#include <vector>

#include "verification/collision_case.hpp"
#include "verification/convergence.hpp"

namespace drumdem::verification {

struct LadderPoint {
  double control = 0;  // steps per t_c (fixed-step) or rel_tol (adaptive)
  double dt_s = 0;     // step (fixed) or output interval (adaptive)
  double cpu_s = 0;    // process CPU time of the run
  std::uint64_t force_evaluations = 0, steps = 0, rejected_steps = 0;
  std::map<std::string, double> errors;  // e_n (absolute), t_c, xi_max (relative), energy (|residual|/KE0)
};

struct ConvergenceResult {
  std::string integrator, case_id;
  bool adaptive = false;
  std::vector<LadderPoint> points;
  std::map<std::string, OrderFit> orders;  // slope of log(error) vs log(dt) (or vs log(rel_tol))
};

struct LadderSpec {
  std::vector<double> steps_per_tc = {25, 50, 100, 200, 400, 800, 1600};
  std::vector<double> rel_tols = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9};
  double adaptive_output_steps_per_tc = 200;  // sampling interval of adaptive runs for event location
};

ConvergenceResult run_ladder(const CollisionCase& c, const std::string& integrator, const LadderSpec& spec = {});

}  // namespace drumdem::verification
