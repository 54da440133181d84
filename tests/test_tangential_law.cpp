// The two tangential laws on many discs (src/model.hpp TangentialLaw; docs/model.md "Tangential
// force", "Energy and momentum budgets"): a granular gas of the study's discs in a drum wall turning
// at the study's 150 rpm, run by velocity Verlet (the fused pass) and by Gear (the kernel's own
// commit pass). The energy budget kinetic + elastic + dissipated - wall work closes under both laws,
// the closure converges with the step, and the two laws do give different motions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "verification/many_disc.hpp"

namespace drumdem::verification {
namespace {

ManyDiscRun run_gas(TangentialLaw law, const std::string& integrator, double steps_per_tc) {
  ManyDiscScene gas = granular_gas(150, 11, 0.35);
  gas.setup.contact.tangential_law = law;
  gas.setup.drums.at(0).omega_rad_s = -15.707963267948966;  // 150 rpm clockwise, from t = 0
  return run_many_disc(gas, integrator, IntegratorOptions{}, gas.contact_time_s / steps_per_tc, 0.01);
}

// Both laws book friction as the tangential force's work by the trapezoid rule less the growth of
// the springs' stored energy (src/contacts.hpp EnergyLedger, docs/model.md "Energy and momentum
// budgets"), a second-order booking. Theory: the residual converges at the integrator's order on
// these contacts, 2 for Verlet; Gear's is capped at 1.5-2.5 by the non-analytic force at contact
// onset (docs/integrators.md "Why no integrator reaches its nominal order") and by the booking's 2.
// Measured (150 discs, 0.01 s, residual / energy scale at t_c/50 and t_c/100):
//   truncated   verlet 1.37e-3, 3.60e-4 (order 1.93)   gear5 9.71e-4, 2.69e-4 (1.85)
//   untruncated verlet 1.41e-3, 3.74e-4 (1.92)         gear5 9.44e-4, 2.70e-4 (1.81)
// (booked at the truncations, the truncated law gave verlet 8.46e-3, 4.24e-3, order 1.00). Asserted:
// Verlet 2 +- 0.3 (the scatter of a two-step estimate, as tests/test_drum.cpp), Gear 1.5-2.3.
TEST(TangentialLaw, EnergyBudgetClosesUnderBothLawsAndConvergesWithTheStep) {
  for (const char* integrator : {"verlet", "gear5"}) {
    for (const TangentialLaw law : {TangentialLaw::truncated, TangentialLaw::untruncated}) {
      const ManyDiscRun coarse = run_gas(law, integrator, 50), fine = run_gas(law, integrator, 100);
      ASSERT_EQ(coarse.failure, "") << to_string(law) << " " << integrator;
      ASSERT_EQ(fine.failure, "") << to_string(law) << " " << integrator;
      const double order = std::log2(std::abs(coarse.energy_residual_relative / fine.energy_residual_relative));
      std::printf("[ tangential law ] %-11s %-6s energy residual %.2e at t_c/50, %.2e at t_c/100 (order %.2f)\n",
                  to_string(law), integrator, coarse.energy_residual_relative, fine.energy_residual_relative, order);
      const bool verlet = std::string(integrator) == "verlet";
      EXPECT_GT(order, verlet ? 1.7 : 1.5) << to_string(law) << " " << integrator;
      EXPECT_LT(order, 2.3) << to_string(law) << " " << integrator;
    }
  }
}

TEST(TangentialLaw, TheTwoLawsGiveDifferentMotions) {
  const ManyDiscRun a = run_gas(TangentialLaw::truncated, "verlet", 50);
  const ManyDiscRun b = run_gas(TangentialLaw::untruncated, "verlet", 50);
  const double d = position_error(a, b, 1e-3);
  std::printf("[ tangential law ] rms position difference of the two laws after 0.01 s: %.2e r\n", d);
  EXPECT_GT(d, 1e-6);
}

}  // namespace
}  // namespace drumdem::verification
