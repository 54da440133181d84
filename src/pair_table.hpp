#pragma once
// The contact law's constants of every species pair, computed once per scene, not per contact;
// each wall is an extra column of the table.
#include <cstddef>
#include <vector>

#include "src/model.hpp"

namespace drumdem {

// What the pair evaluator (src/pair_evaluator.hpp) needs of a pair besides its state. The
// effective radius enters through k_n only (a wall of another shape is another k_n).
struct PairLaw {
  double k_n = 0;        // Hertz stiffness [N/m^1.5]
  double eta_n = 0;      // damping [N s/m^1.5], 1.5 A k_n
  double m_eff_kg = 0;   // reduced mass (wall: m_i)
  double kt_factor = 0;  // k_t = kt_factor * v_n0^(2/5)  [N/m per (m/s)^0.4]
  double mu = 0;         // Coulomb friction coefficient (the one copy the kernel reads)
  double inv_r_min = 0;  // 1 / the smaller disc radius of the pair (a wall pair: 1 / r_i) [1/m]
};

class PairTable {
 public:
  PairTable() = default;
  // Disc–disc laws for every species pair, and a column per wall (shape, radius, material).
  PairTable(const std::vector<Material>& materials, const std::vector<Species>& species, double thickness_m,
            const ContactSettings& contact, const std::vector<FlatWall>& flat_walls,
            const std::vector<DrumWall>& drums);
  const PairLaw& disc(std::size_t si, std::size_t sj) const { return laws_[si * columns_ + sj]; }
  const PairLaw& wall(std::size_t si, std::size_t wall) const { return laws_[si * columns_ + species_ + wall]; }
  std::size_t species() const { return species_; }
  // The raw table for the kernel's pair loop: law of (si, column c) at laws()[si * columns() + c].
  const PairLaw* laws() const { return laws_.data(); }
  std::size_t columns() const { return columns_; }

 private:
  std::size_t species_ = 0, columns_ = 0;
  std::vector<PairLaw> laws_;
};

// m = rho pi r^2 delta, I = m r^2 / 2: a quasi-2D disc of thickness delta (docs/model.md "Bodies").
double disc_mass(const Species&, double thickness_m);
double disc_inertia(const Species&, double thickness_m);

// The partner radius R_j of a drum wall in R_eff = R_i R_j/(R_i + R_j) (docs/model.md "Bodies"):
// -R_drum for the concave wall, +R_drum for the wall as a particle (WallGeometry).
double drum_partner_radius(const DrumWall& drum);

// A in the pair: the mean of the two materials' A (one material: that A). Documented in docs/model.md.
double pair_dissipation(const Material& a, const Material& b);

}  // namespace drumdem
