#include "src/drum/drum_setup.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "src/contact_law.hpp"
#include "src/error.hpp"
#include "src/pair_table.hpp"
#include "verification/reference_solver.hpp"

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

// A of a material given by restitution: the reference e_n of two equal discs of the smallest
// species made of it (PHYSICS.md §11: "two small discs meeting head-on at 1 m/s rebound with 0.9").
double solve_a(const Scene& s, const MaterialSpec& m) {
  const SpeciesSpec* smallest = nullptr;
  for (const SpeciesSpec& sp : s.species)
    if (sp.material == m.name && (!smallest || sp.radius_m < smallest->radius_m)) smallest = &sp;
  if (!smallest) smallest = &*std::min_element(s.species.begin(), s.species.end(),
                                               [](const auto& a, const auto& b) { return a.radius_m < b.radius_m; });
  const double y = contact::plane_modulus(m.youngs_modulus_pa, m.poisson_ratio);
  const double k_n = contact::hertz_stiffness(y, y, contact::effective_radius(smallest->radius_m, smallest->radius_m));
  const double mass = smallest->density_kg_m3 * std::numbers::pi * smallest->radius_m * smallest->radius_m * s.drum.thickness_m;
  return verification::solve_dissipation_for_restitution(0.5 * mass, k_n, m.restitution_speed_m_s, *m.restitution,
                                                         s.contact.end);
}
}  // namespace

KernelSetup kernel_setup(const Scene& s) {
  KernelSetup k;
  k.thickness_m = s.drum.thickness_m;
  for (const MaterialSpec& m : s.materials)
    k.materials.push_back(Material{m.name, m.youngs_modulus_pa, m.poisson_ratio,
                                   m.dissipation_a_s ? *m.dissipation_a_s : solve_a(s, m)});
  for (std::size_t i = 0; i < s.species.size(); ++i) {
    const SpeciesSpec& sp = s.species[i];
    k.species.push_back(Species{sp.name, sp.radius_m, sp.density_kg_m3,
                                material_index(s, sp.material, "species[" + std::to_string(i) + "].material")});
  }
  k.contact = s.contact;
  DrumWall wall;
  wall.radius_m = drum_radius_m(s);
  wall.material = material_index(s, s.drum.wall_material, "drum.wall_material");
  wall.omega_rad_s = 0;  // at rest while the fill settles; the run starts the spin-up
  k.drums.push_back(wall);
  k.gravity_y_m_s2 = -s.gravity_m_s2;
  return k;
}

double fill_area_m2(const Scene& s) {
  // circular segment of height h = f D below the chord (f > 0.5 includes the centre)
  const double r = drum_radius_m(s), h = s.fill.height_fraction * s.drum.diameter_m, d = r - h;
  return r * r * std::acos(d / r) - d * std::sqrt(std::max(0.0, r * r - d * d));
}

std::vector<std::size_t> disc_counts(const Scene& s) {
  const double disc_area = s.fill.packing_fraction * fill_area_m2(s);
  std::vector<std::size_t> n;
  for (const SpeciesSpec& sp : s.species)
    n.push_back(static_cast<std::size_t>(std::llround(sp.volume_fraction * disc_area / (std::numbers::pi * sp.radius_m * sp.radius_m))));
  return n;
}

std::vector<Disc> initial_placement(const Scene& s, const std::vector<std::size_t>& counts) {
  std::vector<std::uint32_t> order;
  for (std::size_t k = 0; k < counts.size(); ++k) order.insert(order.end(), counts[k], static_cast<std::uint32_t>(k));
  std::mt19937_64 rng(s.fill.seed);
  // Fisher–Yates with the raw generator output: portable across standard libraries
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  double r_max = 0;
  for (const SpeciesSpec& sp : s.species) r_max = std::max(r_max, sp.radius_m);
  const double gap = 0.02 * r_max, row = 2 * r_max + gap, big_r = drum_radius_m(s) - gap;
  std::vector<Disc> discs;
  discs.reserve(order.size());
  std::size_t next = 0;
  for (double y = big_r - r_max; y > -big_r + r_max && next < order.size(); y -= row) {
    double cursor = -std::sqrt(std::max(0.0, big_r * big_r - y * y));
    while (next < order.size()) {
      const double r = s.species[order[next]].radius_m;
      const double x = cursor + r;
      // a smaller disc sits at a random height inside its row
      const double dy = (r_max - r) * (2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0);
      const double lim = big_r - r;
      if (x * x + (y + dy) * (y + dy) > lim * lim) {
        if (x > 0) break;  // past the right end of the chord: next row
        cursor += gap;     // left end still outside the drum: move right
        continue;
      }
      discs.push_back(Disc{x, y + dy, 0, 0, 0, order[next]});
      cursor = x + r + gap;
      ++next;
    }
  }
  if (next < order.size()) {
    std::ostringstream os;
    os << "the fill cannot fit: " << order.size() << " discs are needed but only " << next
       << " could be placed overlap-free in the drum; allowed: a smaller fill.height_fraction or packing_fraction";
    reject("fill.packing_fraction", s.fill.packing_fraction, os.str());
  }
  return discs;
}

double smallest_contact_time_s(const Scene& s, const KernelSetup& k) {
  const PairTable t(k.materials, k.species, k.thickness_m, k.contact, k.flat_walls, k.drums);
  double tc = std::numeric_limits<double>::infinity();
  const double v = s.time_step.tc_impact_speed_m_s;
  for (std::size_t a = 0; a < k.species.size(); ++a) {
    for (std::size_t b = 0; b < k.species.size(); ++b)
      tc = std::min(tc, contact::hertz_duration(contact::kHertzDurationConstant, t.disc(a, b).m_eff_kg, t.disc(a, b).k_n, v));
    tc = std::min(tc, contact::hertz_duration(contact::kHertzDurationConstant, t.wall(a, 0).m_eff_kg, t.wall(a, 0).k_n, v));
  }
  return tc;
}

double time_step_s(const Scene& s, const KernelSetup& k) {
  if (s.time_step.dt_s) return *s.time_step.dt_s;
  return s.time_step.fraction_of_tc * smallest_contact_time_s(s, k);
}

}  // namespace drumdem::drum
