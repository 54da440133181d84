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
//     w_i'   = -g_i l f_t,  w_j' = -g_j l f_t    (g_k = m_eff r_k^2 / I_k; torque -l r_k F_t)
//     s      = q - l (w_i + w_j) + W             (slip along t; W = R Omega / v of the drum wall)
// l = 1 with the lever arm at the radius; with the arm at the contact point of two discs
// (r_k - xi r_k/(r_i + r_j), docs/model.md "Tangential force") l = 1 - x L/(r_i + r_j). Torque and
// slip share the arm, so the energy budget below holds unchanged; l = 1 at touch and at the end.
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

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "verification/gsl_support.hpp"
#include "verification/phased_contact.hpp"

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

struct Problem {
  double b = 0;
  EndCriterion end = EndCriterion::overlap;
  TangentialLaw law = TangentialLaw::truncated;
  bool tangential = false;
  double kappa = 0, mu = 0, q_cap = 0;  // q_cap = mu / kappa: |z| <= q_cap f_n
  double g_i = 0, g_j = 0;
  double sigma = 0, rho0 = 0;  // sign of the curvature, rho/L at touch
  double wall = 0;             // W
  double arm_per_x = 0;        // contact-point arm: l = 1 - arm_per_x x (L/(r_i + r_j)); 0: the radius
  double rel_tol = 1e-13;
  double curvature(double x) const { return sigma == 0.0 ? 0.0 : sigma / (rho0 - sigma * x); }
  double arm(double x) const { return 1.0 - arm_per_x * x; }
};

// Components: {x or tau, p, q, theta, w_i, w_j, z, D_n, D_t, W_w} (phased_contact.hpp).
constexpr std::size_t kDim = 10;
enum Index : std::size_t { kFirst, kP, kQ, kTheta, kWi, kWj, kZ, kDn, kDt, kWw };
using State = phased::Point;

// The tangential mode and the sign of the spring while at the cap.
struct Tangential {
  Mode mode = Mode::free;
  double s_dir = 0;
};

double normal_force(const State& st, double b) { return st.sqrt_x * (st.x + b * st.y[kP]); }
double slip(const State& st, const Problem& pb) { return st.y[kQ] - pb.arm(st.x) * (st.y[kWi] + st.y[kWj]) + pb.wall; }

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

double tangential_force(const State& st, const Problem& pb, const Tangential& tg) {
  switch (tg.mode) {
    case Mode::stick:
      return -pb.kappa * st.y[kZ];
    case Mode::slip:
    case Mode::capped:
      return -tg.s_dir * pb.mu * normal_force(st, pb.b);
    case Mode::free:
      return 0.0;
  }
  return 0.0;
}

double energy(const State& st, const Problem& pb, const Tangential& tg) {
  const double p = st.y[kP], q = st.y[kQ], ft = tangential_force(st, pb, tg);
  double e = 0.5 * (p * p + q * q) + 0.4 * st.x * st.x * st.sqrt_x;
  if (pb.g_i > 0.0) e += 0.5 * st.y[kWi] * st.y[kWi] / pb.g_i;
  if (pb.g_j > 0.0) e += 0.5 * st.y[kWj] * st.y[kWj] / pb.g_j;
  if (pb.kappa > 0.0) e += 0.5 * ft * ft / pb.kappa;
  return e + st.y[kDn] + st.y[kDt] - st.y[kWw];
}

// The problem's events (phased::Solver ids).
enum Event : int { force_zero, reach_cap, leave_slip, leave_cap };

class Solver : public phased::Solver {
 public:
  explicit Solver(const Problem& pb) : phased::Solver(kDim, pb.rel_tol), pb_(pb) {}
  void initial_mode(const State& st);
  const Tangential& tangential() const { return tg_; }
  int mode_changes() const { return mode_changes_; }

 private:
  void tau_rates(const State& st, double* r) const override;
  void active_events(std::vector<int>& events) const override;
  std::optional<double> event_value(int event, const State& st) const override;
  bool starts_at_zero(int event) const override { return event != force_zero; }
  bool apply_event(int event, State& st) override;

  Problem pb_;
  Tangential tg_;
  int mode_changes_ = 0;
};

void Solver::tau_rates(const State& st, double* r) const {
  const double fn = normal_force(st, pb_.b), ft = tangential_force(st, pb_, tg_);
  const double p = st.y[kP], q = st.y[kQ], c = pb_.curvature(st.x), s = slip(st, pb_);
  r[kP] = -fn - c * q * q;
  r[kQ] = ft + c * p * q;
  r[kTheta] = c * q;
  r[kWi] = -pb_.g_i * pb_.arm(st.x) * ft;
  r[kWj] = -pb_.g_j * pb_.arm(st.x) * ft;
  const bool spring_integrates = tg_.mode == Mode::stick || tg_.mode == Mode::capped ||
                                 (tg_.mode == Mode::free && pb_.law == TangentialLaw::untruncated);
  r[kZ] = spring_integrates ? s : 0.0;
  r[kDn] = (fn - st.x * st.sqrt_x) * p;
  // at the cap: -f_t s minus the change of the capped spring's energy (mu f_n)^2 / (2 kappa)
  r[kDt] = (tg_.mode == Mode::slip || tg_.mode == Mode::capped)
               ? -ft * s - pb_.q_cap * pb_.mu * fn * normal_force_rate(st, pb_)
               : 0.0;
  r[kWw] = -ft * pb_.wall;
}

