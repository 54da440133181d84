// The contact law under prescribed kinematics, no integrator involved (MercuryDPM-style unit tests).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "src/contact_law.hpp"
#include "src/error.hpp"
#include "src/force_kernel.hpp"
#include "src/system.hpp"

namespace drumdem {
namespace {

TEST(ContactLaw, StiffnessMatchesPublicCaseP1Derived) {
  // P1 "derived": Y_eff = 5494505.49451, R_eff = 0.5 mm, k_n = 163814.503846
  const double y = contact::plane_modulus(1e7, 0.3);
  const double k = contact::hertz_stiffness(y, y, contact::effective_radius(1e-3, 1e-3));
  EXPECT_NEAR(k, 163814.503846, 1e-6);
}

TEST(ContactLaw, ConcaveWallEffectiveRadius) {
  // P6 derived R_eff = 0.00152284263959 for r = 1.5 mm against R_drum = 0.1 m
  EXPECT_NEAR(contact::effective_radius(1.5e-3, -0.1), 0.00152284263959, 1e-14);  // 12 digits given
  EXPECT_DOUBLE_EQ(contact::effective_radius(1.5e-3, std::numeric_limits<double>::infinity()), 1.5e-3);
}

TEST(ContactLaw, TangentialStiffnessMatchesP7) {
  // P7 derived k_t = 401.381861107 with C_tn = 3.21, m = 3.14159265359e-6, k_n = 231668.693053, v_n0 = cos 30°
  const double f = contact::tangential_factor(3.21, 3.14159265359e-06, 231668.693053);
  EXPECT_NEAR(contact::tangential_stiffness(f, std::cos(M_PI / 6)), 401.381861107, 1e-6);
}

TEST(ContactLaw, NormalForceIsKuwabaraKono) {
  const double k = 2e5, eta = 0.5, xi = 3e-5, v = -0.4;
  EXPECT_DOUBLE_EQ(contact::normal_force(k, eta, xi, v), k * std::pow(xi, 1.5) + eta * std::sqrt(xi) * v);
  EXPECT_DOUBLE_EQ(contact::normal_elastic_energy(k, xi), 0.4 * k * std::pow(xi, 2.5));
}

TEST(ContactLaw, CoulombCapAndTruncation) {
  const double kt = 400, mu = 0.5, fn = 0.01;
  EXPECT_DOUBLE_EQ(contact::tangential_force(kt, 1e-6, mu, fn), -kt * 1e-6);  // stick
  EXPECT_DOUBLE_EQ(contact::tangential_force(kt, 1.0, mu, fn), -mu * fn);     // slip, capped
  EXPECT_DOUBLE_EQ(contact::tangential_force(kt, -1.0, mu, fn), mu * fn);
  EXPECT_DOUBLE_EQ(contact::tangential_force(kt, 1.0, mu, -0.3), 0.0);  // attractive F_n: no friction
  EXPECT_DOUBLE_EQ(contact::truncate_spring(1 / kt, 1.0, mu, fn), mu * fn / kt);
  EXPECT_DOUBLE_EQ(contact::truncate_spring(1 / kt, -1.0, mu, fn), -mu * fn / kt);
  EXPECT_EQ(contact::truncate_spring(1 / kt, 1e-6, mu, fn), 1e-6);  // stick: untouched
  EXPECT_EQ(contact::truncate_spring(1 / kt, 1.0, mu, -0.3), 0.0);  // attractive F_n: no spring
  EXPECT_EQ(contact::truncate_spring(0.0, 1e-6, mu, fn), 0.0);      // no spring (k_t = 0, 1/k_t stored as 0)
}

// A kernel with two discs pressed together, for forces under prescribed kinematics.
System two_discs(double gap_m, double vx_rel, double mu, EndCriterion end, double a_s) {
  KernelSetup k;
  k.materials = {{"m", 1e7, 0.3, a_s}};
  k.species = {{"s", 1e-3, 1000, 0}};
  k.contact.friction_mu = mu;
  k.contact.end = end;
  PairList pairs;
  pairs.add(0, 1);
  return System(ForceKernel(k, {0, 0}), {Disc{0, 0}, Disc{2e-3 - gap_m, 0, vx_rel, 0, 0, 0}}, pairs);
}

TEST(ForceKernel, NewtonsThirdLawAndTorques) {
  System sys = two_discs(2e-5, -0.3, 0.5, EndCriterion::overlap, 2e-6);
  auto s = sys.state().view();
  s.vy()[1] = 0.2;     // tangential relative motion
  s.zeta()[0] = 1e-7;  // a small stretched spring
  Rates r(sys.state().layout());
  sys.evaluate(sys.state().view(), 0, r.view());
  const auto& d = sys.kernel().discs();
  const auto v = r.view();
  EXPECT_NEAR(v.ax()[0] * d.mass_kg[0] + v.ax()[1] * d.mass_kg[1], 0, 1e-18);
  EXPECT_NEAR(v.ay()[0] * d.mass_kg[0] + v.ay()[1] * d.mass_kg[1], 0, 1e-18);
  EXPECT_LT(v.ax()[0], 0);  // disc 0 is pushed away from disc 1 (on its +x side)
  // Equal discs: equal torques from the one tangential force (lever arm = radius).
  EXPECT_DOUBLE_EQ(v.alpha()[0], v.alpha()[1]);
  EXPECT_NE(v.alpha()[0], 0);
  EXPECT_NE(v.slip()[0], 0);
}

TEST(ForceKernel, ForceCriterionClampsAttraction) {
  // Separating fast at a small overlap: the dashpot outweighs the spring.
  System ov = two_discs(1e-7, 1.0, 0, EndCriterion::overlap, 2e-6);
  System fo = two_discs(1e-7, 1.0, 0, EndCriterion::force, 2e-6);
  Rates a(ov.state().layout()), b(fo.state().layout());
  ov.evaluate(ov.state().view(), 0, a.view());
  fo.evaluate(fo.state().view(), 0, b.view());
  EXPECT_GT(a.view().ax()[0], 0);  // attractive: disc 0 pulled towards disc 1 (+x)
  EXPECT_EQ(b.view().ax()[0], 0);
}

TEST(ForceKernel, OverlapBeyondLimitIsAnInstability) {
  EXPECT_THROW(two_discs(1.2e-3, 0, 0, EndCriterion::overlap, 0), InstabilityError);
}

TEST(ForceKernel, BadMaterialNamesTheKey) {
  KernelSetup k;
  k.materials = {{"m", -1, 0.3, 0}};
  k.species = {{"s", 1e-3, 1000, 0}};
  try {
    ForceKernel kernel(k, {0});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("youngs_modulus_pa"), std::string::npos) << e.what();
  }
}

TEST(System, ReplacePairsKeepsHistoryByIdentity) {
  System sys = two_discs(2e-5, -0.3, 0.5, EndCriterion::overlap, 0);
  sys.state().view().zeta()[0] = 3e-8;
  const double kt = sys.history().k_t[0];
  ASSERT_GT(kt, 0);
  PairList bigger;
  bigger.add(0, 2);  // a wall-less scene: index 2 would be a wall; here just a different identity
  bigger.add(0, 1);
  sys.replace_pairs(bigger);
  EXPECT_EQ(sys.state().view().zeta()[0], 0);
  EXPECT_EQ(sys.state().view().zeta()[1], 3e-8);
  EXPECT_EQ(sys.history().k_t[1], kt);
}

}  // namespace
}  // namespace drumdem
