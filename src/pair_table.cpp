#include "src/pair_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "src/contact_law.hpp"

namespace drumdem {

double disc_mass(const Species& s, double thickness_m) {
  return s.density_kg_m3 * std::numbers::pi * s.radius_m * s.radius_m * thickness_m;
}
double disc_inertia(const Species& s, double thickness_m) {
  return 0.5 * disc_mass(s, thickness_m) * s.radius_m * s.radius_m;
}
double pair_dissipation(const Material& a, const Material& b) { return 0.5 * (a.dissipation_a_s + b.dissipation_a_s); }

double drum_partner_radius(const DrumWall& drum) {
  return drum.geometry == WallGeometry::concave ? -drum.radius_m : drum.radius_m;
}

namespace {
PairLaw make_law(const Material& mi, const Material& mj, double r_i, double r_j, double m_i, double m_j,
                 const ContactSettings& c) {
  using namespace contact;
  PairLaw law;
  law.k_n = hertz_stiffness(plane_modulus(mi.youngs_modulus_pa, mi.poisson_ratio),
                            plane_modulus(mj.youngs_modulus_pa, mj.poisson_ratio), effective_radius(r_i, r_j));
  law.eta_n = damping_coefficient(pair_dissipation(mi, mj), law.k_n);
  law.m_eff_kg = effective_mass(m_i, m_j);
  law.kt_factor = tangential_factor(c.c_tn, law.m_eff_kg, law.k_n);
  law.mu = c.friction_mu;
  law.inv_r_min = 1.0 / (r_j > 0 ? std::min(r_i, r_j) : r_i);  // walls have r_j = inf or -+R_drum
  return law;
}
}  // namespace

PairTable::PairTable(const std::vector<Material>& materials, const std::vector<Species>& species, double thickness_m,
                     const ContactSettings& contact, const std::vector<FlatWall>& flat_walls,
                     const std::vector<DrumWall>& drums)
    : species_(species.size()), columns_(species.size() + flat_walls.size() + drums.size()) {
  const double inf = std::numeric_limits<double>::infinity();
  laws_.resize(species_ * columns_);
  for (std::size_t a = 0; a < species_; ++a) {
    const Species& si = species[a];
    const double m_i = disc_mass(si, thickness_m);
    std::size_t col = 0;
    for (const Species& sj : species)
      laws_[a * columns_ + col++] = make_law(materials[si.material], materials[sj.material], si.radius_m, sj.radius_m,
                                             m_i, disc_mass(sj, thickness_m), contact);
    for (const FlatWall& flat : flat_walls)  // flat wall: R_j = inf, m_j = inf
      laws_[a * columns_ + col++] =
          make_law(materials[si.material], materials[flat.material], si.radius_m, inf, m_i, inf, contact);
    for (const DrumWall& drum : drums) {  // concave wall: R_j = -R_drum; as a particle: R_j = +R_drum; m_j = inf
      PairLaw& law = laws_[a * columns_ + col++];
      law = make_law(materials[si.material], materials[drum.material], si.radius_m, drum_partner_radius(drum), m_i, inf,
                     contact);
      law.mu = drum.friction_mu.value_or(contact.friction_mu);
    }
  }
}

}  // namespace drumdem
