// Checks of derived quantities where they are computed (derived_checks.hpp).
#include "src/drum/derived_checks.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "src/contact_law.hpp"
#include "src/drum/drum_setup.hpp"
#include "src/drum/scene_text.hpp"
#include "src/error.hpp"
#include "src/pair_table.hpp"

namespace drumdem::drum {

using scene_text::number_text;

namespace {

// Derived masses and stiffnesses must lie within [kLow, kHigh] in SI units: products and quotients
// of two of them (m/k_n in t_c, k_n xi^1.5 / m in the acceleration) then stay far from overflow.
constexpr double kLow = 1e-100, kHigh = 1e100;

bool in_range(double v) { return std::isfinite(v) && v >= kLow && v <= kHigh; }

std::string g(double v) {  // three significant digits, any magnitude
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// One input a derived quantity depends on: its key, value and default (the scene's built-in one).
struct Input {
  std::string key;
  double value, typical;
};

// The input to blame: the one furthest from its default on a log scale.
const Input& culprit(const std::vector<Input>& inputs) {
  const Input* worst = &inputs.front();
  double worst_d = -1;
  for (const Input& in : inputs) {
    const double d = std::abs(std::log10(std::abs(in.value) / in.typical));
    if (!(d <= worst_d)) worst = &in, worst_d = std::isnan(d) ? INFINITY : d;
  }
  return *worst;
}

[[noreturn]] void reject_derived(const std::vector<Input>& inputs, const std::string& what, double value,
                                 const std::string& allowed) {
  const Input& c = culprit(inputs);
  std::string others;
  for (const Input& in : inputs)
    if (&in != &c) others += (others.empty() ? "" : ", ") + in.key + " = " + number_text(in.value);
  reject(
      c.key, number_text(c.value),
      "gives " + what + " = " + g(value) + (others.empty() ? "" : " (with " + others + ")") + "; allowed: " + allowed);
}

std::string species_key(std::size_t i, const char* field) { return "species[" + std::to_string(i) + "]." + field; }

std::size_t material_of(const Scene& s, const std::string& name) {
  for (std::size_t m = 0; m < s.materials.size(); ++m)
    if (s.materials[m].name == name) return m;
  return 0;  // validate() has checked the names
}

// The inputs of a pair law of species a with species b (b == npos: the drum wall).
std::vector<Input> pair_inputs(const Scene& s, std::size_t a, std::size_t b) {
  const Scene defaults;
  const double e_typ = defaults.materials[0].youngs_modulus_pa, r_typ = defaults.species[1].radius_m;
  const double rho_typ = defaults.species[1].density_kg_m3;
  std::vector<Input> in;
  auto add_species = [&](std::size_t i) {
    const std::size_t m = material_of(s, s.species[i].material);
    in.push_back({"materials[" + std::to_string(m) + "].youngs_modulus_pa", s.materials[m].youngs_modulus_pa, e_typ});
    in.push_back({species_key(i, "radius_m"), s.species[i].radius_m, r_typ});
    in.push_back({species_key(i, "density_kg_m3"), s.species[i].density_kg_m3, rho_typ});
  };
  add_species(a);
  if (b != static_cast<std::size_t>(-1) && b != a) add_species(b);
  if (b == static_cast<std::size_t>(-1)) {
    const std::size_t m = material_of(s, s.drum.wall_material);
    in.push_back({"materials[" + std::to_string(m) + "].youngs_modulus_pa", s.materials[m].youngs_modulus_pa, e_typ});
  }
  return in;
}

std::string pair_name(const Scene& s, std::size_t a, std::size_t b) {
  return b == static_cast<std::size_t>(-1) ? "species " + s.species[a].name + " on the drum wall"
                                           : "species " + s.species[a].name + " on " + s.species[b].name;
}

void check_law(const Scene& s, const PairLaw& law, std::size_t a, std::size_t b, bool damping) {
  const auto in = [&] { return pair_inputs(s, a, b); };
  const std::string who = " of " + pair_name(s, a, b);
  if (!in_range(law.k_n))
    reject_derived(in(), "the Hertz stiffness k_n" + who, law.k_n,
                   "inputs giving k_n = (4/3) Y_i Y_j/(Y_i + Y_j) sqrt(R_eff) in [1e-100, 1e100] N/m^1.5 "
                   "(docs/model.md \"Normal force\")");
  if (!in_range(law.m_eff_kg))
    reject_derived(in(), "the reduced mass" + who, law.m_eff_kg, "a reduced mass in [1e-100, 1e100] kg");
  if (!std::isfinite(law.kt_factor) || !(law.kt_factor > 0))
    reject_derived(in(), "the tangential stiffness factor" + who, law.kt_factor,
                   "inputs giving a finite k_t > 0 (docs/model.md \"Tangential force\")");
  const double tc =
      contact::hertz_duration(contact::kHertzDurationConstant, law.m_eff_kg, law.k_n, s.time_step.tc_impact_speed_m_s);
  if (!std::isfinite(tc) || !(tc > 0)) {
    std::vector<Input> with_v = in();
    with_v.push_back({"time_step.tc_impact_speed_m_s", s.time_step.tc_impact_speed_m_s, 1.0});
    reject_derived(with_v, "the contact time t_c" + who, tc, "inputs giving a finite t_c > 0");
  }
  if (damping && (!std::isfinite(law.eta_n) || law.eta_n < 0)) {
    const std::size_t m = material_of(s, s.species[a].material);
    std::vector<Input> with_a = in();
    with_a.insert(with_a.begin(), {"materials[" + std::to_string(m) + "].dissipation_a_s",
                                   s.materials[m].dissipation_a_s.value_or(0), 1e-5});
    reject_derived(with_a, "the damping eta_n = 1.5 A k_n" + who, law.eta_n, "a finite eta_n >= 0");
  }
}

// Seconds from the start of the spin-up until the drum has turned `rotations` (the inverse of
// drum_rotate.cpp's rotations_since: a linear ramp of ramp_s to omega_abs, then constant speed).
double rotation_time_s(double rotations, double omega_abs, double ramp_s) {
  const double angle = 2 * std::numbers::pi * rotations;
  if (ramp_s > 0 && angle <= 0.5 * omega_abs * ramp_s) return std::sqrt(2 * ramp_s * angle / omega_abs);
  return angle / omega_abs + 0.5 * ramp_s;
}

std::string duration_text(double s) {
  if (!std::isfinite(s)) return number_text(s) + " s";
  if (s < 120) return g(s) + " s";
  if (s < 7200) return g(s / 60) + " min";
  if (s < 2 * 86400) return g(s / 3600) + " h";
  if (s < 2 * 3.156e7) return g(s / 86400) + " days";
  return g(s / 3.156e7) + " years";
}

}  // namespace

void check_species_masses(const Scene& s) {
  const Scene defaults;
  for (std::size_t i = 0; i < s.species.size(); ++i) {
    const SpeciesSpec& sp = s.species[i];
    const std::vector<Input> in = {{species_key(i, "density_kg_m3"), sp.density_kg_m3, 1000.0},
                                   {species_key(i, "radius_m"), sp.radius_m, defaults.species[1].radius_m},
                                   {"drum.thickness_m", s.drum.thickness_m, defaults.drum.thickness_m}};
    const Species k{sp.name, sp.radius_m, sp.density_kg_m3, 0};
    const double m = disc_mass(k, s.drum.thickness_m), inertia = disc_inertia(k, s.drum.thickness_m);
    if (!in_range(m))
      reject_derived(in, "the disc mass rho pi r^2 delta of species " + sp.name, m, "a mass in [1e-100, 1e100] kg");
    if (!in_range(inertia))
      reject_derived(in, "the moment of inertia m r^2/2 of species " + sp.name, inertia,
                     "a moment of inertia in [1e-100, 1e100] kg m^2");
  }
}

void check_pair_laws(const Scene& s, const KernelSetup& k, bool damping) {
  const PairTable t(k.materials, k.species, k.thickness_m, k.contact, k.flat_walls, k.drums);
  for (std::size_t a = 0; a < k.species.size(); ++a) {
    for (std::size_t b = a; b < k.species.size(); ++b) check_law(s, t.disc(a, b), a, b, damping);
    check_law(s, t.wall(a, 0), a, static_cast<std::size_t>(-1), damping);
  }
}

std::string time_step_source(const Scene& s, double smallest_tc_s) {
  if (s.time_step.dt_s) return "time_step.dt_s = " + number_text(*s.time_step.dt_s) + " s";
  return "time_step.fraction_of_tc = " + number_text(s.time_step.fraction_of_tc) +
         " of the smallest t_c = " + g(smallest_tc_s) +
         " s at time_step.tc_impact_speed_m_s = " + number_text(s.time_step.tc_impact_speed_m_s) + " m/s";
}

RunLength run_length(const Scene& s, double dt_s) {
  RunLength r;
  const double omega = std::abs(drum_omega_rad_s(s));
  r.simulated_s = s.fill.settle_max_s + rotation_time_s(s.output.rotations, omega, s.drum.spin_up_s);
  r.steps = r.simulated_s / dt_s;
  for (std::size_t i = 0; i < s.species.size(); ++i) r.discs += std::round(fill_disc_count(s, i));
  r.estimated_wall_s = r.steps * r.discs * kNsPerParticleStep * 1e-9;
  return r;
}

void check_run_length(const Scene& s, double dt_s, double smallest_tc_s) {
  const std::string source = time_step_source(s, smallest_tc_s);
  if (!std::isfinite(dt_s) || !(dt_s > 0))
    throw InputError("the time step dt = " + number_text(dt_s) + " s from " + source +
                     " is not a finite number > 0; allowed: inputs giving a finite step");
  if (!(s.drum.rotation_rpm > 0))
    reject("drum.rotation_rpm", number_text(s.drum.rotation_rpm),
           "the drum never turns output.rotations = " + number_text(s.output.rotations) +
               "; allowed: a rotation rate > 0 rpm");
  double r_min = INFINITY;
  for (const SpeciesSpec& sp : s.species) r_min = std::min(r_min, sp.radius_m);
  const double travel = std::abs(drum_omega_rad_s(s)) * drum_radius_m(s) * dt_s;
  if (!(travel <= r_min))
    reject("drum.rotation_rpm", number_text(s.drum.rotation_rpm),
           "with dt = " + g(dt_s) + " s (from " + source + ") the drum wall moves " + g(travel) +
               " m in one step, more than the smallest disc radius " + g(r_min) +
               " m, so contacts would be stepped over; allowed: a rate up to " +
               g(s.drum.rotation_rpm * r_min / travel) + " rpm at this dt, or a smaller time step");
  const RunLength len = run_length(s, dt_s);
  constexpr double max_steps = 1e15, max_wall_s = 3.156e7;  // a year: no run is meant to be longer
  if (!(len.steps <= max_steps) || !(len.estimated_wall_s <= max_wall_s))
    throw InputError("the run would take " + g(len.steps) + " steps (estimated " + duration_text(len.estimated_wall_s) +
                     " at " + g(kNsPerParticleStep) + " ns per disc and step for " + g(len.discs) +
                     " discs): fill.settle_max_s = " + number_text(s.fill.settle_max_s) +
                     " s plus the spin-up (drum.spin_up_s = " + number_text(s.drum.spin_up_s) + " s) and " +
                     "output.rotations = " + number_text(s.output.rotations) +
                     " at drum.rotation_rpm = " + number_text(s.drum.rotation_rpm) + ", " +
                     duration_text(len.simulated_s) + " of simulated time in all, at dt = " + g(dt_s) + " s from " +
                     source + "; allowed: at most 1e15 steps and an estimated year");
}

}  // namespace drumdem::drum
