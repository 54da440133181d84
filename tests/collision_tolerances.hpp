#pragma once
// Issue #10's tolerances on a simulated 2-D collision as test expectations, and the bound on its
// energy residual that the booking of friction at truncations allows; shared by
// test_collisions.cpp and test_collisions_2d.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "verification/collision_run.hpp"
#include "verification/collision_tolerances.hpp"

namespace drumdem::verification {

// The tolerances of issue #10 (verification/collision_tolerances.hpp, one copy shared with the
// gate) on the values `against` (the reference, or the published outputs).
inline void expect_2d_tolerances(const CollisionCase& c, const std::map<std::string, double>& m,
                                 const std::map<std::string, double>& against, const char* what) {
  SCOPED_TRACE(c.id + " against the " + what);
  int velocities = 0;
  for (const ToleranceCheck& t : tolerance_checks(c, m, against)) {
    EXPECT_LT(t.error, t.tolerance) << t.quantity;
    if (t.quantity.starts_with("v_")) ++velocities;
  }
  EXPECT_GE(velocities, 2);
}

// The friction booked at the truncations at step ends exceeds the continuous-time loss by about
// 1/2 k_t (v_s dt)^2 per sliding step (docs/model.md "Energy and momentum budgets"): at most
// 1/2 k_t (v_s,max dt)^2 t_c/dt over a contact, with |v_s| <= |v_s0| + 2 M_t m_eff mu v_n0 (the slip
// changes by M_t times the tangential impulse, |P_t| <= mu P_n <= 2 mu m_eff v_n0). The dashpot's
// trapezoid booking adds up to 1.1e-5 (measured on the head-on cases P1-P6), so 5e-5 is added.
inline double friction_booking_bound(const CollisionCase& c, const CollisionOutcome& o) {
  const ReferenceInputs in = reference_inputs(c);
  const double v_s_max =
      std::abs(o.reference.at("v_s0")) + 2 * in.tangential_inverse_mass_per_kg * in.m_eff_kg * c.mu * in.v_n0_m_s;
  const double per_step = 0.5 * in.k_t * (v_s_max * o.dt_s) * (v_s_max * o.dt_s);
  return per_step * (o.reference.at("t_c") / o.dt_s) / o.energy.initial_kinetic_J + 5e-5;
}

}  // namespace drumdem::verification
