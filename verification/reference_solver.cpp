// High-accuracy reference solution of one Kuwabara–Kono collision (docs/model.md, docs/verification.md).
//
// Everything is solved on the dimensionless system of docs/verification.md "Closed forms"
//     x'' = -f_n,   f_n = x^(3/2) + b x^(1/2) x',   x(0) = 0, x'(0) = 1,
// with the scales L = (m_eff v^2/k_n)^(2/5), T = L/v, force scale F0 = k_n L^(3/2) = m_eff v^2/L.
// Tangential part (docs/model.md "Tangential force") with z = zeta/L, w = v_s/v:
//     stick: z' = w,  w' = -kappa z            (kappa    = M_t k_t T^2)
//     slip:  z  = s q f_n,  w' = -s mu_gamma f_n (mu_gamma = mu M_t m_eff,  q = mu_gamma/kappa)
//     free:  F_n <= 0 (attractive tail of the overlap criterion): cap = 0, F_t = 0.
// Untruncated law (the study's literal reading): the spring is never truncated, z' = w in every
// mode; at the cap ("capped") w' = -s mu_gamma f_n while |z| > q f_n, stick again when |z| falls
// back to q f_n; in the free tail z' = w, F_t = 0.
// M_t = tangential_inverse_mass (1/m + r^2/I).
//
// The contact is integrated (verification/phased_contact.cpp) in three phases, each with its own
// independent variable:
//   1. u = sqrt(x) increasing from 0 until x' = 1/2 (dt/du = 2u/x' makes the right-hand side
//      polynomial in u and removes the t^(1/2) non-analyticity of the KK force at contact start);
//   2. tau (dimensionless time) around maximum compression, until x returns to the phase-1 switch value;
//   3. u decreasing to 0, so that the overlap-criterion end x = 0 is hit exactly.
// Events are detected by a sign change of an event function over an accepted gsl_odeiv2 rk8pd step and
// located by Brent root finding on the length of a single rk8pd step from the last accepted state.
#include "verification/reference_solver.hpp"

#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_gamma.h>

#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "verification/gsl_support.hpp"
#include "verification/phased_contact.hpp"

namespace drumdem::verification {
namespace {

// ---------------------------------------------------------------------------------------------
// Analytic constants (docs/verification.md "Closed forms")

// Elastic Hertz duration constant C = (4/5)^(3/5) B(2/5, 1/2) = 3.2180654597 (docs/verification.md).
double hertz_duration_constant() { return std::pow(0.8, 0.6) * gsl_sf_beta(0.4, 0.5); }

// First-order restitution coefficient C1 = (4/5)^(2/5) B(3/5, 3/2) = 1.1534488581
// (docs/verification.md "Closed forms"; Ramirez et al. 1999 PRE 60 4465, "gamma_1").
double restitution_c1() { return std::pow(0.8, 0.4) * gsl_sf_beta(0.6, 1.5); }

// ---------------------------------------------------------------------------------------------
// Input validation: every message names the field and its value.

[[noreturn]] void throw_invalid(const char* where, const char* field, const char* rule, double value) {
  std::ostringstream msg;
  msg.precision(17);
  msg << where << ": " << field << " must be " << rule << " (got " << value << ")";
  throw std::invalid_argument(msg.str());
}

void require_positive(const char* where, const char* field, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) throw_invalid(where, field, "finite and > 0", value);
}

void require_non_negative(const char* where, const char* field, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) throw_invalid(where, field, "finite and >= 0", value);
}

void require_finite(const char* where, const char* field, double value) {
  if (!std::isfinite(value)) throw_invalid(where, field, "finite", value);
}

// ---------------------------------------------------------------------------------------------
// Dimensionless problem

enum class Mode { stick, slip, capped, free };  // capped: the untruncated law at the cap

struct Problem {
  double b = 0;  // dimensionless damping (docs/verification.md "Closed forms")
  EndCriterion end = EndCriterion::overlap;
  bool tangential = false;   // false: F_t == 0 throughout (mu, k_t or v_s0 zero)
  double kappa = 0;          // M_t k_t T^2
  double mu_gamma = 0;       // mu M_t m_eff
  double q = 0;              // cap on |z| per unit f_n: mu k_n L^(1/2)/k_t = mu_gamma/kappa
  double w0 = 0;             // v_s0 / v
  bool untruncated = false;  // the untruncated law (ReferenceInputs::law)
  double rel_tol = 1e-13;
};

