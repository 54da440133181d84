// The 2-D reference collision (verification/reference_2d.hpp; docs/verification.md "The 2-D
// reference").
//
// Relative motion in polar form. n points from the partner to disc i, t = z x n (the kernel's
// convention, docs/model.md "Tangential force"); the distance of the centres is
//   disc:          rho = r_i + r_j - xi   (sigma = +1, the partner is convex)
//   concave wall:  rho = R - r_i + xi     (sigma = -1, rho from the drum centre)
//   flat wall:     no turning             (sigma =  0)
// With the scales of reference_solver.cpp (L = (m_eff v^2/k_n)^(2/5), T = L/v, F0 = m_eff v^2/L,
// v the normal impact speed), x = xi/L, p = x' = V_n/v, q = (v_i - v_j).t / v, the normal angle
// theta, w_k = r_k omega_k / v, z = zeta/L, and the curvature c = sigma / (rho/L):
//     x'     = p
//     p'     = -f_n - c q^2                      (centripetal term of the turning line of centres)
//     q'     = f_t + c p q                       (Coriolis term; conserves m_eff rho v_t without F_t)
//     theta' = c q
//     w_i'   = -g_i f_t,  w_j' = -g_j f_t        (g_k = m_eff r_k^2 / I_k; torque -r_k F_t)
//     s      = q - w_i - w_j + W                 (slip along t; W = R Omega / v of the drum wall)
//     z'     = s  while the spring is loaded     (zeta is a scalar along t: it turns with n)
// f_n = x^(1/2) (x + b p) (Kuwabara & Kono 1987; docs/model.md "Normal force"). Tangential law
// (Cundall & Strack 1979; docs/model.md "Tangential force"): f_t = -kappa z in stick; the truncated
// law holds |f_t| = mu f_n while sliding (z = s_dir mu f_n / kappa, stick again when the spring would
// unload faster than the cap); the untruncated law (the study's literal reading) keeps z' = s
// throughout and caps the force only, f_t = -sign(z) min(kappa |z|, mu max(f_n, 0)).
// kappa = k_t T^2 / m_eff.
//
// Energy (units m_eff v^2): kinetic (p^2 + q^2)/2 + sum w_k^2/(2 g_k), normal elastic (2/5) x^(5/2),
// tangential elastic f_t^2/(2 kappa); the dashpot dissipates (f_n - x^(3/2)) p, friction in slip
// -f_t s - d/dtau(f_t^2/(2 kappa)), the wall does work -f_t W. The three are integrated as extra
// components, and the closed budget is a self-check of the equations and of the event handling.
//
// Phases and events as in reference_solver.cpp: u = sqrt(x) as independent variable near x = 0
// (removes the t^(1/2) non-analyticity of the dashpot and hits the end x = 0 exactly), tau around
// maximum compression; events located by Brent's method on single rk8pd steps.
#include "verification/reference_2d.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "verification/gsl_support.hpp"

namespace drumdem::verification {
namespace {

[[noreturn]] void invalid(const char* field, const char* rule, double value) {
  std::ostringstream msg;
  msg.precision(17);
  msg << "solve_reference_collision_2d: " << field << " must be " << rule << " (got " << value << ")";
  throw std::invalid_argument(msg.str());
}
void positive(const char* field, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) invalid(field, "finite and > 0", v);
}
void non_negative(const char* field, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) invalid(field, "finite and >= 0", v);
}
void finite(const char* field, double v) {
  if (!std::isfinite(v)) invalid(field, "finite", v);
}

// Tangential modes. stick: the spring holds; slip: truncated law at the cap (z algebraic);
// capped: untruncated law at the cap (z keeps integrating the slip); free: no tangential force.
enum class Mode { stick, slip, capped, free };
enum class Variable { u_forward, tau, u_backward };

