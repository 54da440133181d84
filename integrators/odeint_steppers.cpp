// Boost.Odeint steppers behind the Integrator interface; the design is in odeint_steppers.hpp.
#include "integrators/odeint_steppers.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "integrators/factories.hpp"
#include "src/error.hpp"

namespace drumdem {

namespace odeint = boost::numeric::odeint;
using odeint_adapter::Buffer;
using odeint_adapter::Range;

std::unique_ptr<Integrator> make_odeint_rkn() { return std::make_unique<OdeintRkn>(); }
std::unique_ptr<Integrator> make_odeint_adaptive(const IntegratorOptions& options) {
  if (!(options.rel_tol > 0)) reject("rel_tol", options.rel_tol, "must be > 0");
  if (!(options.abs_tol > 0)) reject("abs_tol", options.abs_tol, "must be > 0");
  return std::make_unique<OdeintAdaptive>(options);
}

// ---------------------------------------------------------------------------------------------
// odeint-rkn

IntegratorInfo OdeintRkn::info() const {
  return {"odeint-rkn", 4, false,
          "Boost.Odeint symplectic_rkn_sb3a_mclachlan, q = positions, p = velocities, spin, zeta; "
          "symplectic only without dissipation and friction"};
}

IntegratorStats OdeintRkn::stats() const {
  IntegratorStats s = stats_;
  s.force_evaluations = ode_.evaluations();
  return s;
}

void OdeintRkn::bind(System& sys) {
  ode_.bind(sys);
  stepper_.emplace();  // fresh internal buffers, sized at the next do_step
  bound_ = &sys;
  epoch_ = sys.epoch();
}

void OdeintRkn::Drift::operator()(const Range& p, Buffer& dqdt) const {
  OdeintRkn& s = *self;
  s.stage_time_ += s.stepper_->coef_a()[s.stage_] * s.dt_;  // q moves by a_l dt before kick l
  const std::size_t n2 = dqdt.size();                       // [vx | vy] = the first 2n entries of p
  std::copy(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(n2), dqdt.begin());
}

void OdeintRkn::Kick::operator()(const Range& q, Buffer& dpdt) const {
  OdeintRkn& s = *self;
  assert(q.begin() == s.state_);  // in place: q and p are views of the System's buffer
  (void)q;
  if (s.stepper_->coef_b()[s.stage_] == 0.0) {
    std::fill(dpdt.begin(), dpdt.end(), 0.0);  // the kick is multiplied by b_l = 0: skip the kernel
  } else {
    s.ode_.rates(s.state_, s.stage_time_, dpdt.data());  // at the new q and the latest p
  }
  ++s.stage_;
}

StepReport OdeintRkn::advance(System& sys, double dt) {
  if (bound_ != &sys || epoch_ != sys.epoch() || !(ode_.layout() == sys.state().layout())) bind(sys);
  const Layout l = sys.state().layout();
  state_ = sys.state().buffer().data();
  Range q(state_, state_ + 2 * l.discs), p(state_ + 2 * l.discs, state_ + l.size());
  t0_ = sys.time();
  dt_ = dt;
  stage_time_ = t0_;
  stage_ = 0;
  stepper_->do_step(std::make_pair(Drift{this}, Kick{this}), q, p, t0_, dt);
  const double t1 = t0_ + dt;
  sys.commit(t1);
  ++stats_.steps;
  return {t1, 1};
}

// ---------------------------------------------------------------------------------------------
// odeint-adaptive

IntegratorInfo OdeintAdaptive::info() const {
  return {"odeint-adaptive", 5, !options_.fixed_step,
          options_.fixed_step
              ? "Boost.Odeint runge_kutta_dopri5, one fixed step per advance"
              : "Boost.Odeint controlled runge_kutta_dopri5 (rel_tol, abs_tol; positions judged against "
                "their displacement), every accepted internal step committed"};
}

IntegratorStats OdeintAdaptive::stats() const {
  IntegratorStats s = stats_;
  s.force_evaluations = ode_.evaluations();
  return s;
}

void OdeintAdaptive::bind(System& sys) {
  ode_.bind(sys);
  const std::size_t size = sys.state().layout().size();
  dxdt_.assign(size, 0.0);
  x_new_.assign(size, 0.0);
  dxdt_new_.assign(size, 0.0);
  controlled_.emplace(
      odeint_adapter::LayoutErrorChecker(options_.abs_tol, options_.rel_tol, 2 * sys.state().layout().discs));
  ode_.derivative(sys.state().buffer(), dxdt_, sys.time());
  bound_ = &sys;
  epoch_ = sys.epoch();
}

void OdeintAdaptive::accept(System& sys, double t_s) {
  Buffer& y = sys.state().buffer();
  std::copy(x_new_.begin(), x_new_.end(), y.begin());
  sys.commit(t_s);
  ++stats_.steps;
  if (std::equal(y.begin(), y.end(), x_new_.begin())) {
    std::swap(dxdt_, dxdt_new_);  // FSAL: the last stage is the derivative at the committed state
  } else {
    ode_.derivative(y, dxdt_, t_s);  // the commit rewrote the state (projection of zeta)
  }
}

StepReport OdeintAdaptive::advance(System& sys, double dt) {
  if (bound_ != &sys || epoch_ != sys.epoch() || !(ode_.layout() == sys.state().layout())) bind(sys);
  const auto system = ode_.first_order();
  const double t_end = sys.time() + dt;
  if (options_.fixed_step) {
    controlled_->stepper().do_step(system, sys.state().buffer(), dxdt_, sys.time(), x_new_, dxdt_new_, dt);
    accept(sys, t_end);
    return {t_end, 1};
  }
  if (!(h_ > 0)) h_ = dt;  // first call: try the output interval; the controller shrinks it
  double t = sys.time();
  std::uint64_t accepted = 0;
  while (t < t_end) {
    const double remaining = t_end - t;
    // Land exactly on t_end; split a remainder slightly above h_ into two even steps, not h_ + sliver.
    const bool last = h_ >= remaining;
    double h = last ? remaining : (h_ < remaining && remaining < 2 * h_ ? 0.5 * remaining : h_);
    double t_try = t;
    const odeint::controlled_step_result r =
        controlled_->try_step(system, sys.state().buffer(), dxdt_, t_try, x_new_, dxdt_new_, h);
    if (r == odeint::fail) {
      ++stats_.rejected_steps;
      h_ = h;  // the controller's reduced step
      if (!(h_ > 16 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t), dt))) {
        std::ostringstream os;
        os << "t = " << t << " s: odeint-adaptive step size underflow (h = " << h_
           << " s) at rel_tol = " << options_.rel_tol << ", abs_tol = " << options_.abs_tol;
        throw InstabilityError(os.str());
      }
      continue;
    }
    t = last ? t_end : t_try;
    // A step cut short to land on t_end says nothing about the step the solution allows.
    h_ = last ? std::max(h_, h) : h;
    accept(sys, t);
    ++accepted;
  }
  return {t_end, accepted};
}

}  // namespace drumdem
