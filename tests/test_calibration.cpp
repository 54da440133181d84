// The model's restitution-to-damping calibration (src/calibration.hpp): the elastic closed forms,
// the small-damping series, and agreement with the independent reference solver
// (verification/reference_solver.cpp) over restitutions, both end criteria and several scales.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "src/calibration.hpp"
#include "verification/reference_solver.hpp"

namespace drumdem {
namespace {

using calibration::damping_for_restitution;
using calibration::dissipation_for_restitution_s;
using calibration::normal_collision;

// Elastic Hertz contact in units of T and L (docs/model.md "Tangential force": the exact constant
// of t_n): duration (4/5)^{3/5} B(2/5, 1/2) = 3.2180654597, maximum overlap (5/4)^{2/5}.
TEST(Calibration, ElasticCollisionHasTheHertzDurationAndOverlap) {
  const calibration::NormalCollision c = normal_collision(0.0, EndCriterion::overlap);
  EXPECT_NEAR(c.restitution, 1.0, 1e-15);
  EXPECT_NEAR(c.duration, std::pow(0.8, 0.6) * std::beta(0.4, 0.5), 1e-13);
  EXPECT_NEAR(c.max_overlap, std::pow(1.25, 0.4), 1e-14);
  EXPECT_EQ(c.end_overlap, 0.0);
  // without damping the force criterion is the overlap criterion
  EXPECT_EQ(normal_collision(0.0, EndCriterion::force).restitution, c.restitution);
}

// e = 1 - C1 b + C2 b^2 + O(b^3), C1 = (4/5)^{2/5} B(3/5, 3/2) exactly (Ramírez et al. 1999),
// C2 = 0.7982666 (a fit to the exact ODE, docs/model.md): at b = 1e-3 the b^3 term is ~5e-10.
TEST(Calibration, SmallDampingFollowsTheSeries) {
  const double c1 = std::pow(0.8, 0.4) * std::beta(0.6, 1.5), c2 = 0.7982666;
  for (const double b : {1e-3, 2e-3}) {
    const double series = 1 - c1 * b + c2 * b * b;
    EXPECT_NEAR(normal_collision(b, EndCriterion::overlap).restitution, series,
                1e-9 * (b / 1e-3) * (b / 1e-3) * (b / 1e-3))
        << b;
  }
}

TEST(Calibration, TheSolvedDampingGivesTheTargetRestitution) {
  for (const EndCriterion end : {EndCriterion::overlap, EndCriterion::force})
    for (const double e : {0.2, 0.5, 0.9, 0.99}) {
      const double b = damping_for_restitution(e, end);
      EXPECT_NEAR(normal_collision(b, end).restitution, e, 4e-16) << to_string(end) << " e = " << e;
    }
  EXPECT_EQ(damping_for_restitution(1.0, EndCriterion::overlap), 0.0);
}

// The force criterion ends while the surfaces are still deformed (Schwager & Pöschel 2008), and
// sooner than the overlap criterion, with a larger restitution (no attractive phase).
TEST(Calibration, ForceCriterionEndsEarlierWithResidualOverlap) {
  const calibration::NormalCollision o = normal_collision(0.2, EndCriterion::overlap);
  const calibration::NormalCollision f = normal_collision(0.2, EndCriterion::force);
  EXPECT_GT(f.end_overlap, 0.0);
  EXPECT_LT(f.duration, o.duration);
  EXPECT_GT(f.restitution, o.restitution);
  EXPECT_EQ(f.max_overlap, o.max_overlap);  // the same compression
}

// The model's calibration against the reference solver: relative agreement in A to 1e-9 (the
// measured worst case is 6e-13: the reference solves e(b) to its rk8pd tolerance of 1e-13, the
// model to 1e-16).
TEST(Calibration, AgreesWithTheReferenceSolver) {
  struct Contact {
    double m_eff_kg, k_n, v_m_s;
  };
  // two small study discs at 1 m/s (the drum's default calibration), a disc on a stiff wall at
  // 0.3 m/s, and an arbitrary heavy pair at 5 m/s
  const Contact contacts[] = {{1.5707963267948966e-06, 1.0e4, 1.0}, {7.0e-6, 3.0e6, 0.3}, {0.2, 5.0e8, 5.0}};
  double worst = 0;
  for (const Contact& c : contacts)
    for (const EndCriterion end : {EndCriterion::overlap, EndCriterion::force})
      for (const double e : {0.1, 0.3, 0.5, 0.7, 0.8, 0.9, 0.95, 0.99, 0.999}) {
        const double model = dissipation_for_restitution_s(c.m_eff_kg, c.k_n, c.v_m_s, e, end);
        const double reference = verification::solve_dissipation_for_restitution(c.m_eff_kg, c.k_n, c.v_m_s, e, end);
        const double rel = std::abs(model - reference) / reference;
        EXPECT_LT(rel, 1e-9) << to_string(end) << " e = " << e << " m_eff = " << c.m_eff_kg;
        worst = std::max(worst, rel);
      }
  RecordProperty("worst_relative_difference_in_A", std::to_string(worst));
  std::cout << "largest relative difference in A, model vs reference: " << worst << "\n";
}

TEST(Calibration, RefusesWhatItCannotCalibrate) {
  for (const double e : {0.0, -0.5, 1.5, std::nan("")})
    EXPECT_THROW(damping_for_restitution(e, EndCriterion::overlap), std::invalid_argument) << e;
  // below e(b = kMaxDamping): refused, not searched for ever
  const double floor = normal_collision(calibration::kMaxDamping, EndCriterion::overlap).restitution;
  EXPECT_THROW(damping_for_restitution(0.5 * floor, EndCriterion::overlap), std::invalid_argument);
  EXPECT_THROW(dissipation_for_restitution_s(0.0, 1e4, 1.0, 0.9, EndCriterion::overlap), std::invalid_argument);
  EXPECT_THROW(dissipation_for_restitution_s(1e-6, 1e4, -1.0, 0.9, EndCriterion::overlap), std::invalid_argument);
  EXPECT_THROW(normal_collision(-1.0, EndCriterion::overlap), std::invalid_argument);
}

}  // namespace
}  // namespace drumdem
