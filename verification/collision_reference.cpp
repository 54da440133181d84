// What a collision case is for the kernel (its set-up) and for the reference solvers (their
// inputs), and the reference values attached to a simulated outcome (verification/collision_run.hpp).
#include <cmath>
#include <numbers>
#include <vector>

#include "src/contact_law.hpp"
#include "verification/collision_run.hpp"

namespace drumdem::verification {
namespace {

double impact_normal_speed(const CollisionCase& c) {
  return c.impact_speed_m_s * std::cos(c.impact_angle_deg * std::numbers::pi / 180.0);
}
double impact_tangential_speed(const CollisionCase& c) {
  return c.impact_speed_m_s * std::sin(c.impact_angle_deg * std::numbers::pi / 180.0);
}
std::vector<std::uint32_t> case_species(const CollisionCase& c) {
  return c.partner == Partner::disc ? std::vector<std::uint32_t>{0, 1} : std::vector<std::uint32_t>{0};
}
const PairLaw& case_law(const PairTable& t, const CollisionCase& c) {
  return c.partner == Partner::disc ? t.disc(0, 1) : t.wall(0, 0);
}

// The case's effective radius, written out here for the references rather than taken from the
// kernel's pair table (docs/model.md "Bodies", §1): disc r_i r_j/(r_i + r_j), flat wall r_i, drum
// wall r_i R/(R - r_i) (concave) or r_i R/(R + r_i) (the wall as a particle of radius R).
double reference_effective_radius(const CollisionCase& c) {
  const double r = c.radius_i_m, R = c.drum_radius_m;
  switch (c.partner) {
    case Partner::disc:
      return r * c.radius_j_m / (r + c.radius_j_m);
    case Partner::flat_wall:
      return r;
    default:
      return c.wall_geometry == WallGeometry::concave ? r * R / (R - r) : r * R / (r + R);
  }
}
// k_n = (4/3) Y_i Y_j/(Y_i + Y_j) sqrt(R_eff), Y = E/(1 - nu^2) (Hertz 1882; docs/model.md "Normal force").
double reference_stiffness(const CollisionCase& c) {
  return contact::hertz_stiffness(contact::plane_modulus(c.youngs_i_pa, c.poisson_i),
                                  contact::plane_modulus(c.youngs_j_pa, c.poisson_j), reference_effective_radius(c));
}
// eta_n = (3/2) A k_n (Brilliantov et al. 1996), both bodies of the case's A.
double reference_damping(const CollisionCase& c) { return 1.5 * c.dissipation_a_s * reference_stiffness(c); }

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
  k.contact.tangential_law = c.tangential_law;
  k.contact.lever_arm = c.lever_arm;
  // The floor on the impact speed must never bind in a collision case.
  k.contact.impact_speed_floor_m_s = 1e-3 * impact_normal_speed(c);
  if (c.partner == Partner::flat_wall) k.flat_walls.push_back(FlatWall{0, 0, 0, 1, 1});
  // A wall turning at constant speed from any time on (spin-up start -inf, no ramp).
  if (c.partner == Partner::concave_wall)
    k.drums.push_back(DrumWall{0, 0, c.drum_radius_m, c.drum_omega_rad_s, -INFINITY, 0, 1, c.wall_geometry});
  return k;
}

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
  in.k_n = reference_stiffness(c);
  in.eta_n = reference_damping(c);
  in.v_n0_m_s = impact_normal_speed(c);
  in.end = c.end;
  in.mu = c.mu;
  in.law = c.tangential_law;
  in.k_t = contact::tangential_stiffness(L.kt_factor, in.v_n0_m_s);
  // Slip along +x, the fixed-normal schema's tangent (= -t at touch): v_s = v_x + r_i omega_i +
  // r_j omega_j - R Omega (the contact point of a spinning disc j moves with -r_j omega_j along +x,
  // that of the turning drum wall with R Omega).
  in.v_s0_m_s = impact_tangential_speed(c) + c.radius_i_m * c.omega0_rad_s + c.radius_j_m * c.omega0_j_rad_s -
                c.drum_radius_m * c.drum_omega_rad_s;
  in.tangential_inverse_mass_per_kg = d.inv_mass[0] + d.radius_m[0] * d.radius_m[0] * d.inv_inertia[0];
  if (c.partner == Partner::disc)
    in.tangential_inverse_mass_per_kg += d.inv_mass[1] + d.radius_m[1] * d.radius_m[1] * d.inv_inertia[1];
  return in;
}

