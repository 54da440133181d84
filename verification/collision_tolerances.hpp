#pragma once
// Issue #10's tolerances on a simulated 2-D collision against a reference (the 2-D solution or a
// case file's published outputs), one copy shared by the test suite (tests/collision_tolerances.hpp)
// and the gate (verification/gate.hpp). They were set for velocity Verlet at t_c/200
// (docs/verification.md "Where the tolerances of these tests come from"): t_c and xi_max 5e-4 relative, e_n 3e-4 and
// e_t 2e-3 absolute, final velocities 1e-3 of the impact speed, spins 1e-3 of v / r_i.
#include <map>
#include <string>
#include <vector>

#include "verification/collision_case.hpp"

namespace drumdem::verification {

struct CollisionTolerances {
  double t_c_relative = 5e-4, xi_max_relative = 5e-4;
  double e_n_absolute = 3e-4, e_t_absolute = 2e-3;
  double velocity_of_impact_speed = 1e-3;  // |dv| / v
  double spin_of_v_over_r = 1e-3;          // |d omega| / (v / r_i)
};

// One quantity of one collision: its error as the tolerance measures it, and that tolerance.
struct ToleranceCheck {
  std::string quantity;  // t_c, xi_max, e_n, e_t, v_i_final_x, ..., omega_j_final
  double error = 0, tolerance = 0;
  bool passed() const { return error < tolerance; }  // false for a NaN error
};

// Every quantity that `against` holds (e_t only where defined, velocities and spins where given).
std::vector<ToleranceCheck> tolerance_checks(const CollisionCase& c, const std::map<std::string, double>& measured,
                                             const std::map<std::string, double>& against,
                                             const CollisionTolerances& tol = {});

}  // namespace drumdem::verification