// Components {x or tau, p = x', z, w} (phased_contact.hpp).
constexpr std::size_t kDim = 4;
enum Index : std::size_t { kP = 1, kZ = 2, kW = 3 };
using State = phased::Point;

// f_n = F_n/F0 = x^(3/2) + b x^(1/2) x'  (docs/model.md "Normal force"; docs/verification.md).
double normal_force(const State& st, double b) { return st.sqrt_x * (st.x + b * st.y[kP]); }

// d f_n / d tau = (3/2) x^(1/2) x' + b (x'^2 / (2 x^(1/2)) + x^(1/2) x''), x'' = -f_n.
// Singular at x = 0 for b > 0 (F_n ~ t^(1/2) at contact start); only evaluated for x > 0.
double normal_force_rate(const State& st, double b) {
  const double fn = normal_force(st, b), p = st.y[kP];
  double rate = 1.5 * st.sqrt_x * p;
  if (b > 0.0) rate += b * (p * p / (2.0 * st.sqrt_x) - st.sqrt_x * fn);
  return rate;
}

// The problem's events (phased::Solver ids).
enum Event : int {
  force_zero,     // x + b x' = 0 (Schwager & Pöschel 2008 PRE 78 051304 end; cap -> 0)
  stick_to_slip,  // k_t |zeta| = mu F_n
  slip_to_stick,  // k_t s v_s = mu dF_n/dt (spring would unload faster than the cap)
  cap_to_stick,   // untruncated: k_t |zeta| falls back to mu F_n
};

// One collision: the normal problem with the tangential spring along a fixed tangent.
class Integrator : public phased::Solver {
 public:
  explicit Integrator(const Problem& pb) : phased::Solver(kDim, pb.rel_tol), pb_(pb) {}
  State run();

 private:
  void tau_rates(const State& st, double* r) const override;
  void active_events(std::vector<int>& events) const override;
  std::optional<double> event_value(int event, const State& st) const override;
  bool starts_at_zero(int event) const override { return event != force_zero; }
  bool apply_event(int event, State& st) override;

  Problem pb_;
  Mode mode_ = Mode::free;
  double s_ = 0;  // slip direction = sign(zeta) at the stick->slip transition (docs/model.md "Tangential force")
};

// Rates with respect to tau of (p, z, w) in the current tangential mode.
void Integrator::tau_rates(const State& st, double* r) const {
  const double fn = normal_force(st, pb_.b);
  double dz = 0;
  double dw = 0;
  switch (mode_) {
    case Mode::stick:  // F_t = -k_t zeta, dzeta/dt = v_s, dv_s/dt = M_t F_t (docs/model.md "Tangential force")
      dz = st.y[kW];
      dw = -pb_.kappa * st.y[kZ];
      break;
    case Mode::slip:  // F_t = -s mu F_n; zeta = s mu F_n/k_t is algebraic (set at slip->stick)
      dw = -s_ * pb_.mu_gamma * fn;
      break;
    case Mode::capped:  // F_t = -s mu F_n; the untruncated spring keeps integrating the slip
      dz = st.y[kW];
      dw = -s_ * pb_.mu_gamma * fn;
      break;
    case Mode::free:
      if (pb_.untruncated) dz = st.y[kW];
      break;
  }
  r[kP] = -fn;
  r[kZ] = dz;
  r[kW] = dw;
}

void Integrator::active_events(std::vector<int>& evs) const {
  // The force zero ends the contact (force criterion) or removes the Coulomb cap (overlap criterion).
  const bool force_matters = pb_.end == EndCriterion::force || mode_ != Mode::free;
  if (pb_.b > 0.0 && max_found() && force_matters) evs.push_back(force_zero);
  if (mode_ == Mode::stick) evs.push_back(stick_to_slip);
  if (mode_ == Mode::slip) evs.push_back(slip_to_stick);
  if (mode_ == Mode::capped) evs.push_back(cap_to_stick);
}

