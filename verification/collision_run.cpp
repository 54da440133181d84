#include "verification/collision_run.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "src/contact_law.hpp"
#include "src/error.hpp"
#include "src/system.hpp"

namespace drumdem::verification {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Frame of every case (the schema's oblique geometry): contact normal +y at disc i, tangent +x;
// the partner (disc j at rest, or the wall) lies below disc i.
double impact_normal_speed(const CollisionCase& c) {
  return c.impact_speed_m_s * std::cos(c.impact_angle_deg * std::numbers::pi / 180.0);
}
double impact_tangential_speed(const CollisionCase& c) {
  return c.impact_speed_m_s * std::sin(c.impact_angle_deg * std::numbers::pi / 180.0);
}

// Cubic Hermite interpolant of xi over one step, from xi and d(xi)/dt at both ends.
struct Hermite {
  double t0, h, p0, p1, m0, m1;
  double value(double s) const {
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * h * m0 + (-2 * s3 + 3 * s2) * p1 +
           (s3 - s2) * h * m1;
  }
  double rate(double s) const {  // d(xi)/dt
    const double s2 = s * s;
    return ((6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * h * m0 + (-6 * s2 + 6 * s) * p1 +
            (3 * s2 - 2 * s) * h * m1) / h;
  }
};

// Root of f on [0, 1] where f(0) and f(1) differ in sign, by bisection to round-off.
double bisect(const std::function<double(double)>& f) {
  double a = 0, b = 1, fa = f(a);
  for (int k = 0; k < 80 && b - a > 1e-16; ++k) {
    const double m = 0.5 * (a + b), fm = f(m);
    if ((fm > 0) == (fa > 0)) { a = m; fa = fm; } else { b = m; }
  }
  return 0.5 * (a + b);
}

struct Sample {
  double t, xi, xi_dot, force;
};

void linear_momentum(const System& sys, double& px, double& py) {
  px = py = 0;
  const auto s = sys.state().view();
  const auto& d = sys.kernel().discs();
  for (std::size_t i = 0; i < d.size(); ++i) {
    px += d.mass_kg[i] * s.vx()[i];
    py += d.mass_kg[i] * s.vy()[i];
  }
}
double angular_momentum(const System& sys) {  // about the origin, orbital + spin
  const auto s = sys.state().view();
  const auto& d = sys.kernel().discs();
  double l = 0;
  for (std::size_t i = 0; i < d.size(); ++i)
    l += d.mass_kg[i] * (s.x()[i] * s.vy()[i] - s.y()[i] * s.vx()[i]) + d.inertia_kg_m2[i] * s.spin()[i];
  return l;
}

}  // namespace

KernelSetup collision_setup(const CollisionCase& c) {
  KernelSetup k;
  k.thickness_m = c.thickness_m;
  k.materials = {{"i", c.youngs_i_pa, c.poisson_i, c.dissipation_a_s},
                 {"j", c.youngs_j_pa, c.poisson_j, c.dissipation_a_s}};
  k.species = {{"i", c.radius_i_m, c.density_i_kg_m3, 0}};
  if (c.partner == Partner::disc) k.species.push_back({"j", c.radius_j_m, c.density_j_kg_m3, 1});
  k.contact.friction_mu = c.mu;
  k.contact.c_tn = c.c_tn;
  k.contact.end = c.end;
  // The floor on the impact speed must never bind in a collision case.
  k.contact.impact_speed_floor_m_s = 1e-3 * impact_normal_speed(c);
  if (c.partner == Partner::flat_wall) k.flat_walls.push_back(FlatWall{0, 0, 0, 1, 1});
  if (c.partner == Partner::concave_wall) k.drums.push_back(DrumWall{0, 0, c.drum_radius_m, 0, 0, 0, 1});
  return k;
}

namespace {
std::vector<std::uint32_t> case_species(const CollisionCase& c) {
  return c.partner == Partner::disc ? std::vector<std::uint32_t>{0, 1} : std::vector<std::uint32_t>{0};
}
const PairLaw& case_law(const PairTable& t, const CollisionCase& c) {
  return c.partner == Partner::disc ? t.disc(0, 1) : t.wall(0, 0);
}
}  // namespace

double elastic_duration(const CollisionCase& c) {
  const PairTable t = ForceKernel(collision_setup(c), case_species(c)).table();
  const PairLaw& L = case_law(t, c);
  return contact::hertz_duration(contact::kHertzDurationConstant, L.m_eff_kg, L.k_n, impact_normal_speed(c));
}

double dissipation_for_restitution(const CollisionCase& c, double e, double v_m_s) {
  CollisionCase elastic = c;
  elastic.dissipation_a_s = 0;
  const ForceKernel k(collision_setup(elastic), case_species(elastic));
  const PairLaw& L = case_law(k.table(), elastic);
  return solve_dissipation_for_restitution(L.m_eff_kg, L.k_n, v_m_s, e, c.end);
}

ReferenceInputs reference_inputs(const CollisionCase& c) {
  const ForceKernel k(collision_setup(c), case_species(c));
  const PairLaw& L = case_law(k.table(), c);
  const auto& d = k.discs();
  ReferenceInputs in;
  in.m_eff_kg = L.m_eff_kg;
  in.k_n = L.k_n;
  in.eta_n = L.eta_n;
  in.v_n0_m_s = impact_normal_speed(c);
  in.end = c.end;
  in.mu = c.mu;
  in.k_t = contact::tangential_stiffness(L.kt_factor, in.v_n0_m_s);
  in.v_s0_m_s = impact_tangential_speed(c) + c.radius_i_m * c.omega0_rad_s;
  in.tangential_inverse_mass_per_kg = d.inv_mass[0] + d.radius_m[0] * d.radius_m[0] * d.inv_inertia[0];
  if (c.partner == Partner::disc)
    in.tangential_inverse_mass_per_kg += d.inv_mass[1] + d.radius_m[1] * d.radius_m[1] * d.inv_inertia[1];
  return in;
}

CollisionOutcome run_collision(const CollisionCase& c, const CollisionOptions& opt) {
  if (opt.dt_s && !(*opt.dt_s > 0)) reject("--dt", *opt.dt_s, "must be > 0 [s]");
  if (!opt.dt_s && !(opt.steps_per_tc > 0)) reject("--steps-per-tc", opt.steps_per_tc, "must be > 0");
  const double t_hertz = elastic_duration(c);
  const double dt = opt.dt_s ? *opt.dt_s : t_hertz / opt.steps_per_tc;
  const double v_n0 = impact_normal_speed(c), v_t0 = impact_tangential_speed(c);

  // Disc i starts 2.5 steps of flight above its partner, so the onset falls inside a step.
  const double gap = 2.5 * v_n0 * dt;
  std::vector<Disc> discs;
  PairList pairs;
  double y_i = 0;
  switch (c.partner) {
    case Partner::disc: y_i = c.radius_i_m + c.radius_j_m + gap; break;
    case Partner::flat_wall: y_i = c.radius_i_m + gap; break;
    case Partner::concave_wall: y_i = -(c.drum_radius_m - c.radius_i_m - gap); break;
  }
  discs.push_back(Disc{0, y_i, v_t0, -v_n0, c.omega0_rad_s, 0});
  if (c.partner == Partner::disc) {
    discs.push_back(Disc{0, 0, 0, 0, 0, 1});
    pairs.add(0, 1);
  } else {
    pairs.add(0, 1);  // wall 0 (index = number of discs + 0)
  }
  System sys(ForceKernel(collision_setup(c), case_species(c)), discs, pairs);
  auto integrator = make_integrator(opt.integrator, opt.integrator_options);

  const auto& props = sys.kernel().discs();
  const MechanicalEnergy e0 = sys.kernel().energy(sys.state().view(), sys.pairs(), sys.history());
  double px0, py0;
  linear_momentum(sys, px0, py0);
  const double l0 = angular_momentum(sys);
  const PairLaw& law = sys.kernel().law(sys.pairs(), 0);
  const double damping_ratio = law.eta_n / law.k_n;  // F_n = sqrt(xi) k_n (xi + ratio * xi_dot)

  auto sample = [&] {
    const PairKinematics k = sys.kernel().kinematics(sys.state().view(), sys.pairs(), 0, sys.time());
    return Sample{sys.time(), k.xi_m, k.vn_m_s, k.force_n};
  };
  const bool force_end = c.end == EndCriterion::force;
  std::optional<double> t_start, t_max, t_end;
  double xi_max = 0, xi_end = 0;
  Sample prev = sample();
  const std::uint64_t max_steps = static_cast<std::uint64_t>(std::ceil(100 * t_hertz / dt)) + 10;
  std::uint64_t steps = 0;
  try {
    while (true) {
      if (++steps > max_steps)
        throw InstabilityError("case " + c.id + ": the contact did not end within 100 t_c");
      integrator->advance(sys, dt);
      const Sample cur = sample();
      const Hermite hx{prev.t, cur.t - prev.t, prev.xi, cur.xi, prev.xi_dot, cur.xi_dot};
      auto at = [&](double s) { return prev.t + s * hx.h; };
      if (!t_start && prev.xi <= 0 && cur.xi > 0) t_start = at(bisect([&](double s) { return hx.value(s); }));
      if (t_start && !t_max && prev.xi_dot > 0 && cur.xi_dot <= 0) {
        const double s = bisect([&](double s) { return hx.rate(s); });
        t_max = at(s);
        xi_max = hx.value(s);
      }
      if (t_start && !t_end) {
        if (!force_end && prev.xi > 0 && cur.xi <= 0) {
          t_end = at(bisect([&](double s) { return hx.value(s); }));
        } else if (force_end && prev.force > 0 && !(cur.force > 0)) {
          // F_n = 0 at xi + (eta/k) xi_dot = 0 (Schwager & Pöschel 2008)
          const double s = bisect([&](double s) { return hx.value(s) + damping_ratio * hx.rate(s); });
          t_end = at(s);
          xi_end = std::max(hx.value(s), 0.0);
        }
      }
      prev = cur;
      const MechanicalEnergy e = sys.kernel().energy(sys.state().view(), sys.pairs(), sys.history());
      if (e.total() > 1.1 * e0.total())
        throw InstabilityError("t = " + std::to_string(sys.time()) + " s: the energy of disc 0 and its partner grew by " +
                               std::to_string(100 * (e.total() / e0.total() - 1)) + " %");
      if (t_end && cur.xi < 0) break;  // apart: every output is now final
    }
  } catch (const InstabilityError& e) {
    throw InstabilityError(std::string(e.what()) + " (case " + c.id + ", dt = " + std::to_string(dt) +
                           " s = " + std::to_string(dt / t_hertz) + " t_c)");
  }

  CollisionOutcome out;
  out.id = c.id;
  out.dt_s = dt;
  out.steps = steps;
  out.integrator = integrator->info();
  out.stats = integrator->stats();
  out.tangential = c.impact_angle_deg != 0 || c.omega0_rad_s != 0;
  out.published = c.published;
  const auto s = sys.state().view();
  out.measured["t_c"] = *t_end - *t_start;
  out.measured["xi_max"] = xi_max;
  out.measured["t_xi_max"] = *t_max - *t_start;
  out.measured["e_n"] = -prev.xi_dot / v_n0;
  out.measured["xi_end"] = xi_end;
  const double v_s0 = v_t0 + c.radius_i_m * c.omega0_rad_s;  // schema: v_s = v_x + r omega
  if (out.tangential) {
    double v_s = s.vx()[0] + props.radius_m[0] * s.spin()[0];
    if (c.partner == Partner::disc) v_s += -s.vx()[1] + props.radius_m[1] * s.spin()[1];
    out.measured["v_t_final"] = s.vx()[0];
    out.measured["omega_final"] = s.spin()[0];
    out.measured["v_s0"] = v_s0;
    out.measured["v_s_final"] = v_s;
    if (v_s0 != 0) out.measured["e_t"] = -v_s / v_s0;
  }

  // Reference: the independent high-accuracy solution, the closed forms and the series.
  const ReferenceInputs in = reference_inputs(c);
  const ReferenceResult ref = solve_reference_collision(in);
  out.reference["t_c"] = ref.t_c_s;
  out.reference["xi_max"] = ref.xi_max_m;
  out.reference["t_xi_max"] = ref.t_xi_max_s;
  out.reference["e_n"] = ref.e_n;
  out.reference["xi_end"] = ref.xi_end_m;
  out.reference["t_hertz_elastic"] = ref.elastic_duration_s;
  const double b = dimensionless_damping(in.m_eff_kg, in.k_n, in.eta_n, in.v_n0_m_s);
  out.reference["b"] = b;
  out.reference["e_n_series"] = restitution_series(b, c.end);
  if (c.dissipation_a_s == 0)  // elastic closed form, PHYSICS.md §2
    out.reference["xi_max_hertz"] = std::pow(1.25 * in.m_eff_kg * v_n0 * v_n0 / in.k_n, 0.4);
  if (out.tangential) {
    out.reference["v_t_final"] = v_t0 + ref.tangential_impulse_Ns * props.inv_mass[0];
    out.reference["omega_final"] = c.omega0_rad_s + props.radius_m[0] * ref.tangential_impulse_Ns * props.inv_inertia[0];
    out.reference["v_s0"] = v_s0;
    out.reference["v_s_final"] = ref.v_s_final_m_s;
    if (v_s0 != 0) out.reference["e_t"] = -ref.v_s_final_m_s / v_s0;
  }

  // Energy budget (no gravity, walls at rest): kinetic + elastic + dissipated = initial kinetic.
  const MechanicalEnergy e1 = sys.kernel().energy(s, sys.pairs(), sys.history());
  const EnergyLedger& led = sys.ledger();
  out.energy.initial_kinetic_J = e0.kinetic_J;
  out.energy.final_kinetic_J = e1.kinetic_J;
  out.energy.final_elastic_J = e1.normal_elastic_J + e1.tangential_elastic_J;
  out.energy.damping_J = led.damping_J;
  out.energy.friction_J = led.friction_J;
  out.energy.residual_J = e1.total() + led.damping_J + led.friction_J - led.wall_work_J - e0.total();
  out.energy.residual_relative = out.energy.residual_J / e0.kinetic_J;
  if (c.partner == Partner::disc) {
    double px1, py1;
    linear_momentum(sys, px1, py1);
    out.linear_momentum_error = std::hypot(px1 - px0, py1 - py0) / std::hypot(px0, py0);
    const double scale = props.mass_kg[0] * c.impact_speed_m_s * (c.radius_i_m + c.radius_j_m);
    out.angular_momentum_error = std::abs(angular_momentum(sys) - l0) / scale;
  }
  return out;
}

}  // namespace drumdem::verification
