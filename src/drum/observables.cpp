#include "src/drum/observables.hpp"

#include <cmath>
#include <ostream>

#include "src/contact_law.hpp"

namespace drumdem::drum {

double segregation_index(double h_b_m, double h_s_m) { return 2.0 * (h_b_m - h_s_m) / (h_b_m + h_s_m); }

EnergySample energy_sample(const System& sys) {
  const MechanicalEnergy e = sys.kernel().energy(sys.state().view(), sys.pairs(), sys.history());
  const EnergyLedger& l = sys.ledger();
  return {e.kinetic_J, e.gravitational_J, e.normal_elastic_J + e.tangential_elastic_J,
          l.damping_J, l.friction_J,      l.wall_work_J};
}

bool moves_with_drum(const DrumWall& wall, double t_s, double x_m, double y_m, double vx_m_s, double vy_m_s) {
  const double omega = wall.omega_at(t_s), wall_speed = std::abs(omega) * wall.radius_m;
  if (!(wall_speed > 0)) return false;
  // Omega x (r - c) with Omega along z: (-Omega ry, Omega rx)
  const double rx = x_m - wall.cx_m, ry = y_m - wall.cy_m;
  const double dvx = vx_m_s + omega * ry, dvy = vy_m_s - omega * rx;
  return std::hypot(dvx, dvy) < with_drum_speed_fraction * wall_speed;
}

Observables observe(const System& sys, double rotations) {
  const ForceKernel& k = sys.kernel();
  const DiscProperties& d = k.discs();
  const DrumWall& wall = k.setup().drums.at(0);
  const auto s = sys.state().view();
  Observables o;
  o.t_s = sys.time();
  o.rotations = rotations;
  o.species.resize(k.setup().species.size());
  o.with_drum = 0;
  std::vector<std::uint8_t> touching(d.size(), 0);
  const PairList& pairs = sys.pairs();
  const ContactHistory& h = sys.history();
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    if (!h.touching[p]) continue;
    ++o.contacts;
    touching[pairs.i[p]] = 1;
    if (pairs.j[p] < d.size()) {
      touching[pairs.j[p]] = 1;
      continue;
    }
    // torque on the wall about its centre: R F_t (F_t on the disc along t = z x n)
    const PairKinematics kin = k.kinematics(s, pairs, p, sys.time());
    const PairLaw& law = k.law(pairs, p);
    o.wall_torque_N_m += wall.radius_m * contact::tangential_force(h.k_t[p], s.zeta()[p], law.mu, kin.force_n);
  }
  for (std::size_t i = 0; i < d.size(); ++i) {
    SpeciesObservables& sp = o.species[d.species[i]];
    const double rx = s.x()[i] - wall.cx_m, ry = s.y()[i] - wall.cy_m, rho2 = rx * rx + ry * ry;
    ++sp.count;
    sp.h_m += wall.radius_m - std::sqrt(rho2);
    sp.spin_rad_s += s.spin()[i];
    if (rho2 > 0) sp.orbital_rad_s += (rx * s.vy()[i] - ry * s.vx()[i]) / rho2;
    sp.kinetic_J += 0.5 * d.mass_kg[i] * (s.vx()[i] * s.vx()[i] + s.vy()[i] * s.vy()[i]) +
                    0.5 * d.inertia_kg_m2[i] * s.spin()[i] * s.spin()[i];
    o.free_flight += touching[i] ? 0 : 1;
    *o.with_drum += moves_with_drum(wall, o.t_s, s.x()[i], s.y()[i], s.vx()[i], s.vy()[i]) ? 1 : 0;
  }
  for (SpeciesObservables& sp : o.species)
    if (sp.count) {
      sp.h_m /= static_cast<double>(sp.count);
      sp.spin_rad_s /= static_cast<double>(sp.count);
      sp.orbital_rad_s /= static_cast<double>(sp.count);
    }
  if (o.species.size() >= 2) o.chi = segregation_index(o.species[0].h_m, o.species[1].h_m);
  o.max_overlap_fraction = sys.last_commit().max_overlap_fraction;
  o.energy = energy_sample(sys);
  return o;
}

void write_csv_header(std::ostream& os, const std::vector<std::string>& names) {
  os << "t_s,rotations,chi";
  for (const std::string& n : names)
    os << ",count_" << n << ",h_" << n << "_m,omega_" << n << "_rad_s,orbital_" << n << "_rad_s,ke_" << n << "_J";
  os << ",max_overlap_fraction,wall_torque_N_m,free_flight,with_drum,contacts"
     << ",kinetic_J,gravitational_J,elastic_J,damping_J,friction_J,wall_work_J,energy_residual_J"
     << ",wall_work_since_start_J,energy_residual_over_wall_work\n";
}

void write_csv_row(std::ostream& os, const Observables& o) {
  const auto prec = os.precision(10);
  os << o.t_s << ',' << o.rotations << ',' << o.chi;
  for (const SpeciesObservables& sp : o.species)
    os << ',' << sp.count << ',' << sp.h_m << ',' << sp.spin_rad_s << ',' << sp.orbital_rad_s << ',' << sp.kinetic_J;
  os << ',' << o.max_overlap_fraction << ',' << o.wall_torque_N_m << ',' << o.free_flight << ',';
  if (o.with_drum)
    os << *o.with_drum;
  else
    os << "nan";  // not recorded
  os << ',' << o.contacts;
  const EnergySample& e = o.energy;
  os.precision(17);  // the residual is a small difference of these: every digit
  os << ',' << e.kinetic_J << ',' << e.gravitational_J << ',' << e.elastic_J << ',' << e.damping_J << ','
     << e.friction_J << ',' << e.wall_work_J << ',' << o.energy_residual_J << ',' << o.wall_work_since_start_J;
  os.precision(10);
  // 0 at the first sample, where both are 0
  os << ',' << (o.wall_work_since_start_J != 0 ? o.energy_residual_J / o.wall_work_since_start_J : 0.0) << '\n';
  os.precision(prec);
}

}  // namespace drumdem::drum