// Event functions, written so that the event is a crossing from >= 0 to < 0.
std::optional<double> Integrator::event_value(int ev, const State& st) const {
  switch (ev) {
    case force_zero:
      return st.x + pb_.b * st.y[kP];  // f_n / sqrt(x), docs/verification.md "Closed forms"
    case stick_to_slip:                // Coulomb cap |k_t zeta| <= mu F_n (docs/model.md "Tangential force")
      return pb_.q * normal_force(st, pb_.b) - std::abs(st.y[kZ]);
    case slip_to_stick:  // slip persists while k_t s v_s >= mu dF_n/dt (docs/model.md "Tangential force")
      if (pb_.b > 0.0 && st.sqrt_x <= 0.0) return std::nullopt;  // F_n ~ t^(1/2): rate undefined
      return s_ * st.y[kW] - pb_.q * normal_force_rate(st, pb_.b);
    case cap_to_stick:  // the untruncated spring is at or beyond the cap while |zeta| >= mu F_n / k_t
      return std::abs(st.y[kZ]) - pb_.q * normal_force(st, pb_.b);
    default:
      return std::nullopt;
  }
}

bool Integrator::apply_event(int ev, State& st) {
  switch (ev) {
    case force_zero:
      if (pb_.end == EndCriterion::force) return true;
      mode_ = Mode::free;  // cap mu max(F_n, 0) = 0 from here on: the truncated spring is released
      if (!pb_.untruncated) st.y[kZ] = 0.0;
      return false;
    case stick_to_slip:
      s_ = (st.y[kZ] >= 0.0) ? 1.0 : -1.0;
      if (pb_.untruncated) {
        mode_ = Mode::capped;
        return false;
      }
      mode_ = Mode::slip;
      st.y[kZ] = s_ * pb_.q * normal_force(st, pb_.b);  // zeta = s mu F_n / k_t
      return false;
    case cap_to_stick:
      mode_ = Mode::stick;
      return false;
    case slip_to_stick:
      mode_ = Mode::stick;
      st.y[kZ] = s_ * pb_.q * normal_force(st, pb_.b);  // spring starts from the truncated value
      return false;
    default:
      return false;
  }
}

State Integrator::run() {
  // Initial tangential mode (docs/verification.md "Tangential limits"): with b > 0 the cap grows
  // like t^(1/2) and beats the spring (~t): stick. With b = 0 it grows like t^(3/2): any v_s0 != 0
  // starts in slip.
  if (!pb_.tangential) {
    mode_ = Mode::free;
  } else if (pb_.b > 0.0) {
    mode_ = Mode::stick;
  } else {
    mode_ = pb_.untruncated ? Mode::capped : Mode::slip;
    s_ = (pb_.w0 > 0.0) ? 1.0 : -1.0;
  }
  State st;
  st.y[kP] = 1.0;
  st.y[kW] = pb_.w0;
  return phased::Solver::run(st);
}

struct Outcome {
  double tau_end = 0, x_end = 0, p_end = 0, w_end = 0;
  double tau_max = 0, x_max = 0;
};

// ---------------------------------------------------------------------------------------------

struct Scales {
  double L_m;  // (m_eff v^2 / k_n)^(2/5)
  double T_s;  // L / v
};

Scales scales(double m_eff_kg, double k_n, double v_n0_m_s) {
  const double L = std::pow(m_eff_kg * v_n0_m_s * v_n0_m_s / k_n, 0.4);  // docs/verification.md
  return {L, L / v_n0_m_s};
}

Outcome solve_dimensionless(const Problem& pb) {
  const gsl::ErrorHandlerOff guard;
  Integrator integ(pb);
  const State end = integ.run();
  return {end.tau, end.x, end.y[kP], end.y[kW], integ.tau_max(), integ.x_max()};
}

Problem dimensionless_normal_problem(double b, EndCriterion end, double rel_tol) {
  Problem pb;
  pb.b = b < phased::kNegligibleDamping ? 0.0 : b;
  pb.end = end;
  pb.rel_tol = rel_tol;
  return pb;
}

