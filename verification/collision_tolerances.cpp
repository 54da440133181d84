// Issue #10's tolerances on a simulated collision (verification/collision_tolerances.hpp).
#include "verification/collision_tolerances.hpp"

#include <cmath>

namespace drumdem::verification {

std::vector<ToleranceCheck> tolerance_checks(const CollisionCase& c, const std::map<std::string, double>& m,
                                             const std::map<std::string, double>& against,
                                             const CollisionTolerances& tol) {
  const double v = c.impact_speed_m_s, w = v / c.radius_i_m;
  std::vector<ToleranceCheck> out;
  auto rel = [&](const char* k) { return std::abs(m.at(k) / against.at(k) - 1); };
  out.push_back({"t_c", rel("t_c"), tol.t_c_relative});
  out.push_back({"xi_max", rel("xi_max"), tol.xi_max_relative});
  out.push_back({"e_n", std::abs(m.at("e_n") - against.at("e_n")), tol.e_n_absolute});
  if (against.count("e_t"))  // a measured run without it (no slip at the start) fails: NaN
    out.push_back({"e_t", m.count("e_t") ? std::abs(m.at("e_t") - against.at("e_t")) : std::nan(""), tol.e_t_absolute});
  for (const char* k : {"v_i_final_x", "v_i_final_y", "v_j_final_x", "v_j_final_y"})
    if (against.count(k)) out.push_back({k, std::abs(m.at(k) - against.at(k)) / v, tol.velocity_of_impact_speed});
  for (const char* k : {"omega_i_final", "omega_j_final"})
    if (against.count(k)) out.push_back({k, std::abs(m.at(k) - against.at(k)) / w, tol.spin_of_v_over_r});
  return out;
}

}  // namespace drumdem::verification
