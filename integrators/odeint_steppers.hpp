#pragma once
// Boost.Odeint (Boost 1.74) behind the Integrator interface, through ONE adapter (KernelOde below):
//
//  odeint-rkn       symplectic_rkn_sb3a_mclachlan, fixed step (one step of dt per advance()).
//  odeint-adaptive  controlled runge_kutta_dopri5 (Dormand & Prince 1980, J. Comput. Appl. Math. 6,
//                   19), try_step in a loop to reach t + dt; every accepted internal step committed.
//
// API read from the Boost 1.74 headers (stepper/base/symplectic_rkn_stepper_base.hpp,
// stepper/controlled_runge_kutta.hpp) and the odeint "Symplectic System" / "System" concept pages.
//
// ---- odeint-rkn: the split and what it costs ----------------------------------------------------
// odeint's symplectic steppers integrate q' = f(p), p' = g(q) as a pair of functors
// (sys.first(p, dqdt), sys.second(q, dpdt)), with no time argument, by the composition
//   for l = 0..5:  q += a_l dt f(p);  p += b_l dt g(q)
// (McLachlan 1995, SIAM J. Sci. Comput. 16, 151, method "SB3A" [recalled]; a, b in the header,
// b_5 = 0). The drumdem split follows the flat layout [x y | vx vy spin zeta]:
//   q = [x | y]                       (coordinates: the first 2n entries)
//   p = [vx | vy | spin | zeta]       ("momenta": the remaining 3n + p entries)
//   f(p)  = [vx | vy]                 (exact: positions move with the velocities)
//   g(q)  = [ax | ay | alpha | slip]  = the kernel's RatesView, evaluated at the new q and the
//                                       LATEST p (the stepper works in place on the System's buffer),
//                                       at the stage time t + (a_0 + ... + a_l) dt tracked here.
// zeta sits with the momenta because its rate (the slip velocity) needs the velocities: putting it
// with q would need the kernel inside f, i.e. a second force evaluation per stage.
// Symplecticity and order: for an elastic, frictionless pair (P5) g depends on q only, the system is
// Hamiltonian and separable, and the scheme is the symplectic 4th-order SB3A method. The dashpot
// (eta_n sqrt(xi) vn), the tangential spring (-k_t zeta, zeta in p) and the slip (in p) make g
// depend on p: each kick is then an explicit Euler step of p' = g(q, p) at fixed q, the method is no
// longer symplectic, and its order in the p-dependent terms drops to ONE (the second-order condition
// sum_l b_l sum_{k<l} b_k = 1/2 fails: it equals (1 - sum b_l^2)/2 with sum b_l^2 = 0.425). Measured
// (tests/test_odeint.cpp, which has the full table): t_c order 2.4 on P5 (elastic; the xi^(3/2) onset,
// not the method, limits it; e_n to 1e-11), 1.0 on P1/P2 (damped), e_t error 3.5e-3 at t_c/400 (P7).
// The stage with b_5 = 0 has no effect on p; its kick functor writes zeros without calling the kernel,
// so a step costs 5 force evaluations (6 stages).
//
// ---- odeint-adaptive: mixed units -----------------------------------------------------------------
// odeint's default_error_checker applies one eps_abs to every component, whatever its unit. Here the
// error checker is LayoutErrorChecker: err = max_i |e_i| / (abs_tol + rel_tol (a_i |x_i| + dt |x_i'|)),
// the same formula as odeint's default (a_dxdt = 1), with a_i = 0 for positions and 1 otherwise:
//  - the relative part is unit-consistent per component (|x_i| and dt |x_i'| carry the unit of x_i);
//  - positions are judged against their displacement over the step, not against |x| (translation
//    invariant: a disc 0.1 m from the origin is not given 100x the tolerance of one at 1 mm), so
//    abs_tol [m] is THE position tolerance and sets the overlap accuracy;
//  - for velocities [m/s], spins [rad/s] and zeta [m] abs_tol is a floor in SI units that binds only
//    where a component, its rate and (in practice) its error all vanish (free flight is integrated
//    exactly; a touching pair has a large acceleration).
// A NaN error estimate (a trial stage that broke down) counts as a rejection (the step shrinks 5x).
// FSAL: dopri5's last stage is the derivative at the new state. commit() may rewrite the state (the
// Coulomb projection of zeta, cleared springs); the adapter compares the state before and after the
// commit and re-evaluates the derivative only when it changed. This relies on the System contract
// that evaluate() at a committed state differs from evaluate() at the same trial state only through
// the state commit() rewrites (the kernel gives an uncommitted contact the k_t its onset will fix).
//
// Both: buffers are allocated when a System is first seen, its epoch() changes (new pair list, new
// state length) or its layout differs; the odeint steppers are then rebuilt (their resizer sizes
// internal buffers once). The adaptive step proposal survives a rebuild.
// Statistics: steps = accepted steps (= commits), rejected_steps = failed try_step calls,
// force_evaluations = kernel evaluations made through the adapter.
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <boost/numeric/odeint/algebra/default_operations.hpp>
#include <boost/numeric/odeint/algebra/range_algebra.hpp>
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <boost/numeric/odeint/stepper/symplectic_rkn_sb3a_mclachlan.hpp>
#include <boost/range/iterator_range.hpp>