Reference2dInputs reference_2d_inputs(const CollisionCase& c) {
  const ForceKernel k(collision_setup(c), case_species(c));
  const PairLaw& L = case_law(k.table(), c);
  const auto& d = k.discs();
  Reference2dInputs in;
  in.partner = c.partner;
  in.mass_i_kg = d.mass_kg[0];
  in.inertia_i_kg_m2 = d.inertia_kg_m2[0];
  in.radius_i_m = d.radius_m[0];
  if (c.partner == Partner::disc) {
    in.mass_j_kg = d.mass_kg[1];
    in.inertia_j_kg_m2 = d.inertia_kg_m2[1];
    in.radius_j_m = d.radius_m[1];
  }
  in.drum_radius_m = c.drum_radius_m;
  in.drum_omega_rad_s = c.partner == Partner::concave_wall ? c.drum_omega_rad_s : 0.0;
  in.k_n = reference_stiffness(c);
  in.eta_n = reference_damping(c);
  in.end = c.end;
  in.mu = c.mu;
  in.k_t = contact::tangential_stiffness(L.kt_factor, impact_normal_speed(c));
  in.law = c.tangential_law;
  in.lever_arm = c.lever_arm;
  in.v_i_x_m_s = impact_tangential_speed(c);
  in.v_i_y_m_s = -impact_normal_speed(c);
  in.omega_i_rad_s = c.omega0_rad_s;
  in.omega_j_rad_s = c.omega0_j_rad_s;
  return in;
}

namespace {
// Outputs of a 2-D solution under the names of collision_run.hpp.
std::map<std::string, double> outputs_2d(const CollisionCase& c, const Reference2dResult& r) {
  std::map<std::string, double> o = {{"t_c", r.t_c_s},
                                     {"xi_max", r.xi_max_m},
                                     {"t_xi_max", r.t_xi_max_s},
                                     {"xi_end", r.xi_end_m},
                                     {"e_n", r.e_n},
                                     {"v_i_final_x", r.v_i_final_x_m_s},
                                     {"v_i_final_y", r.v_i_final_y_m_s},
                                     {"omega_i_final", r.omega_i_final_rad_s},
                                     {"line_of_centres_turn_rad", r.turn_rad}};
  if (c.partner == Partner::disc) {
    o["v_j_final_x"] = r.v_j_final_x_m_s;
    o["v_j_final_y"] = r.v_j_final_y_m_s;
    o["omega_j_final"] = r.omega_j_final_rad_s;
  }
  if (c.partner == Partner::concave_wall) o["wall_work_J"] = r.wall_work_J;
  o["v_s0"] = -r.v_s0_m_s;  // along -t, the fixed-normal schema's +x
  o["v_s_final"] = -r.v_s_final_m_s;
  if (r.v_s0_m_s != 0) o["e_t"] = r.e_t;
  o["v_t_final"] = r.v_i_final_x_m_s;
  o["omega_final"] = r.omega_i_final_rad_s;
  return o;
}
}  // namespace

void attach_reference(const CollisionCase& c, CollisionOutcome& out) {
  const Reference2dInputs in2 = reference_2d_inputs(c);
  const Reference2dResult r2 = solve_reference_collision_2d(in2);
  out.reference = outputs_2d(c, r2);
  out.reference_energy_residual = r2.energy_residual_relative;
  Reference2dInputs fixed = in2;
  fixed.fixed_normal = true;
  out.fixed_normal = outputs_2d(c, solve_reference_collision_2d(fixed));
  // The 1-D solver's values (the fixed-normal problem solved independently, reference_solver.hpp)
  // beside them, and the closed forms and series of the normal problem.
  const ReferenceInputs in = reference_inputs(c);
  const ReferenceResult ref = solve_reference_collision(in);
  out.fixed_normal["e_n_1d"] = ref.e_n;
  out.fixed_normal["t_c_1d"] = ref.t_c_s;
  out.reference["t_hertz_elastic"] = ref.elastic_duration_s;
  const double b = dimensionless_damping(in.m_eff_kg, in.k_n, in.eta_n, in.v_n0_m_s);
  out.reference["b"] = b;
  out.reference["e_n_series"] = restitution_series(b, c.end);
  if (c.dissipation_a_s == 0)  // elastic closed form, docs/verification.md "Closed forms"
    out.reference["xi_max_hertz"] = std::pow(1.25 * in.m_eff_kg * in.v_n0_m_s * in.v_n0_m_s / in.k_n, 0.4);
}

CollisionOutcome run_collision(const CollisionCase& c, const CollisionOptions& options) {
  CollisionOutcome o = simulate_collision(c, options);
  attach_reference(c, o);
  return o;
}

}  // namespace drumdem::verification