void validate(const ReferenceInputs& in) {
  constexpr const char* where = "solve_reference_collision";
  require_positive(where, "m_eff_kg", in.m_eff_kg);
  require_positive(where, "k_n", in.k_n);
  require_non_negative(where, "eta_n", in.eta_n);
  require_positive(where, "v_n0_m_s", in.v_n0_m_s);
  require_non_negative(where, "k_t", in.k_t);
  require_non_negative(where, "mu", in.mu);
  require_finite(where, "v_s0_m_s", in.v_s0_m_s);
  require_non_negative(where, "tangential_inverse_mass_per_kg", in.tangential_inverse_mass_per_kg);
  if (!(in.rel_tol > 0.0 && in.rel_tol <= 1e-3)) throw_invalid(where, "rel_tol", "in (0, 1e-3]", in.rel_tol);
  if (in.end != EndCriterion::overlap && in.end != EndCriterion::force)
    throw_invalid(where, "end", "overlap or force", static_cast<double>(static_cast<int>(in.end)));
  const bool tangential = in.mu > 0.0 && in.k_t > 0.0 && in.v_s0_m_s != 0.0;
  if (tangential && !(in.tangential_inverse_mass_per_kg > 0.0))
    throw_invalid(where, "tangential_inverse_mass_per_kg", "> 0 when mu, k_t and v_s0 are non-zero",
                  in.tangential_inverse_mass_per_kg);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Public interface

double dimensionless_damping(double m_eff_kg, double k_n, double eta_n, double v_n0_m_s) {
  constexpr const char* where = "dimensionless_damping";
  require_positive(where, "m_eff_kg", m_eff_kg);
  require_positive(where, "k_n", k_n);
  require_non_negative(where, "eta_n", eta_n);
  require_positive(where, "v_n0_m_s", v_n0_m_s);
  // b = (eta_n/k_n) (k_n/m_eff)^(2/5) v^(1/5)  (docs/verification.md "Closed forms")
  return (eta_n / k_n) * std::pow(k_n / m_eff_kg, 0.4) * std::pow(v_n0_m_s, 0.2);
}

double restitution_series(double b, EndCriterion end) {
  require_non_negative("restitution_series", "b", b);
  // docs/verification.md: C1 exact (Ramirez et al. 1999 PRE 60 4465); C2, h6, h8 fits to the exact ODE.
  constexpr double kC2 = 0.7982666;
  constexpr double kH6 = -0.522883;
  constexpr double kH8 = 0.34874;
  const double b2 = b * b;
  double e = 1.0 - restitution_c1() * b + kC2 * b2 + kH6 * b2 * b + kH8 * b2 * b2;
  if (end == EndCriterion::force) {
    // Delayed recovery (Schwager & Pöschel 2008 PRE 78 051304): no attractive phase; its missing
    // impulse int_0^b x^(1/2)(b-x) dx = (4/15) b^(5/2) at leading order; h7 = -0.46145 (fit).
    const double sb = std::sqrt(b);
    e += (4.0 / 15.0) * b2 * sb - 0.46145 * b2 * b * sb;
  }
  return e;
}

ReferenceResult solve_reference_collision(const ReferenceInputs& in) {
  validate(in);
  const Scales sc = scales(in.m_eff_kg, in.k_n, in.v_n0_m_s);
  const double v = in.v_n0_m_s;

  Problem pb =
      dimensionless_normal_problem(dimensionless_damping(in.m_eff_kg, in.k_n, in.eta_n, v), in.end, in.rel_tol);
  pb.tangential = in.mu > 0.0 && in.k_t > 0.0 && in.v_s0_m_s != 0.0;
  pb.w0 = in.v_s0_m_s / v;
  pb.untruncated = in.law == TangentialLaw::untruncated;
  if (pb.tangential) {
    const double M_t = in.tangential_inverse_mass_per_kg;
    pb.kappa = M_t * in.k_t * sc.T_s * sc.T_s;  // stick: w'' = -kappa w
    pb.mu_gamma = in.mu * M_t * in.m_eff_kg;    // slip: w' = -s mu_gamma f_n  (M_t F0 T / v)
    pb.q = pb.mu_gamma / pb.kappa;              // = mu k_n L^(1/2) / k_t
  }

  const Outcome o = solve_dimensionless(pb);

  ReferenceResult r;
  r.t_c_s = sc.T_s * o.tau_end;
  r.xi_max_m = sc.L_m * o.x_max;
  r.t_xi_max_s = sc.T_s * o.tau_max;
  r.e_n = -o.p_end;  // e_n = -V_n(end)/v (docs/verification.md "Closed forms")
  r.xi_end_m = sc.L_m * o.x_end;
  r.v_s_final_m_s = v * o.w_end;
  // dv_s/dt = M_t F_t  =>  P_t = Delta v_s / M_t (exact for the model; no separate quadrature needed).
  r.tangential_impulse_Ns = pb.tangential ? (r.v_s_final_m_s - in.v_s0_m_s) / in.tangential_inverse_mass_per_kg : 0.0;
  // t_c = C (m_eff/k_n)^(2/5) v^(-1/5), C = (4/5)^(3/5) B(2/5,1/2)  (docs/verification.md "Closed forms")
  r.elastic_duration_s = hertz_duration_constant() * std::pow(in.m_eff_kg / in.k_n, 0.4) * std::pow(v, -0.2);
  return r;
}

double solve_dissipation_for_restitution(double m_eff_kg, double k_n, double v_n0_m_s, double target_e,
                                         EndCriterion end) {
  constexpr const char* where = "solve_dissipation_for_restitution";
  require_positive(where, "m_eff_kg", m_eff_kg);
  require_positive(where, "k_n", k_n);
  require_positive(where, "v_n0_m_s", v_n0_m_s);
  if (!(target_e > 0.0 && target_e <= 1.0)) throw_invalid(where, "target_e", "in (0, 1]", target_e);
  if (end != EndCriterion::overlap && end != EndCriterion::force)
    throw_invalid(where, "end", "overlap or force", static_cast<double>(static_cast<int>(end)));

  // A = b / ((3/2) (k_n/m_eff)^(2/5) v^(1/5))  (docs/verification.md "Closed forms")
  const double A_per_b = 1.0 / (1.5 * std::pow(k_n / m_eff_kg, 0.4) * std::pow(v_n0_m_s, 0.2));
  if (target_e == 1.0) return 0.0;

  struct Closure {
    EndCriterion end;
    double target;
  } cl{end, target_e};
  auto residual = [](double b, void* p) {
    const auto* c = static_cast<const Closure*>(p);
    return -solve_dimensionless(dimensionless_normal_problem(b, c->end, 1e-13)).p_end - c->target;
  };

  // e(b) decreases monotonically from 1; bracket [0, b_hi] starting from the first-order series.
  constexpr double kMaxB = 20.0;
  double b_hi = std::min(kMaxB, 1.5 * (1.0 - target_e) / restitution_c1());
  while (residual(b_hi, &cl) > 0.0) {
    if (b_hi >= kMaxB) throw_invalid(where, "target_e", "reachable with dimensionless damping b <= 20", target_e);
    b_hi = std::min(kMaxB, 2.0 * b_hi);
  }

  const gsl::ErrorHandlerOff guard;
  gsl::RootSolver solver(gsl_root_fsolver_alloc(gsl_root_fsolver_brent));
  gsl_function fn{residual, &cl};
  gsl_root_fsolver_set(solver.get(), &fn, 0.0, b_hi);
  double b = 0.5 * b_hi;
  for (int iter = 0; iter < 200; ++iter) {
    if (gsl_root_fsolver_iterate(solver.get()) != GSL_SUCCESS)
      throw std::runtime_error(std::string(where) + ": Brent iteration failed");
    b = gsl_root_fsolver_root(solver.get());
    if (gsl_root_test_interval(gsl_root_fsolver_x_lower(solver.get()), gsl_root_fsolver_x_upper(solver.get()), 1e-300,
                               1e-15) == GSL_SUCCESS)
      break;
  }
  return b * A_per_b;
}

}  // namespace drumdem::verification