struct Problem {
  double b = 0;
  EndCriterion end = EndCriterion::overlap;
  TangentialLaw law = TangentialLaw::truncated;
  bool tangential = false;
  double kappa = 0, mu = 0, q_cap = 0;  // q_cap = mu / kappa: |z| <= q_cap f_n
  double g_i = 0, g_j = 0;
  double sigma = 0, rho0 = 0;           // sign of the curvature, rho/L at touch
  double wall = 0;                      // W
  double rel_tol = 1e-13;
  double curvature(double x) const { return sigma == 0.0 ? 0.0 : sigma / (rho0 - sigma * x); }
};

// Vector layout: {first, p, q, theta, w_i, w_j, z, D_n, D_t, W_w}; first = tau (u phases) or x (tau).
constexpr std::size_t kDim = 10;
using Vec = std::array<double, kDim>;
enum Index : std::size_t { kFirst, kP, kQ, kTheta, kWi, kWj, kZ, kDn, kDt, kWw };

struct State {
  double tau = 0, x = 0, sqrt_x = 0;  // sqrt_x is exactly u in the u phases
  Vec y{};                            // components 1.. as stored
};

State unpack(Variable var, double t, const double* y) {
  State st;
  for (std::size_t k = 0; k < kDim; ++k) st.y[k] = y[k];
  if (var == Variable::tau) {
    st.tau = t;
    st.x = y[kFirst];
    st.sqrt_x = std::sqrt(std::max(y[kFirst], 0.0));
  } else {
    st.tau = y[kFirst];
    st.x = t * t;
    st.sqrt_x = t;
  }
  return st;
}

Vec pack(Variable var, const State& st) {
  Vec y = st.y;
  y[kFirst] = (var == Variable::tau) ? st.x : st.tau;
  return y;
}

struct Params {
  const Problem* pb = nullptr;
  Mode mode = Mode::free;
  double s_dir = 0;  // sign of the spring while at the cap
  Variable var = Variable::u_forward;
};

double normal_force(const State& st, double b) { return st.sqrt_x * (st.x + b * st.y[kP]); }
double slip(const State& st, const Problem& pb) { return st.y[kQ] - st.y[kWi] - st.y[kWj] + pb.wall; }

// p' = x'' = -f_n - c q^2
double normal_acceleration(const State& st, const Problem& pb) {
  const double q = st.y[kQ];
  return -normal_force(st, pb.b) - pb.curvature(st.x) * q * q;
}

// d f_n / d tau = (3/2) x^(1/2) p + b (p^2 / (2 x^(1/2)) + x^(1/2) p'); singular at x = 0 for b > 0.
double normal_force_rate(const State& st, const Problem& pb) {
  const double p = st.y[kP];
  double rate = 1.5 * st.sqrt_x * p;
  if (pb.b > 0.0) rate += pb.b * (p * p / (2.0 * st.sqrt_x) + st.sqrt_x * normal_acceleration(st, pb));
  return rate;
}

double tangential_force(const State& st, const Params& prm) {
  const Problem& pb = *prm.pb;
  switch (prm.mode) {
    case Mode::stick: return -pb.kappa * st.y[kZ];
    case Mode::slip:
    case Mode::capped: return -prm.s_dir * pb.mu * normal_force(st, pb.b);
    case Mode::free: return 0.0;
  }
  return 0.0;
}

// Rates with respect to tau.
Vec tau_rates(const State& st, const Params& prm) {
  const Problem& pb = *prm.pb;
  const double fn = normal_force(st, pb.b), ft = tangential_force(st, prm);
  const double p = st.y[kP], q = st.y[kQ], c = pb.curvature(st.x), s = slip(st, pb);
  Vec r{};
  r[kFirst] = p;
  r[kP] = -fn - c * q * q;
  r[kQ] = ft + c * p * q;
  r[kTheta] = c * q;
  r[kWi] = -pb.g_i * ft;
  r[kWj] = -pb.g_j * ft;
  const bool spring_integrates =
      prm.mode == Mode::stick || prm.mode == Mode::capped || (prm.mode == Mode::free && pb.law == TangentialLaw::untruncated);
  r[kZ] = spring_integrates ? s : 0.0;
  r[kDn] = (fn - st.x * st.sqrt_x) * p;
  // at the cap: -f_t s minus the change of the capped spring's energy (mu f_n)^2 / (2 kappa)
  if (prm.mode == Mode::slip || prm.mode == Mode::capped)
    r[kDt] = -ft * s - pb.q_cap * pb.mu * fn * normal_force_rate(st, pb);
  r[kWw] = -ft * pb.wall;
  return r;
}

