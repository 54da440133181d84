// The momentum budget of a colliding cloud (verification/momentum_cloud.hpp).
#include "verification/momentum_cloud.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "integrators/integrator.hpp"
#include "src/contact_law.hpp"
#include "src/neighbours.hpp"
#include "src/system.hpp"
#include "verification/many_disc.hpp"

namespace drumdem::verification {
namespace {

struct Momenta {
  double px = 0, py = 0, l = 0, p_scale = 0, l_scale = 0;
  double l_rounding = 0;  // sum m|x||v| + I|omega|: what a rounding of x, v or omega changes L by, over eps
};

Momenta momenta(const System& sys) {
  const auto s = sys.state().view();
  const auto& d = sys.kernel().discs();
  Momenta m;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double mi = d.mass_kg[i], vx = s.vx()[i], vy = s.vy()[i];
    const double orbital = mi * (s.x()[i] * vy - s.y()[i] * vx), spin = d.inertia_kg_m2[i] * s.spin()[i];
    m.px += mi * vx;
    m.py += mi * vy;
    m.l += orbital + spin;
    m.p_scale += mi * std::hypot(vx, vy);
    m.l_scale += std::abs(orbital) + std::abs(spin);
    m.l_rounding += mi * std::hypot(s.x()[i], s.y()[i]) * std::hypot(vx, vy) + std::abs(spin);
  }
  return m;
}

// Sum over touching pairs of u F_t (signed) and u |F_t|: the torque the lever arms leave unbalanced,
// -u F_t per contact, u = dist - arm_i - arm_j: xi with the radius arm, 0 with the contact-point
// arm (momentum_cloud.hpp). Only discs here: no wall contact.
struct TorqueSums {
  double signed_Nm = 0, absolute_Nm = 0;
  std::size_t contacts = 0;
};

TorqueSums torque_sums(const System& sys) {
  TorqueSums t;
  const auto s = sys.state().view();
  const auto& h = sys.history();
  const double mu = sys.kernel().setup().contact.friction_mu;
  const bool radius_arm = sys.kernel().setup().contact.lever_arm == LeverArm::radius;
  for (std::size_t p = 0; p < sys.pairs().size(); ++p) {
    if (!h.touching[p]) continue;
    const PairKinematics k = sys.kernel().kinematics(s, sys.pairs(), p, sys.time());
    if (!(k.xi_m > 0)) continue;
    const double ft = contact::tangential_force(h.k_t[p], s.zeta()[p], mu, k.force_n);
    const double u_m = radius_arm ? k.xi_m : 0.0;
    t.signed_Nm += u_m * ft;
    t.absolute_Nm += u_m * std::abs(ft);
    ++t.contacts;
  }
  return t;
}

}  // namespace

CloudResult run_momentum_cloud(const CloudOptions& o) {
  ManyDiscScene gas = granular_gas(o.discs, o.seed, o.area_fraction);
  gas.setup.drums.clear();  // no wall, no gravity (granular_gas has none)
  gas.setup.contact.lever_arm = o.lever_arm;
  std::vector<std::uint32_t> species;
  for (Disc& d : gas.discs) {
    species.push_back(static_cast<std::uint32_t>(d.species));
    d.vx_m_s = o.thermal_speed_m_s * d.vx_m_s - o.converging_rate_per_s * d.x_m;
    d.vy_m_s = o.thermal_speed_m_s * d.vy_m_s - o.converging_rate_per_s * d.y_m;
  }
  System sys(ForceKernel(gas.setup, species), gas.discs, PairList{});
  NeighbourList nl(gas.skin_m);
  maintain_neighbours(sys, nl);
  auto integrator = make_integrator(o.integrator);

  CloudResult r;
  r.discs = o.discs;
  r.dt_s = gas.contact_time_s / o.steps_per_tc;
  const Momenta m0 = momenta(sys);
  r.momentum_scale_Ns = m0.p_scale;
  r.angular_scale_Js = m0.l_scale;
  r.angular_rounding_scale_Js = m0.l_rounding;
  TorqueSums before = torque_sums(sys);
  const auto steps = static_cast<std::uint64_t>(std::llround(o.duration_tc * o.steps_per_tc));
  for (std::uint64_t k = 0; k < steps; ++k) {
    integrator->advance(sys, r.dt_s);
    maintain_neighbours(sys, nl);
    r.max_overlap_fraction = std::max(r.max_overlap_fraction, sys.last_commit().max_overlap_fraction);
    const TorqueSums after = torque_sums(sys);
    r.torque_integral_Js -= 0.5 * r.dt_s * (before.signed_Nm + after.signed_Nm);
    r.torque_bound_Js += 0.5 * r.dt_s * (before.absolute_Nm + after.absolute_Nm);
    r.contact_steps += static_cast<double>(after.contacts);
    before = after;
  }
  r.steps = steps;
  r.t_end_s = sys.time();
  r.collisions_estimate = r.contact_steps / o.steps_per_tc;
  const Momenta m1 = momenta(sys);
  r.linear_change_Ns = std::hypot(m1.px - m0.px, m1.py - m0.py);
  constexpr double eps = std::numeric_limits<double>::epsilon();
  // Each step rounds every disc's velocity update (and the split of each pair force into two
  // accelerations) once or twice: at most ~4 eps sum m|v| per step; the two sums of P add 2 n eps.
  r.linear_bound_Ns = (4.0 * static_cast<double>(steps) + 2.0 * static_cast<double>(o.discs)) * eps * m0.p_scale;
  r.angular_change_Js = m1.l - m0.l;
  // L = sum m (x v_y - y v_x) + I omega: each step rounds every position, velocity and spin update
  // once or twice, each rounding moving L_i by up to eps (m|x||v| + I|omega|) (not |x x v|: in the
  // collapsing cloud x and v are nearly parallel), at most ~8 eps of that sum per step; the two sums
  // of L add 4 n eps (the count for P, doubled for the product of two rounded factors).
  r.angular_round_off_Js =
      (8.0 * static_cast<double>(steps) + 4.0 * static_cast<double>(o.discs)) * eps * m0.l_rounding;
  return r;
}

}  // namespace drumdem::verification
