#pragma once
// What a scene is made of, in SI units: materials, disc species, walls and contact settings.
// Validation lives in model.cpp; every message names the key, the value and what is allowed.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace drumdem {

enum class EndCriterion {
  overlap,  // contact ends when xi returns to 0; F_n may turn attractive before (Ramirez et al. 1999)
  force     // contact ends when F_n returns to 0: F_n is clamped at 0 (Schwager & Pöschel 2008)
};
const char* to_string(EndCriterion);
EndCriterion parse_end_criterion(const std::string& key, const std::string& value);

// The tangential spring at the Coulomb cap (docs/model.md "Tangential force"): truncated to the cap
// while sliding (Cundall & Strack 1979, the default), or the study's literal reading, a spring
// zeta = integral of the slip since the contact began that is never truncated, only its force capped.
enum class TangentialLaw { truncated, untruncated };
const char* to_string(TangentialLaw);
TangentialLaw parse_tangential_law(const std::string& key, const std::string& value);

// The lever arm of the tangential force of a disc–disc contact (docs/model.md "Tangential force"):
// the undeformed radius r_i (the default, as the study's equations read), or the distance from the
// centre to the contact point, r_i - xi r_i/(r_i + r_j), with which the pair's forces and torques
// conserve angular momentum exactly. A wall contact keeps r_i (the formula's limit r_j -> infinity).
enum class LeverArm { radius, contact_point };
const char* to_string(LeverArm);
LeverArm parse_lever_arm(const std::string& key, const std::string& value);

// The effective radius of the drum wall's contact (docs/model.md "Bodies"): the concave inner
// surface, R_eff = r R/(R - r) (the default), or the study's literal reading, the wall as a particle
// of radius R = D/2 and infinite mass, R_eff = r R/(R + r). The contact geometry (the overlap) is
// the drum's in both.
enum class WallGeometry { concave, convex_particle };
const char* to_string(WallGeometry);
WallGeometry parse_wall_geometry(const std::string& key, const std::string& value);

struct Material {
  std::string name;
  double youngs_modulus_pa = 1.0e7;
  double poisson_ratio = 0.3;
  double dissipation_a_s = 0.0;  // Kuwabara–Kono dissipative constant A [s]; eta_n = 1.5 A k_n
};

struct Species {
  std::string name;
  double radius_m = 1.0e-3;
  double density_kg_m3 = 1000.0;
  std::size_t material = 0;  // index into the material list
};

// Settings of the contact law shared by every pair (docs/model.md "Tangential force").
struct ContactSettings {
  double friction_mu = 0.5;
  double c_tn = 3.21;  // t_n constant: 3.21 as printed, or 3.2180654597 exact
  EndCriterion end = EndCriterion::overlap;
  TangentialLaw tangential_law = TangentialLaw::truncated;
  LeverArm lever_arm = LeverArm::radius;
  double impact_speed_floor_m_s = 0.1;  // v_ref: k_t uses max(v_n0, v_ref) so resting contacts keep a stiff spring
  double max_overlap_fraction = 0.5;    // a contact deeper than this fraction of the smaller radius is an instability
};

// A fixed flat wall: the plane through (x, y) with unit normal (nx, ny) pointing into the domain.
struct FlatWall {  // its friction is ContactSettings::friction_mu (no scene has flat walls)
  double x_m = 0, y_m = 0, nx = 0, ny = 1;
  std::size_t material = 0;
};

// The concave drum wall of infinite mass, rotating about its centre (docs/model.md "Bodies").
// omega(t) rises linearly from 0 at spin_up_start_s to omega_rad_s over spin_up_duration_s.
struct DrumWall {
  double cx_m = 0, cy_m = 0, radius_m = 0.1;
  double omega_rad_s = 0;  // counter-clockwise positive
  double spin_up_start_s = 0, spin_up_duration_s = 0;
  std::size_t material = 0;
  WallGeometry geometry = WallGeometry::concave;  // enters k_n only (its R_eff)
  // Coulomb μ of a disc on this wall; none: ContactSettings::friction_mu, as between discs
  // (the study gives μ = 0.5 and leaves the wall's friction unstated; docs/model.md §9).
  std::optional<double> friction_mu = std::nullopt;
  double omega_at(double t_s) const;
};

struct Disc {  // what one disc is, for building a state
  double x_m, y_m, vx_m_s = 0, vy_m_s = 0, spin_rad_s = 0;
  std::size_t species = 0;
};

void validate(const Material&, const std::string& key_prefix);
void validate(const Species&, std::size_t n_materials, const std::string& key_prefix);
void validate(const ContactSettings&, const std::string& key_prefix);

}  // namespace drumdem