int rhs(double t, const double y[], double dydt[], void* params) {
  const auto& prm = *static_cast<const Params*>(params);
  const State st = unpack(prm.var, t, y);
  const Vec r = tau_rates(st, prm);
  if (prm.var == Variable::tau) {
    for (std::size_t k = 0; k < kDim; ++k) dydt[k] = r[k];
    return GSL_SUCCESS;
  }
  if (st.y[kP] == 0.0) return GSL_EBADFUNC;
  const double dtau_du = 2.0 * t / st.y[kP];  // u = sqrt(x): dtau/du = 2u/x'
  dydt[kFirst] = dtau_du;
  for (std::size_t k = 1; k < kDim; ++k) dydt[k] = dtau_du * r[k];
  return GSL_SUCCESS;
}

double energy(const State& st, const Params& prm) {
  const Problem& pb = *prm.pb;
  const double p = st.y[kP], q = st.y[kQ], ft = tangential_force(st, prm);
  double e = 0.5 * (p * p + q * q) + 0.4 * st.x * st.x * st.sqrt_x;
  if (pb.g_i > 0.0) e += 0.5 * st.y[kWi] * st.y[kWi] / pb.g_i;
  if (pb.g_j > 0.0) e += 0.5 * st.y[kWj] * st.y[kWj] / pb.g_j;
  if (pb.kappa > 0.0) e += 0.5 * ft * ft / pb.kappa;
  return e + st.y[kDn] + st.y[kDt] - st.y[kWw];
}

enum class Event { to_tau, max_overlap, to_u, force_zero, reach_cap, leave_slip, leave_cap };
bool is_tangential(Event ev) { return ev == Event::reach_cap || ev == Event::leave_slip || ev == Event::leave_cap; }

constexpr double kPSwitch = 0.5;

struct Outcome {
  State end;
  Mode end_mode = Mode::free;
  double end_s_dir = 0;
  double tau_max = 0, x_max = 0;
  int mode_changes = 0;
};

class Solver {
 public:
  explicit Solver(const Problem& pb)
      : pb_(pb),
        step_(gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, kDim)),
        control_(gsl_odeiv2_control_y_new(pb.rel_tol, pb.rel_tol)),
        evolve_(gsl_odeiv2_evolve_alloc(kDim)),
        root_(gsl_root_fsolver_alloc(gsl_root_fsolver_brent)) {
    if (!step_ || !control_ || !evolve_ || !root_) throw std::bad_alloc();
    prm_.pb = &pb_;
    sys_ = {rhs, nullptr, kDim, &prm_};
  }
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  Outcome run(const State& start);
  // Energy at a state in the mode the solver is in (for the budget at touch).
  double energy_now(const State& st) const { return energy(st, prm_); }

 private:
  std::vector<Event> active_events() const;
  std::optional<double> event_value(Event ev, const State& st) const;
  State single_step(double t0, const Vec& y0, double h, double theta) const;
  void enter_phase(Variable var, const State& st, double h_start);
  bool apply_event(Event ev, State st);  // true when the contact has ended
  void initial_mode(const State& st);

  Problem pb_;
  Params prm_;
  gsl_odeiv2_system sys_{};
  gsl::Step step_;
  gsl::Control control_;
  gsl::Evolve evolve_;
  gsl::RootSolver root_;
  double t_ = 0, h_ = 0;
  Vec y_{};
  bool max_found_ = false;
  bool fresh_mode_ = false;  // a tangential mode was entered at the start of the current step
  double x_switch_ = 0;
  Outcome out_;
};