#include "integrators/integrator.hpp"

namespace drumdem::odeint_adapter {

using Buffer = std::vector<double>;
using Range = boost::iterator_range<double*>;  // a view of part of the System's buffer (range_algebra)

// The one adapter: System::evaluate in the shapes odeint calls, with the evaluations counted.
class KernelOde {
 public:
  void bind(const System& sys) {
    sys_ = &sys;
    layout_ = sys.state().layout();
  }
  const Layout& layout() const { return layout_; }
  std::uint64_t evaluations() const { return evaluations_; }

  // Second-order form: [ax | ay | alpha | slip] at the state buffer `state` and time t.
  void rates(const double* state, double t_s, double* out) {
    sys_->evaluate(ConstStateView{layout_, state}, t_s, RatesView{layout_, out});
    ++evaluations_;
  }
  // First-order form y' = F(y, t) on the whole flat state: [vx | vy | ax | ay | alpha | slip].
  void derivative(const Buffer& y, Buffer& dydt, double t_s) {
    const std::size_t n2 = 2 * layout_.discs;
    for (std::size_t k = 0; k < n2; ++k) dydt[k] = y[n2 + k];
    rates(y.data(), t_s, dydt.data() + n2);
  }
  // odeint's System concept, sys(x, dxdt, t); cheap to copy (odeint takes systems by value).
  struct FirstOrder {
    KernelOde* ode;
    void operator()(const Buffer& y, Buffer& dydt, double t_s) const { ode->derivative(y, dydt, t_s); }
  };
  FirstOrder first_order() { return {this}; }

 private:
  const System* sys_ = nullptr;
  Layout layout_;
  std::uint64_t evaluations_ = 0;
};

// odeint's error-checker interface (controlled_runge_kutta's ErrorChecker), with the position block
// [0, positions) measured against its displacement only (see the header comment).
class LayoutErrorChecker {
 public:
  using value_type = double;
  using algebra_type = boost::numeric::odeint::range_algebra;
  using operations_type = boost::numeric::odeint::default_operations;

  LayoutErrorChecker(double abs_tol = 1e-10, double rel_tol = 1e-6, std::size_t positions = 0)
      : abs_(abs_tol), rel_(rel_tol), positions_(positions) {}

