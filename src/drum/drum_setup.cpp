#include "src/drum/drum_setup.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "src/calibration.hpp"
#include "src/contact_law.hpp"
#include "src/drum/derived_checks.hpp"
#include "src/error.hpp"
#include "src/packing.hpp"
#include "src/pair_table.hpp"

namespace drumdem::drum {

double drum_radius_m(const Scene& s) { return 0.5 * s.drum.diameter_m; }

double drum_omega_rad_s(const Scene& s) {
  const double w = s.drum.rotation_rpm * 2.0 * std::numbers::pi / 60.0;
  return s.drum.clockwise ? -w : w;
}

namespace {
std::size_t material_index(const Scene& s, const std::string& name, const std::string& key) {
  for (std::size_t m = 0; m < s.materials.size(); ++m)
    if (s.materials[m].name == name) return m;
  reject(key, "\"" + name + "\"", "must name a material of [[materials]]");
}

// A of a material given by restitution (docs/scenes.md [[materials]]): the restitution of two
// equal discs of the smallest species made of it meeting head-on at restitution_speed_m_s
// (the default: two small discs meeting head-on at 1 m/s rebound with 0.9), solved by the
// model's calibration (src/calibration.hpp).
double solve_a(const Scene& s, std::size_t material) {
  const MaterialSpec& m = s.materials[material];
  const SpeciesSpec* smallest = nullptr;
  for (const SpeciesSpec& sp : s.species)
    if (sp.material == m.name && (!smallest || sp.radius_m < smallest->radius_m)) smallest = &sp;
  if (!smallest)
    smallest = &*std::min_element(s.species.begin(), s.species.end(),
                                  [](const auto& a, const auto& b) { return a.radius_m < b.radius_m; });
  const double y = contact::plane_modulus(m.youngs_modulus_pa, m.poisson_ratio);
  const double k_n = contact::hertz_stiffness(y, y, contact::effective_radius(smallest->radius_m, smallest->radius_m));
  const double mass =
      smallest->density_kg_m3 * std::numbers::pi * smallest->radius_m * smallest->radius_m * s.drum.thickness_m;
  try {
    return calibration::dissipation_for_restitution_s(0.5 * mass, k_n, m.restitution_speed_m_s, *m.restitution,
                                                      s.contact.end);
  } catch (const std::exception& e) {  // a restitution beyond the calibration's range, an overflow
    reject("materials[" + std::to_string(material) + "].restitution", *m.restitution,
           std::string("cannot be calibrated: ") + e.what());
  }
}
}  // namespace

KernelSetup kernel_setup(const Scene& s) {
  check_species_masses(s);  // the masses and stiffnesses the calibration below divides by
  KernelSetup k;
  k.thickness_m = s.drum.thickness_m;
  for (const MaterialSpec& m : s.materials)
    k.materials.push_back(Material{m.name, m.youngs_modulus_pa, m.poisson_ratio, 0});
  for (std::size_t i = 0; i < s.species.size(); ++i) {
    const SpeciesSpec& sp = s.species[i];
    k.species.push_back(Species{sp.name, sp.radius_m, sp.density_kg_m3,
                                material_index(s, sp.material, "species[" + std::to_string(i) + "].material")});
  }
  k.contact = s.contact;
  DrumWall wall;
  wall.radius_m = drum_radius_m(s);
  wall.material = material_index(s, s.drum.wall_material, "drum.wall_material");
  wall.geometry = s.drum.wall_geometry;
  wall.friction_mu = s.drum.wall_friction_mu;
  wall.omega_rad_s = 0;  // at rest while the fill settles; the run starts the spin-up
  k.drums.push_back(wall);
  k.gravity_y_m_s2 = -s.gravity_m_s2;
  check_pair_laws(s, k, /*damping=*/false);
  for (std::size_t i = 0; i < s.materials.size(); ++i) {
    const MaterialSpec& m = s.materials[i];
    k.materials[i].dissipation_a_s = m.dissipation_a_s ? *m.dissipation_a_s : solve_a(s, i);
  }
  return k;
}

double fill_area_m2(const Scene& s) {
  // circular segment of height h = f D below the chord (f > 0.5 includes the centre)
  return circular_segment_area_m2(drum_radius_m(s), s.fill.height_fraction * s.drum.diameter_m);
}

double fill_disc_count(const Scene& s, std::size_t species) {
  const SpeciesSpec& sp = s.species[species];
  return sp.volume_fraction * (s.fill.packing_fraction * fill_area_m2(s)) /
         (std::numbers::pi * sp.radius_m * sp.radius_m);
}

std::vector<std::size_t> disc_counts(const Scene& s) {
  std::vector<std::size_t> n;
  for (std::size_t k = 0; k < s.species.size(); ++k)
    n.push_back(static_cast<std::size_t>(std::llround(fill_disc_count(s, k))));
  return n;
}

std::vector<Disc> initial_placement(const Scene& s, const std::vector<std::size_t>& counts) {
  std::vector<Species> species;
  for (const SpeciesSpec& sp : s.species) species.push_back(Species{sp.name, sp.radius_m, sp.density_kg_m3, 0});
  std::vector<Disc> discs = discs_in_rows_in_circle(species, counts, drum_radius_m(s), s.fill.seed);
  std::size_t wanted = 0;
  for (const std::size_t c : counts) wanted += c;
  // the rows' last few, if any, into the holes between them (a fill the rows hold is untouched)
  if (discs.size() < wanted)
    discs = add_discs_in_holes(std::move(discs), species, counts, drum_radius_m(s), s.fill.seed);
  if (discs.size() < wanted) {
    std::ostringstream os;
    os << "the fill cannot fit: " << wanted << " discs are needed but only " << discs.size()
       << " could be placed overlap-free in the drum; allowed: a smaller fill.height_fraction or packing_fraction";
    reject("fill.packing_fraction", s.fill.packing_fraction, os.str());
  }
  return discs;
}

double smallest_contact_time_s(const Scene& s, const KernelSetup& k) {
  check_pair_laws(s, k, /*damping=*/true);
  const PairTable t(k.materials, k.species, k.thickness_m, k.contact, k.flat_walls, k.drums);
  double tc = std::numeric_limits<double>::infinity();
  const double v = s.time_step.tc_impact_speed_m_s;
  for (std::size_t a = 0; a < k.species.size(); ++a) {
    for (std::size_t b = 0; b < k.species.size(); ++b)
      tc = std::min(
          tc, contact::hertz_duration(contact::kHertzDurationConstant, t.disc(a, b).m_eff_kg, t.disc(a, b).k_n, v));
    tc = std::min(tc,
                  contact::hertz_duration(contact::kHertzDurationConstant, t.wall(a, 0).m_eff_kg, t.wall(a, 0).k_n, v));
  }
  return tc;
}

double time_step_s(const Scene& s, const KernelSetup& k) {
  if (s.time_step.dt_s) return *s.time_step.dt_s;
  return s.time_step.fraction_of_tc * smallest_contact_time_s(s, k);
}

}  // namespace drumdem::drum