std::vector<Event> Solver::active_events() const {
  std::vector<Event> evs;
  if (prm_.var == Variable::u_forward) evs.push_back(Event::to_tau);
  if (prm_.var == Variable::tau) evs.push_back(max_found_ ? Event::to_u : Event::max_overlap);
  // F_n = 0 ends the contact (force criterion) or removes the Coulomb cap (overlap criterion).
  const bool force_matters = pb_.end == EndCriterion::force || prm_.mode != Mode::free;
  if (pb_.b > 0.0 && max_found_ && force_matters) evs.push_back(Event::force_zero);
  if (prm_.mode == Mode::stick) evs.push_back(Event::reach_cap);
  if (prm_.mode == Mode::slip) evs.push_back(Event::leave_slip);
  if (prm_.mode == Mode::capped) evs.push_back(Event::leave_cap);
  return evs;
}

// Event functions: the event is a crossing from >= 0 to < 0.
std::optional<double> Solver::event_value(Event ev, const State& st) const {
  switch (ev) {
    case Event::to_tau: return st.y[kP] - kPSwitch;
    case Event::max_overlap: return st.y[kP];
    case Event::to_u: return st.x - x_switch_;
    case Event::force_zero: return st.x + pb_.b * st.y[kP];          // f_n / sqrt(x)
    case Event::reach_cap: return pb_.q_cap * normal_force(st, pb_.b) - std::abs(st.y[kZ]);  // kappa|z| <= mu f_n
    case Event::leave_slip:  // sliding persists while kappa s_dir s >= mu d f_n/d tau
      if (pb_.b > 0.0 && st.sqrt_x <= 0.0) return std::nullopt;
      return prm_.s_dir * slip(st, pb_) - pb_.q_cap * normal_force_rate(st, pb_);
    case Event::leave_cap: return std::abs(st.y[kZ]) - pb_.q_cap * normal_force(st, pb_.b);  // untruncated
  }
  return std::nullopt;
}

State Solver::single_step(double t0, const Vec& y0, double h, double theta) const {
  Vec y = y0, yerr{};
  const double dt = theta * h;
  if (dt != 0.0) {
    gsl_odeiv2_step_reset(step_.get());
    if (gsl_odeiv2_step_apply(step_.get(), t0, dt, y.data(), yerr.data(), nullptr, nullptr, &sys_) != GSL_SUCCESS)
      throw std::runtime_error("solve_reference_collision_2d: rk8pd step failed");
  }
  return unpack(prm_.var, t0 + dt, y.data());
}

void Solver::enter_phase(Variable var, const State& st, double h_start) {
  prm_.var = var;
  t_ = (var == Variable::tau) ? st.tau : st.sqrt_x;
  y_ = pack(var, st);
  h_ = h_start;
  gsl_odeiv2_step_reset(step_.get());
  gsl_odeiv2_evolve_reset(evolve_.get());
}