  template <class State, class Deriv, class Err, class Time>
  value_type error(algebra_type& /*algebra*/, const State& x, const Deriv& dxdt, Err& err, Time dt) const {
    const double h = dt < 0 ? -dt : dt;
    // Two vectorised passes (positions, then the rest), no branch: a NaN error makes `nan` NaN.
    const double *xd = x.data(), *fd = dxdt.data(), *ed = err.data();
    const std::size_t size = err.size(), split = positions_ < size ? positions_ : size;
    double worst = 0, nan = 0;
#pragma omp simd reduction(max : worst) reduction(+ : nan)
    for (std::size_t i = 0; i < split; ++i) {
      const double e = abs_value(ed[i]) / (abs_ + rel_ * (h * abs_value(fd[i])));
      worst = e > worst ? e : worst;
      nan += 0.0 * e;
    }
#pragma omp simd reduction(max : worst) reduction(+ : nan)
    for (std::size_t i = split; i < size; ++i) {
      const double e = abs_value(ed[i]) / (abs_ + rel_ * (abs_value(xd[i]) + h * abs_value(fd[i])));
      worst = e > worst ? e : worst;
      nan += 0.0 * e;
    }
    if (nan != 0.0) return std::numeric_limits<double>::infinity();  // NaN: reject, retry at dt/5
    return worst;
  }

 private:
  static double abs_value(double v) { return v < 0 ? -v : v; }
  double abs_, rel_;
  std::size_t positions_;
};

}  // namespace drumdem::odeint_adapter

namespace drumdem {

// Fixed-step symplectic RKN (McLachlan SB3A, nominal order 4), split as documented above.
class OdeintRkn final : public Integrator {
 public:
  StepReport advance(System& system, double dt_s) override;
  IntegratorInfo info() const override;
  IntegratorStats stats() const override;

 private:
  using Stepper = boost::numeric::odeint::symplectic_rkn_sb3a_mclachlan<odeint_adapter::Buffer>;
  // The two functors odeint calls; they hold a pointer back to this integrator (odeint copies them).
  struct Drift {  // dq/dt = f(p) = [vx | vy]; also advances the stage clock by a_l dt
    OdeintRkn* self;
    void operator()(const odeint_adapter::Range& p, odeint_adapter::Buffer& dqdt) const;
  };
  struct Kick {  // dp/dt = g(q, latest p, stage time)
    OdeintRkn* self;
    void operator()(const odeint_adapter::Range& q, odeint_adapter::Buffer& dpdt) const;
  };
  void bind(System& system);

  odeint_adapter::KernelOde ode_;
  std::optional<Stepper> stepper_;  // rebuilt (emplace) per System / epoch: its buffers resize once
  const System* bound_ = nullptr;
  std::uint64_t epoch_ = 0;
  double* state_ = nullptr;  // the System's buffer during a step
  double t0_ = 0, dt_ = 0, stage_time_ = 0;
  std::size_t stage_ = 0;
  IntegratorStats stats_;
};

// Adaptive Dormand–Prince 5(4) with odeint's step-size controller and LayoutErrorChecker.
// options.fixed_step: exactly one (uncontrolled) dopri5 step of dt per advance().
class OdeintAdaptive final : public Integrator {
 public:
  explicit OdeintAdaptive(const IntegratorOptions& options) : options_(options) {}
  StepReport advance(System& system, double dt_s) override;
  IntegratorInfo info() const override;
  IntegratorStats stats() const override;

 private:
  using Stepper = boost::numeric::odeint::runge_kutta_dopri5<odeint_adapter::Buffer>;
  using Controlled = boost::numeric::odeint::controlled_runge_kutta<Stepper, odeint_adapter::LayoutErrorChecker>;
  void bind(System& system);
  // After an accepted step to t_s held in x_new_: copy into the System, commit, refresh the derivative.
  void accept(System& system, double t_s);

  IntegratorOptions options_;
  odeint_adapter::KernelOde ode_;
  std::optional<Controlled> controlled_;  // rebuilt per System / epoch, like the buffers
  odeint_adapter::Buffer dxdt_, x_new_, dxdt_new_;
  const System* bound_ = nullptr;
  std::uint64_t epoch_ = 0;
  double h_ = 0;  // the controller's proposal for the next internal step (0: none yet)
  IntegratorStats stats_;
};

}  // namespace drumdem