void Solver::active_events(std::vector<int>& evs) const {
  // F_n = 0 ends the contact (force criterion) or removes the Coulomb cap (overlap criterion).
  const bool force_matters = pb_.end == EndCriterion::force || tg_.mode != Mode::free;
  if (pb_.b > 0.0 && max_found() && force_matters) evs.push_back(force_zero);
  if (tg_.mode == Mode::stick) evs.push_back(reach_cap);
  if (tg_.mode == Mode::slip) evs.push_back(leave_slip);
  if (tg_.mode == Mode::capped) evs.push_back(leave_cap);
}

std::optional<double> Solver::event_value(int ev, const State& st) const {
  switch (ev) {
    case force_zero:
      return st.x + pb_.b * st.y[kP];  // f_n / sqrt(x)
    case reach_cap:
      return pb_.q_cap * normal_force(st, pb_.b) - std::abs(st.y[kZ]);  // kappa|z| <= mu f_n
    case leave_slip:  // sliding persists while kappa s_dir s >= mu d f_n/d tau
      if (pb_.b > 0.0 && st.sqrt_x <= 0.0) return std::nullopt;
      return tg_.s_dir * slip(st, pb_) - pb_.q_cap * normal_force_rate(st, pb_);
    case leave_cap:
      return std::abs(st.y[kZ]) - pb_.q_cap * normal_force(st, pb_.b);  // untruncated
    default:
      return std::nullopt;
  }
}

bool Solver::apply_event(int ev, State& st) {
  const double fn = normal_force(st, pb_.b);
  if (ev == force_zero && pb_.end == EndCriterion::force) return true;  // the contact's end
  ++mode_changes_;
  switch (ev) {
    case force_zero:
      // cap mu max(F_n, 0) = 0 from here on (overlap criterion): no tangential force; the truncated
      // spring is released (its energy is 0 at the cap already)
      if (pb_.law == TangentialLaw::truncated) st.y[kZ] = 0.0;
      tg_.mode = Mode::free;
      return false;
    case reach_cap:
      tg_.s_dir = (st.y[kZ] >= 0.0) ? 1.0 : -1.0;
      if (pb_.law == TangentialLaw::truncated) {
        tg_.mode = Mode::slip;
        st.y[kZ] = tg_.s_dir * pb_.q_cap * fn;  // zeta = s mu F_n / k_t
      } else {
        tg_.mode = Mode::capped;
      }
      return false;
    case leave_slip:
      tg_.mode = Mode::stick;
      st.y[kZ] = tg_.s_dir * pb_.q_cap * fn;  // the spring resumes from the truncated length
      return false;
    case leave_cap:
      tg_.mode = Mode::stick;
      return false;
    default:
      return false;
  }
}

// Initial tangential mode (docs/verification.md "Tangential limits"): with damping the cap grows
// like t^(1/2) and beats the spring (stick); without, it grows like t^(3/2) and a non-zero slip at
// touch starts at the cap, while zero slip at touch loads the spring only like t^2 (stick).
void Solver::initial_mode(const State& st) {
  const double s0 = slip(st, pb_);
  if (!pb_.tangential) {
    tg_.mode = Mode::free;
  } else if (pb_.b > 0.0 || s0 == 0.0) {
    tg_.mode = Mode::stick;
  } else {
    tg_.mode = pb_.law == TangentialLaw::truncated ? Mode::slip : Mode::capped;
    tg_.s_dir = s0 > 0.0 ? 1.0 : -1.0;
  }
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
  if (!(in.v_i_y_m_s < 0.0) || !std::isfinite(in.v_i_y_m_s))
    invalid("v_i_y_m_s", "finite and < 0 (approaching)", in.v_i_y_m_s);
  finite("omega_i_rad_s", in.omega_i_rad_s);
  finite("omega_j_rad_s", in.omega_j_rad_s);
  if (!(in.rel_tol > 0.0 && in.rel_tol <= 1e-3)) invalid("rel_tol", "in (0, 1e-3]", in.rel_tol);
}

}  // namespace

Reference2dResult solve_reference_collision_2d(const Reference2dInputs& in) {
  validate(in);
  const bool disc = in.partner == Partner::disc;
  const double m_eff = disc ? in.mass_i_kg * in.mass_j_kg / (in.mass_i_kg + in.mass_j_kg) : in.mass_i_kg;
  const double v = -in.v_i_y_m_s;                          // normal impact speed
  const double L = std::pow(m_eff * v * v / in.k_n, 0.4);  // docs/model.md; reference_solver.cpp
  const double T = L / v, E0 = m_eff * v * v;

  Problem pb;
  pb.b = (in.eta_n / in.k_n) * std::pow(in.k_n / m_eff, 0.4) * std::pow(v, 0.2);
  if (pb.b < phased::kNegligibleDamping) pb.b = 0.0;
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
  if (disc && in.lever_arm == LeverArm::contact_point) pb.arm_per_x = L / (in.radius_i_m + in.radius_j_m);
  pb.rel_tol = in.rel_tol;

  // At touch n = +y, t = z x n = -x: p = 1, q = u.t / v = -v_i_x / v.
  State start;
  start.y[kP] = 1.0;
  start.y[kQ] = -in.v_i_x_m_s / v;
  start.y[kWi] = in.radius_i_m * in.omega_i_rad_s / v;
  start.y[kWj] = disc ? in.radius_j_m * in.omega_j_rad_s / v : 0.0;

  const gsl::ErrorHandlerOff guard;
  Solver solver(pb);
  solver.initial_mode(start);
  const double e_start = energy(start, pb, Tangential{});  // no force at touch
  const State e = solver.run(start);

  Reference2dResult r;
  r.t_c_s = T * e.tau;
  r.xi_max_m = L * solver.x_max();
  r.t_xi_max_s = T * solver.tau_max();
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
  r.energy_residual_relative = (energy(e, pb, solver.tangential()) - e_start) / e_start;
  r.stick_slip_events = solver.mode_changes();
  return r;
}

}  // namespace drumdem::verification
