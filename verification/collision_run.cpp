// The simulated collision of a case (verification/collision_run.hpp): two bodies through the force
// kernel and an integrator, with the contact's start, maximum and end located inside steps.
#include "verification/collision_run.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <vector>

#include "src/error.hpp"
#include "src/system.hpp"

namespace drumdem::verification {

namespace {
// Four significant digits: std::to_string's fixed six decimals print a 1e-7 s step as 0.000000.
std::string significant(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// Cubic Hermite interpolant of xi over one step, from xi and d(xi)/dt at both ends.
struct Hermite {
  double t0, h, p0, p1, m0, m1;
  double value(double s) const {
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * h * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * h * m1;
  }
  double rate(double s) const {  // d(xi)/dt
    const double s2 = s * s;
    return ((6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * h * m0 + (-6 * s2 + 6 * s) * p1 +
            (3 * s2 - 2 * s) * h * m1) /
           h;
  }
};

// Root of f on [0, 1] where f(0) and f(1) differ in sign, by bisection to round-off.
double bisect(const std::function<double(double)>& f) {
  double a = 0, b = 1, fa = f(a);
  for (int k = 0; k < 80 && b - a > 1e-16; ++k) {
    const double m = 0.5 * (a + b), fm = f(m);
    if ((fm > 0) == (fa > 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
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

// The touch state of the case, moved back by a free flight of duration t_back (spins constant,
// partner at rest): the run reaches the touch exactly at t = 0 (collision_run.hpp).
std::vector<Disc> start_discs(const CollisionCase& c, double t_back) {
  const double a = c.impact_angle_deg * std::numbers::pi / 180.0;
  const double vx = c.impact_speed_m_s * std::sin(a), vy = -c.impact_speed_m_s * std::cos(a);
  double y_touch = 0;
  switch (c.partner) {
    case Partner::disc:
      y_touch = c.radius_i_m + c.radius_j_m;
      break;
    case Partner::flat_wall:
      y_touch = c.radius_i_m;
      break;
    case Partner::concave_wall:
      y_touch = -(c.drum_radius_m - c.radius_i_m);
      break;
  }
  std::vector<Disc> discs{Disc{-vx * t_back, y_touch - vy * t_back, vx, vy, c.omega0_rad_s, 0}};
  if (c.partner == Partner::disc) discs.push_back(Disc{0, 0, 0, 0, c.omega0_j_rad_s, 1});
  return discs;
}

// The contact's frame at the end of the contact, from the state after it: the bodies are in free
// flight since the end (no force once xi <= 0, or once F_n = 0 under the force criterion), so the
// positions at t_end follow back along straight lines. n from the partner to disc i, t = z x n.
struct EndFrame {
  double nx, ny, tx, ty;
};
EndFrame end_frame(const CollisionCase& c, const System& sys, double t_end) {
  const auto s = sys.state().view();
  const double back = sys.time() - t_end;
  double rx = s.x()[0] - s.vx()[0] * back, ry = s.y()[0] - s.vy()[0] * back;
  EndFrame f{0, 1, -1, 0};
  if (c.partner == Partner::flat_wall) return f;
  if (c.partner == Partner::disc) {
    rx -= s.x()[1] - s.vx()[1] * back;
    ry -= s.y()[1] - s.vy()[1] * back;
  } else {  // concave wall: n points from the wall to the drum centre
    rx = -rx;
    ry = -ry;
  }
  const double len = std::hypot(rx, ry);
  f.nx = rx / len;
  f.ny = ry / len;
  f.tx = -f.ny;
  f.ty = f.nx;
  return f;
}

}  // namespace

CollisionOutcome simulate_collision(const CollisionCase& c, const CollisionOptions& opt) {
  // At most kMaxStepsPerTc steps a contact and kMaxFlightSteps before it: beyond any measurement's
  // need, and within what the step count (100 t_c at most) can hold.
  constexpr double kMaxStepsPerTc = 1e7, kMaxFlightSteps = 1e6;
  if (opt.dt_s && !(*opt.dt_s > 0 && std::isfinite(*opt.dt_s)))
    reject("--dt", *opt.dt_s, "must be a finite number > 0 [s]");
  if (!opt.dt_s && !(opt.steps_per_tc > 0 && opt.steps_per_tc <= kMaxStepsPerTc))
    reject("--steps-per-tc", opt.steps_per_tc, "must lie in (0, " + std::to_string(int(kMaxStepsPerTc)) + "]");
  if (!(opt.flight_steps >= 0 && opt.flight_steps <= kMaxFlightSteps))
    reject("--flight-steps", opt.flight_steps, "must lie in [0, " + std::to_string(int(kMaxFlightSteps)) + "]");
  const double t_hertz = elastic_duration(c);
  if (!(t_hertz > 0 && std::isfinite(t_hertz)))
    reject("case " + c.id + ": its elastic contact time", t_hertz,
           "must be a finite number > 0 [s]: the case's radii, densities, moduli, thickness and impact speed give "
           "none (a value beyond a double's range on the way)");
  const double dt = opt.dt_s ? *opt.dt_s : t_hertz / opt.steps_per_tc;
  if (opt.dt_s && !(t_hertz / dt <= kMaxStepsPerTc))
    reject("--dt", dt, "must be at least t_c / 1e7 = " + significant(t_hertz / kMaxStepsPerTc) + " s for case " + c.id);
  const double v_n0 = c.impact_speed_m_s * std::cos(c.impact_angle_deg * std::numbers::pi / 180.0);

  const double t0 = -opt.flight_steps * dt;
  PairList pairs;
  pairs.add(0, 1);  // disc 1, or wall 0 (index = number of discs + 0)
  System sys(ForceKernel(collision_setup(c),
                         c.partner == Partner::disc ? std::vector<std::uint32_t>{0, 1} : std::vector<std::uint32_t>{0}),
             start_discs(c, -t0), pairs, t0);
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
  // The touch is at t = 0 by construction; like the end, the start is located on the interpolant
  // of the sampled xi(t) (as it always was), so that t_c is the difference of two like estimates.
  // A run started at the touch with a round-off overlap starts there.
  if (prev.xi > 0) t_start = prev.t;
  const std::uint64_t max_steps = static_cast<std::uint64_t>(std::ceil(100 * t_hertz / dt + opt.flight_steps)) + 10;
  std::uint64_t steps = 0;
  try {
    while (true) {
      if (++steps > max_steps) throw InstabilityError("case " + c.id + ": the contact did not end within 100 t_c");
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
      // Instability: energy that the budget (dissipation, wall work) does not account for.
      const MechanicalEnergy e = sys.kernel().energy(sys.state().view(), sys.pairs(), sys.history());
      const EnergyLedger& led = sys.ledger();
      const double unaccounted = e.total() + led.damping_J + led.friction_J - led.wall_work_J - e0.total();
      if (unaccounted > 0.1 * e0.total())
        throw InstabilityError("t = " + significant(sys.time()) + " s: the energy of disc 0 and its partner grew by " +
                               std::to_string(100 * unaccounted / e0.total()) + " % beyond the wall's work");
      if (t_end && cur.xi < 0) break;  // apart: every output is now final
    }
  } catch (const InstabilityError& e) {
    throw InstabilityError(std::string(e.what()) + " (case " + c.id + ", dt = " + significant(dt) +
                           " s = " + significant(dt / t_hertz) + " t_c)");
  }

  CollisionOutcome out;
  out.id = c.id;
  out.dt_s = dt;
  out.steps = steps;
  out.integrator = integrator->info();
  out.stats = integrator->stats();
  out.tangential = c.impact_angle_deg != 0 || c.omega0_rad_s != 0 || c.omega0_j_rad_s != 0 || c.drum_omega_rad_s != 0;
  out.tangential_law = c.tangential_law;
  out.wall_geometry = c.wall_geometry;
  out.published = c.published;
  const auto s = sys.state().view();
  auto& m = out.measured;
  m["t_c"] = *t_end - *t_start;
  m["t_start"] = *t_start;  // exactly 0 in the simulated flight: the interpolant's error
  m["xi_max"] = xi_max;
  m["t_xi_max"] = *t_max - *t_start;
  m["xi_end"] = xi_end;
  // Velocities and slip along the line of centres at the end (free flight since, EndFrame) and at
  // the touch (n = +y, t = -x).
  const EndFrame f = end_frame(c, sys, *t_end);
  const bool disc = c.partner == Partner::disc;
  const double ux = s.vx()[0] - (disc ? s.vx()[1] : 0.0), uy = s.vy()[0] - (disc ? s.vy()[1] : 0.0);
  m["e_n"] = (ux * f.nx + uy * f.ny) / v_n0;  // -V_n(end) / V_n(start), V_n = -u.n
  const double wall_speed = c.partner == Partner::concave_wall ? c.drum_radius_m * c.drum_omega_rad_s : 0.0;
  const double spin_i = props.radius_m[0] * s.spin()[0] + (disc ? props.radius_m[1] * s.spin()[1] : 0.0);
  const double slip_end = ux * f.tx + uy * f.ty - spin_i + wall_speed;  // along t (docs/model.md)
  const double v_x0 = c.impact_speed_m_s * std::sin(c.impact_angle_deg * std::numbers::pi / 180.0);
  const double slip_start =
      -v_x0 - c.radius_i_m * c.omega0_rad_s - (disc ? c.radius_j_m * c.omega0_j_rad_s : 0.0) + wall_speed;
  m["v_i_final_x"] = s.vx()[0];
  m["v_i_final_y"] = s.vy()[0];
  m["omega_i_final"] = s.spin()[0];
  if (disc) {
    m["v_j_final_x"] = s.vx()[1];
    m["v_j_final_y"] = s.vy()[1];
    m["omega_j_final"] = s.spin()[1];
  }
  m["line_of_centres_turn_rad"] = std::atan2(-f.nx, f.ny);  // n at the touch is +y
  if (c.partner == Partner::concave_wall) m["wall_work_J"] = sys.ledger().wall_work_J;
  if (out.tangential) {
    m["v_s0"] = -slip_start;  // along -t: the fixed-normal schema's +x
    m["v_s_final"] = -slip_end;
    if (slip_start != 0) m["e_t"] = -slip_end / slip_start;
    m["v_t_final"] = s.vx()[0];
    m["omega_final"] = s.spin()[0];
  }

  // Energy budget (no gravity): kinetic + elastic + dissipated - wall work = initial kinetic.
  const MechanicalEnergy e1 = sys.kernel().energy(s, sys.pairs(), sys.history());
  const EnergyLedger& led = sys.ledger();
  out.energy.initial_kinetic_J = e0.kinetic_J;
  out.energy.final_kinetic_J = e1.kinetic_J;
  out.energy.final_elastic_J = e1.normal_elastic_J + e1.tangential_elastic_J;
  out.energy.damping_J = led.damping_J;
  out.energy.friction_J = led.friction_J;
  out.energy.wall_work_J = led.wall_work_J;
  out.energy.residual_J = e1.total() + led.damping_J + led.friction_J - led.wall_work_J - e0.total();
  out.energy.residual_relative = out.energy.residual_J / e0.kinetic_J;
  if (disc) {
    double px1, py1;
    linear_momentum(sys, px1, py1);
    out.linear_momentum_error = std::hypot(px1 - px0, py1 - py0) / std::hypot(px0, py0);
    const double scale = props.mass_kg[0] * c.impact_speed_m_s * (c.radius_i_m + c.radius_j_m);
    out.angular_momentum_error = std::abs(angular_momentum(sys) - l0) / scale;
  }
  return out;
}

}  // namespace drumdem::verification
