#pragma once
// Issue #10's tolerances on a simulated 2-D collision as test expectations, and the tolerance of its
// energy residual; shared by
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

// The energy residual of a simulated collision at t_c/200 (|E_end + dissipated - wall work - E_0| /
// initial kinetic energy). Friction is booked as the tangential force's work by the trapezoid rule
// (docs/model.md "Energy and momentum budgets"), second order like Verlet (P8: order 1.93 from
// t_c/25 to t_c/1600, docs/integrators.md), so no O(dt) term is left to bound from the slip as the
// former booking at the truncations needed. Measured at t_c/200: 1-D public cases P1-P8 at most
// 1.08e-5 (P6), 2-D cases at most 7.1e-5 (Q4); asserted at 5x the worst, for every case at that step.
inline constexpr double kCollisionEnergyResidualAtTc200 = 3.5e-4;

}  // namespace drumdem::verification
