// The phased integration of a reference contact (verification/phased_contact.hpp).
#include "verification/phased_contact.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace drumdem::verification::phased {
namespace {
// The structural events, below the problem's ids (>= 0).
constexpr int kToTau = -1;       // u phase -> tau phase at x' = 1/2
constexpr int kMaxOverlap = -2;  // x' = 0
constexpr int kToU = -3;         // tau phase -> u phase where x is back at the switch value
constexpr double kPSwitch = 0.5;
}  // namespace

Solver::Solver(std::size_t dim, double rel_tol)
    : dim_(dim),
      step_(gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, dim)),
      control_(gsl_odeiv2_control_y_new(rel_tol, rel_tol)),
      evolve_(gsl_odeiv2_evolve_alloc(dim)),
      root_(gsl_root_fsolver_alloc(gsl_root_fsolver_brent)) {
  if (dim < 2 || dim > kMaxDim) throw std::invalid_argument("phased::Solver: dimension out of range");
  if (!step_ || !control_ || !evolve_ || !root_) throw std::bad_alloc();
  sys_ = {rhs, nullptr, dim_, this};
}

Point Solver::unpack(double t, const double* y) const {
  Point st;
  for (std::size_t k = 0; k < dim_; ++k) st.y[k] = y[k];
  if (var_ == Variable::tau) {
    st.tau = t;
    st.x = y[0];
    st.sqrt_x = std::sqrt(std::max(y[0], 0.0));
  } else {
    st.tau = y[0];
    st.x = t * t;
    st.sqrt_x = t;
  }
  return st;
}

int Solver::rhs(double t, const double y[], double dydt[], void* self) {
  const auto& s = *static_cast<const Solver*>(self);
  const Point st = s.unpack(t, y);
  Vec r{};
  s.tau_rates(st, r.data());
  if (s.var_ == Variable::tau) {
    dydt[0] = st.y[1];  // dx/dtau = p
    for (std::size_t k = 1; k < s.dim_; ++k) dydt[k] = r[k];
    return GSL_SUCCESS;
  }
  // u = sqrt(x): dtau/du = 2u/x'; x' stays away from 0 in the u phases.
  if (st.y[1] == 0.0) return GSL_EBADFUNC;
  const double dtau_du = 2.0 * t / st.y[1];
  dydt[0] = dtau_du;
  for (std::size_t k = 1; k < s.dim_; ++k) dydt[k] = dtau_du * r[k];
  return GSL_SUCCESS;
}

Point Solver::single_step(double t0, const Vec& y0, double h, double theta) const {
  Vec y = y0, yerr{};
  const double dt = theta * h;
  if (dt != 0.0) {
    gsl_odeiv2_step_reset(step_.get());
    const auto& sys = sys_;
    if (gsl_odeiv2_step_apply(step_.get(), t0, dt, y.data(), yerr.data(), nullptr, nullptr, &sys) != GSL_SUCCESS)
      throw std::runtime_error("reference solver: rk8pd step failed");
  }
  return unpack(t0 + dt, y.data());
}

void Solver::enter_phase(Variable var, const Point& st, double h_start) {
  var_ = var;
  t_ = (var == Variable::tau) ? st.tau : st.sqrt_x;
  y_ = st.y;
  y_[0] = (var == Variable::tau) ? st.x : st.tau;
  h_ = h_start;
  gsl_odeiv2_step_reset(step_.get());
  gsl_odeiv2_evolve_reset(evolve_.get());
}

std::optional<double> Solver::value(int event, const Point& st) const {
  switch (event) {
    case kToTau:
      return st.y[1] - kPSwitch;
    case kMaxOverlap:
      return st.y[1];
    case kToU:
      return st.x - x_switch_;
    default:
      return event_value(event, st);
  }
}

bool Solver::apply(int event, Point st) {
  switch (event) {
    case kToTau:
      x_switch_ = st.x;
      enter_phase(Variable::tau, st, 1e-3);
      return false;
    case kMaxOverlap:
      max_found_ = true;
      tau_max_ = st.tau;
      x_max_ = st.x;
      enter_phase(Variable::tau, st, h_);
      return false;
    case kToU:
      enter_phase(Variable::u_backward, st, -1e-3);
      return false;
    default:
      if (apply_event(event, st)) {
        end_ = st;
        return true;
      }
      fresh_ = true;
      enter_phase(var_, st, h_);
      return false;
  }
}

Point Solver::run(const Point& start) {
  enter_phase(Variable::u_forward, start, 1e-4);
  constexpr long kMaxSteps = 2'000'000;
  constexpr int kMaxEvents = 10'000;
  int n_events = 0;
  std::vector<int> events;
  for (long n = 0; n < kMaxSteps; ++n) {
    const double t0 = t_;
    const Vec y0 = y_;
    const Point s0 = unpack(t0, y0.data());
    // Far bound: the u phases end at u = 0 (backward) or by the x' = 1/2 event (forward).
    const double t_bound = (var_ == Variable::u_backward) ? 0.0 : t0 + 1e3;
    const int status =
        gsl_odeiv2_evolve_apply(evolve_.get(), control_.get(), step_.get(), &sys_, &t_, t_bound, &h_, y_.data());
    if (status != GSL_SUCCESS)
      throw std::runtime_error("reference solver: gsl_odeiv2_evolve_apply failed, status " + std::to_string(status));
    const double h_taken = t_ - t0;
    const Point s1 = unpack(t_, y_.data());

    events.clear();
    if (var_ == Variable::u_forward) events.push_back(kToTau);
    if (var_ == Variable::tau) events.push_back(max_found_ ? kToU : kMaxOverlap);
    active_events(events);
    std::optional<int> first;
    double first_theta = 2.0;
    for (const int ev : events) {
      auto g0 = value(ev, s0);
      const auto g1 = value(ev, s1);
      // A mode just entered starts its leaving event at 0; rounding may make it -1e-17, which
      // would hide the event for good (seen at eps 1e-13 on case Q1 of public_cases_2d.json).
      if (g0 && fresh_ && ev >= 0 && starts_at_zero(ev)) g0 = std::max(*g0, 0.0);
      if (!g0 || !g1 || !(*g0 >= 0.0 && *g1 < 0.0)) continue;
      const auto g = [&](double theta) { return value(ev, single_step(t0, y0, h_taken, theta)).value_or(0.0); };
      const double theta = gsl::locate_event(root_.get(), g, *g0);
      // The earliest event; of two at the same point (within rounding) the one listed first, so
      // that F_n = 0 wins over the cap it takes to 0 with it.
      if (theta < first_theta - 1e-12) {
        first_theta = theta;
        first = ev;
      }
    }
    fresh_ = false;
    if (first) {
      if (++n_events > kMaxEvents)
        throw std::runtime_error("reference solver: too many events (stick/slip chattering?)");
      if (apply(*first, single_step(t0, y0, h_taken, first_theta))) return end_;
      continue;
    }
    if (var_ == Variable::u_backward && t_ == 0.0) {  // the overlap is back to 0
      end_ = s1;
      return end_;
    }
  }
  throw std::runtime_error("reference solver: step limit reached (contact does not end?)");
}

}  // namespace drumdem::verification::phased