bool Solver::apply_event(Event ev, State st) {
  const double fn = normal_force(st, pb_.b);
  switch (ev) {
    case Event::to_tau:
      x_switch_ = st.x;
      enter_phase(Variable::tau, st, 1e-3);
      return false;
    case Event::max_overlap:
      max_found_ = true;
      out_.tau_max = st.tau;
      out_.x_max = st.x;
      enter_phase(Variable::tau, st, h_);
      return false;
    case Event::to_u:
      enter_phase(Variable::u_backward, st, -1e-3);
      return false;
    case Event::force_zero:
      if (pb_.end == EndCriterion::force) {
        out_.end = st;
        return true;
      }
      // cap mu max(F_n, 0) = 0 from here on (overlap criterion): no tangential force; the truncated
      // spring is released (its energy is 0 at the cap already)
      if (pb_.law == TangentialLaw::truncated) st.y[kZ] = 0.0;
      prm_.mode = Mode::free;
      ++out_.mode_changes;
      enter_phase(prm_.var, st, h_);
      return false;
    case Event::reach_cap:
      prm_.s_dir = (st.y[kZ] >= 0.0) ? 1.0 : -1.0;
      if (pb_.law == TangentialLaw::truncated) {
        prm_.mode = Mode::slip;
        st.y[kZ] = prm_.s_dir * pb_.q_cap * fn;  // zeta = s mu F_n / k_t
      } else {
        prm_.mode = Mode::capped;
      }
      ++out_.mode_changes;
      fresh_mode_ = true;
      enter_phase(prm_.var, st, h_);
      return false;
    case Event::leave_slip:
      prm_.mode = Mode::stick;
      st.y[kZ] = prm_.s_dir * pb_.q_cap * fn;  // the spring resumes from the truncated length
      ++out_.mode_changes;
      fresh_mode_ = true;
      enter_phase(prm_.var, st, h_);
      return false;
    case Event::leave_cap:
      prm_.mode = Mode::stick;
      ++out_.mode_changes;
      fresh_mode_ = true;
      enter_phase(prm_.var, st, h_);
      return false;
  }
  return false;
}

// Initial tangential mode (docs/model.md "Tangential force"): with damping the cap grows like
// t^(1/2) and beats the spring (stick); without, it grows like t^(3/2) and a non-zero slip at touch
// starts at the cap, while zero slip at touch loads the spring only like t^2 (stick).
void Solver::initial_mode(const State& st) {
  const double s0 = slip(st, pb_);
  if (!pb_.tangential) {
    prm_.mode = Mode::free;
  } else if (pb_.b > 0.0 || s0 == 0.0) {
    prm_.mode = Mode::stick;
  } else {
    prm_.mode = pb_.law == TangentialLaw::truncated ? Mode::slip : Mode::capped;
    prm_.s_dir = s0 > 0.0 ? 1.0 : -1.0;
  }
}

Outcome Solver::run(const State& start) {
  initial_mode(start);
  enter_phase(Variable::u_forward, start, 1e-4);
  constexpr long kMaxSteps = 2'000'000;
  constexpr int kMaxEvents = 10'000;
  int n_events = 0;
  for (long n = 0; n < kMaxSteps; ++n) {
    const double t0 = t_;
    const Vec y0 = y_;
    const State s0 = unpack(prm_.var, t0, y0.data());
    const double t_bound = (prm_.var == Variable::u_backward) ? 0.0 : t0 + 1e3;
    const int status = gsl_odeiv2_evolve_apply(evolve_.get(), control_.get(), step_.get(), &sys_, &t_, t_bound, &h_,
                                               y_.data());
    if (status != GSL_SUCCESS)
      throw std::runtime_error("solve_reference_collision_2d: gsl_odeiv2_evolve_apply failed, status " +
                               std::to_string(status));
    const double h_taken = t_ - t0;
    const State s1 = unpack(prm_.var, t_, y_.data());
    std::optional<Event> first;
    double first_theta = 2.0;
    for (const Event ev : active_events()) {
      auto g0 = event_value(ev, s0);
      const auto g1 = event_value(ev, s1);
      // A tangential mode just entered starts its leaving event at 0; rounding may make it -1e-17.
      if (g0 && fresh_mode_ && is_tangential(ev)) g0 = std::max(*g0, 0.0);
      if (!g0 || !g1 || !(*g0 >= 0.0 && *g1 < 0.0)) continue;
      const auto g = [&](double theta) { return event_value(ev, single_step(t0, y0, h_taken, theta)).value_or(0.0); };
      const double theta = gsl::locate_event(root_.get(), g, *g0);
      // The earliest event; of two at the same point (within rounding) the one listed first, so
      // that F_n = 0 wins over the cap it takes to 0 with it.
      if (theta < first_theta - 1e-12) {
        first_theta = theta;
        first = ev;
      }
    }
    fresh_mode_ = false;
    if (first) {
      if (++n_events > kMaxEvents)
        throw std::runtime_error("solve_reference_collision_2d: too many events (stick/slip chattering?)");
      if (apply_event(*first, single_step(t0, y0, h_taken, first_theta))) break;
      continue;
    }
    if (prm_.var == Variable::u_backward && t_ == 0.0) {  // overlap back to 0
      out_.end = s1;
      break;
    }
    if (n + 1 == kMaxSteps) throw std::runtime_error("solve_reference_collision_2d: step limit (contact does not end?)");
  }
  out_.end_mode = prm_.mode;
  out_.end_s_dir = prm_.s_dir;
  return out_;
}

