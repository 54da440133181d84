#include "verification/convergence_study.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>

#include "integrators/integrator.hpp"
#include "verification/collision_report.hpp"
#include "verification/collision_run.hpp"

namespace drumdem::verification {

namespace {
// One collision takes 10 us .. 2 ms of CPU, close to the resolution and the noise of std::clock(),
// so a timed call is repeated until kMinCpuS have accumulated and the mean per call is used.
constexpr double kMinCpuS = 0.02;
constexpr int kMaxRepeats = 2000;

template <class F>
double mean_cpu_s(F&& f) {
  const std::clock_t t0 = std::clock();
  double elapsed = 0;
  int n = 0;
  do {
    f();
    ++n;
    elapsed = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
  } while (elapsed < kMinCpuS && n < kMaxRepeats);
  return elapsed / n;
}
}  // namespace

ConvergenceResult run_ladder(const CollisionCase& c, const std::string& integrator, const LadderSpec& spec) {
  ConvergenceResult out;
  out.integrator = integrator;
  out.case_id = c.id;
  out.adaptive = make_integrator(integrator)->info().adaptive;
  const std::vector<double>& controls = out.adaptive ? spec.rel_tols : spec.steps_per_tc;
  // The reference values are the same for every point: solved once, outside the timed runs.
  CollisionOutcome with_reference;
  attach_reference(c, with_reference);
  for (double control : controls) {
    CollisionOptions opt;
    opt.integrator = integrator;
    if (out.adaptive) {
      opt.steps_per_tc = spec.adaptive_output_steps_per_tc;
      opt.integrator_options.rel_tol = control;
      opt.integrator_options.abs_tol = control * 1e-3;
    } else {
      opt.steps_per_tc = control;
    }
    CollisionOutcome o;
    LadderPoint p;
    p.cpu_s = mean_cpu_s([&] { o = simulate_collision(c, opt); });  // the simulated collision's cost alone
    o.reference = with_reference.reference;
    p.control = control;
    p.dt_s = o.dt_s;
    p.force_evaluations = o.stats.force_evaluations;
    p.steps = o.stats.steps;
    p.rejected_steps = o.stats.rejected_steps;
    p.errors["e_n"] = std::abs(o.measured.at("e_n") - o.reference.at("e_n"));
    for (const char* k : {"t_c", "xi_max"}) p.errors[k] = relative_error(o.measured.at(k), o.reference.at(k));
    p.errors["energy"] = std::abs(o.energy.residual_relative);
    if (o.tangential) p.errors["e_t"] = std::abs(o.measured.at("e_t") - o.reference.at("e_t"));
    out.points.push_back(p);
  }
  for (const auto& [name, unused] : out.points.front().errors) {
    std::vector<double> x, e;
    for (const LadderPoint& p : out.points) {
      x.push_back(out.adaptive ? p.control : p.dt_s);
      e.push_back(p.errors.at(name));
    }
    try {
      out.orders[name] = fit_order(x, e);
    } catch (const std::invalid_argument&) {
      // every error at round-off: no order to fit (e.g. the energy of an elastic case)
    }
  }
  return out;
}

}  // namespace drumdem::verification
