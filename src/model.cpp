#include "src/model.hpp"

#include <algorithm>
#include <cmath>

#include "src/error.hpp"

namespace drumdem {

const char* to_string(EndCriterion e) { return e == EndCriterion::overlap ? "overlap" : "force"; }

EndCriterion parse_end_criterion(const std::string& key, const std::string& value) {
  if (value == "overlap") return EndCriterion::overlap;
  if (value == "force") return EndCriterion::force;
  reject(key, "\"" + value + "\"", "allowed: \"overlap\" or \"force\"");
}

const char* to_string(TangentialLaw l) { return l == TangentialLaw::truncated ? "truncated" : "untruncated"; }

TangentialLaw parse_tangential_law(const std::string& key, const std::string& value) {
  if (value == "truncated") return TangentialLaw::truncated;
  if (value == "untruncated") return TangentialLaw::untruncated;
  reject(key, "\"" + value + "\"", "allowed: \"truncated\" (default) or \"untruncated\"");
}

const char* to_string(LeverArm a) { return a == LeverArm::radius ? "radius" : "contact_point"; }

LeverArm parse_lever_arm(const std::string& key, const std::string& value) {
  if (value == "radius") return LeverArm::radius;
  if (value == "contact_point") return LeverArm::contact_point;
  reject(key, "\"" + value + "\"", "allowed: \"radius\" (default) or \"contact_point\"");
}

const char* to_string(WallGeometry g) { return g == WallGeometry::concave ? "concave" : "convex_particle"; }

WallGeometry parse_wall_geometry(const std::string& key, const std::string& value) {
  if (value == "concave") return WallGeometry::concave;
  if (value == "convex_particle") return WallGeometry::convex_particle;
  reject(key, "\"" + value + "\"", "allowed: \"concave\" (default) or \"convex_particle\"");
}

double DrumWall::omega_at(double t_s) const {
  if (spin_up_duration_s <= 0) return t_s >= spin_up_start_s ? omega_rad_s : 0.0;
  return omega_rad_s * std::clamp((t_s - spin_up_start_s) / spin_up_duration_s, 0.0, 1.0);
}

void validate(const Material& m, const std::string& p) {
  if (!(m.youngs_modulus_pa > 0) || !std::isfinite(m.youngs_modulus_pa))
    reject(p + "youngs_modulus_pa", m.youngs_modulus_pa, "must be a finite number > 0 [Pa]");
  if (!(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5))
    reject(p + "poisson_ratio", m.poisson_ratio, "must lie in (-1, 0.5)");
  if (!(m.dissipation_a_s >= 0) || !std::isfinite(m.dissipation_a_s))
    reject(p + "dissipation_a_s", m.dissipation_a_s, "must be a finite number >= 0 [s]");
}

void validate(const Species& s, std::size_t n_materials, const std::string& p) {
  if (!(s.radius_m > 0) || !std::isfinite(s.radius_m))
    reject(p + "radius_m", s.radius_m, "must be a finite number > 0 [m]");
  if (!(s.density_kg_m3 > 0) || !std::isfinite(s.density_kg_m3))
    reject(p + "density_kg_m3", s.density_kg_m3, "must be a finite number > 0 [kg/m^3]");
  if (s.material >= n_materials) reject(p + "material", s.material, "must name a defined material");
}

void validate(const ContactSettings& c, const std::string& p) {
  if (!(c.friction_mu >= 0) || !std::isfinite(c.friction_mu))
    reject(p + "friction_mu", c.friction_mu, "must be a finite number >= 0");
  if (!(c.c_tn > 0) || !std::isfinite(c.c_tn)) reject(p + "c_tn", c.c_tn, "must be > 0 (3.21 or 3.2180654597)");
  if (!(c.impact_speed_floor_m_s > 0) || !std::isfinite(c.impact_speed_floor_m_s))
    reject(p + "impact_speed_floor_m_s", c.impact_speed_floor_m_s, "must be a finite number > 0 [m/s]");
  if (!(c.max_overlap_fraction > 0 && c.max_overlap_fraction < 1))
    reject(p + "max_overlap_fraction", c.max_overlap_fraction, "must lie in (0, 1)");
}

}  // namespace drumdem