void validate(const Reference2dInputs& in) {
  positive("mass_i_kg", in.mass_i_kg);
  positive("inertia_i_kg_m2", in.inertia_i_kg_m2);
  positive("radius_i_m", in.radius_i_m);
  if (in.partner == Partner::disc) {
    positive("mass_j_kg", in.mass_j_kg);
    positive("inertia_j_kg_m2", in.inertia_j_kg_m2);
    positive("radius_j_m", in.radius_j_m);
  }
  if (in.partner == Partner::concave_wall && !(in.drum_radius_m > 2 * in.radius_i_m))
    invalid("drum_radius_m", "> 2 radius_i_m", in.drum_radius_m);
  finite("drum_omega_rad_s", in.drum_omega_rad_s);
  positive("k_n", in.k_n);
  non_negative("eta_n", in.eta_n);
  non_negative("mu", in.mu);
  non_negative("k_t", in.k_t);
  finite("v_i_x_m_s", in.v_i_x_m_s);
  if (!(in.v_i_y_m_s < 0.0) || !std::isfinite(in.v_i_y_m_s)) invalid("v_i_y_m_s", "finite and < 0 (approaching)", in.v_i_y_m_s);
  finite("omega_i_rad_s", in.omega_i_rad_s);
  finite("omega_j_rad_s", in.omega_j_rad_s);
  if (!(in.rel_tol > 0.0 && in.rel_tol <= 1e-3)) invalid("rel_tol", "in (0, 1e-3]", in.rel_tol);
}

}  // namespace

