// Measured order of velocity Verlet on the public cases over a dt ladder (t_c/25 ... t_c/1600),
// against the orders theory gives (docs/model.md "Time integration", docs/integrators.md "Why no
// integrator reaches its nominal order"):
//  elastic head-on (P5): t_c and xi_max at 2, Verlet's global order (the t^(3/2) onset of the Hertz
//   force costs a step O(dt^(5/2)), above it); band 2 +- 0.1, the least-squares slope's scatter over
//   this ladder (measured 1.99, 1.98). e_n at 3.5: not derived here, measured (3.51) and explained by
//   the t^(3/2) onset setting the conservative scheme's rebound error; band 3.5 +- 0.3.
//  damped head-on (P1, P2): t_c at 2 (measured 2.13); band 1.9-2.4, the upper side wider because
//   the dashpot's onset term adds a decaying dt^(3/2) part that steepens the fit over coarse rungs.
//   e_n between 1.5 (the sqrt(xi) dashpot term, t^(1/2) at onset: the onset step's error is
//   O(dt^(3/2)); Danby et al. 2013, Comput. Chem. Eng. 58, 211) and 2; its error changes sign
//   between t_c/50 and t_c/100 (r^2 0.89, measured 1.67), so the band is widened to 1.3-2.5.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/test_helpers.hpp"
#include "verification/collision_report.hpp"
#include "verification/collision_run.hpp"
#include "verification/convergence.hpp"

namespace drumdem::verification {
namespace {

OrderFit measured_order(const std::string& id, const std::string& output) {
  std::vector<double> dt, err;
  for (double n : {25.0, 50.0, 100.0, 200.0, 400.0, 800.0, 1600.0}) {
    CollisionOptions opt;
    opt.steps_per_tc = n;
    const CollisionOutcome o = run_collision(testing::public_case(id), opt);
    dt.push_back(o.dt_s);
    err.push_back(relative_error(o.measured.at(output), o.reference.at(output)));
  }
  const OrderFit f = fit_order(dt, err);
  std::printf("verlet %s %-7s measured order %.3f (r^2 %.3f)\n", id.c_str(), output.c_str(), f.order, f.r_squared);
  return f;
}

TEST(VerletOrder, ElasticHeadOn) {
  const OrderFit tc = measured_order("P5", "t_c");
  EXPECT_GT(tc.order, 1.9);
  EXPECT_LT(tc.order, 2.1);
  const OrderFit xm = measured_order("P5", "xi_max");
  EXPECT_GT(xm.order, 1.9);
  EXPECT_LT(xm.order, 2.1);
  const OrderFit en = measured_order("P5", "e_n");
  EXPECT_GT(en.order, 3.2);
  EXPECT_LT(en.order, 3.8);
}

TEST(VerletOrder, DampedHeadOn) {
  for (const char* id : {"P1", "P2"}) {
    const OrderFit tc = measured_order(id, "t_c");
    EXPECT_GT(tc.order, 1.9);
    EXPECT_LT(tc.order, 2.4);
    const OrderFit en = measured_order(id, "e_n");
    EXPECT_GT(en.order, 1.3);
    EXPECT_LT(en.order, 2.5);
  }
}

}  // namespace
}  // namespace drumdem::verification