Reference2dResult solve_reference_collision_2d(const Reference2dInputs& in) {
  validate(in);
  const bool disc = in.partner == Partner::disc;
  const double m_eff = disc ? in.mass_i_kg * in.mass_j_kg / (in.mass_i_kg + in.mass_j_kg) : in.mass_i_kg;
  const double v = -in.v_i_y_m_s;                              // normal impact speed
  const double L = std::pow(m_eff * v * v / in.k_n, 0.4);      // docs/model.md; reference_solver.cpp
  const double T = L / v, E0 = m_eff * v * v;

  Problem pb;
  pb.b = (in.eta_n / in.k_n) * std::pow(in.k_n / m_eff, 0.4) * std::pow(v, 0.2);
  pb.end = in.end;
  pb.law = in.law;
  // No slip at touch and no tangential relative motion (head-on, no spins, wall at rest): by
  // symmetry nothing tangential ever happens.
  const bool head_on = in.v_i_x_m_s == 0.0 && in.omega_i_rad_s == 0.0 && in.omega_j_rad_s == 0.0 &&
                       (in.partner != Partner::concave_wall || in.drum_omega_rad_s == 0.0);
  pb.tangential = in.mu > 0.0 && in.k_t > 0.0 && !head_on;
  pb.kappa = in.k_t * T * T / m_eff;
  pb.mu = in.mu;
  pb.q_cap = pb.tangential ? in.mu / pb.kappa : 0.0;
  pb.g_i = m_eff * in.radius_i_m * in.radius_i_m / in.inertia_i_kg_m2;
  pb.g_j = disc ? m_eff * in.radius_j_m * in.radius_j_m / in.inertia_j_kg_m2 : 0.0;
  if (!in.fixed_normal && disc) {
    pb.sigma = 1.0;
    pb.rho0 = (in.radius_i_m + in.radius_j_m) / L;
  } else if (!in.fixed_normal && in.partner == Partner::concave_wall) {
    pb.sigma = -1.0;
    pb.rho0 = (in.drum_radius_m - in.radius_i_m) / L;
  }
  if (in.partner == Partner::concave_wall) pb.wall = in.drum_radius_m * in.drum_omega_rad_s / v;
  pb.rel_tol = in.rel_tol;

  // At touch n = +y, t = z x n = -x: p = 1, q = u.t / v = -v_i_x / v.
  State start;
  start.y[kP] = 1.0;
  start.y[kQ] = -in.v_i_x_m_s / v;
  start.y[kWi] = in.radius_i_m * in.omega_i_rad_s / v;
  start.y[kWj] = disc ? in.radius_j_m * in.omega_j_rad_s / v : 0.0;

  const gsl::ErrorHandlerOff guard;
  Solver solver(pb);
  const double e_start = solver.energy_now(start);  // no force at touch: the mode does not matter
  const Outcome o = solver.run(start);
  const State& e = o.end;

  Reference2dResult r;
  r.t_c_s = T * e.tau;
  r.xi_max_m = L * o.x_max;
  r.t_xi_max_s = T * o.tau_max;
  r.xi_end_m = L * e.x;
  r.e_n = -e.y[kP];
  r.v_s0_m_s = v * slip(start, pb);
  r.v_s_final_m_s = v * slip(e, pb);
  r.e_t = r.v_s0_m_s != 0.0 ? -r.v_s_final_m_s / r.v_s0_m_s : 0.0;
  r.turn_rad = e.y[kTheta];
  // Relative velocity at the end u = v (-p n + q t), n = (-sin theta, cos theta), t = (-cos theta, -sin theta).
  const double th = e.y[kTheta];
  const double ux = v * (e.y[kP] * std::sin(th) - e.y[kQ] * std::cos(th));
  const double uy = v * (-e.y[kP] * std::cos(th) - e.y[kQ] * std::sin(th));
  if (disc) {
    const double M = in.mass_i_kg + in.mass_j_kg;  // centre of mass velocity m_i v_i0 / M (j at rest)
    const double cx = in.mass_i_kg * in.v_i_x_m_s / M, cy = in.mass_i_kg * in.v_i_y_m_s / M;
    r.v_i_final_x_m_s = cx + in.mass_j_kg / M * ux;
    r.v_i_final_y_m_s = cy + in.mass_j_kg / M * uy;
    r.v_j_final_x_m_s = cx - in.mass_i_kg / M * ux;
    r.v_j_final_y_m_s = cy - in.mass_i_kg / M * uy;
    r.omega_j_final_rad_s = v * e.y[kWj] / in.radius_j_m;
  } else {
    r.v_i_final_x_m_s = ux;
    r.v_i_final_y_m_s = uy;
  }
  r.omega_i_final_rad_s = v * e.y[kWi] / in.radius_i_m;
  r.initial_kinetic_J = E0 * e_start;
  r.damping_J = E0 * e.y[kDn];
  r.friction_J = E0 * e.y[kDt];
  r.wall_work_J = E0 * e.y[kWw];
  Params end_prm;
  end_prm.pb = &pb;
  end_prm.mode = o.end_mode;
  end_prm.s_dir = o.end_s_dir;
  r.energy_residual_relative = (energy(e, end_prm) - e_start) / e_start;
  r.stick_slip_events = o.mode_changes;
  return r;
}

}  // namespace drumdem::verification
