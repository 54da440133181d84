// Tests of the high-accuracy 1-D reference collision solver (verification/reference_solver.hpp)
// against the closed forms and series of docs/verification.md and the published cases
// tests/data/public_cases.json (computed independently, docs/verification.md "The 1-D reference"). Each tolerance says
// where it comes from: the solver's eps, the published rounding, or the next term of a series.
#include "verification/reference_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace dv = drumdem::verification;
using nlohmann::json;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kHertzDurationConstant = 3.2180654597;  // (4/5)^(3/5) B(2/5,1/2), docs/verification.md
constexpr double kC1 = 1.1534488581;                     // docs/verification.md "Closed forms"
constexpr double kC2 = 0.7982666;                        // docs/verification.md "Closed forms" (fit, +-1e-7)

dv::ReferenceInputs normal_inputs(double m_eff_kg, double k_n, double eta_n, double v_n0_m_s, dv::EndCriterion end) {
  dv::ReferenceInputs in;
  in.m_eff_kg = m_eff_kg;
  in.k_n = k_n;
  in.eta_n = eta_n;
  in.v_n0_m_s = v_n0_m_s;
  in.end = end;
  return in;
}

// Unit problem with dimensionless damping b: m_eff = k_n = v = 1 gives L = T = 1 and b = eta_n.
double restitution_at(double b, dv::EndCriterion end) {
  return dv::solve_reference_collision(normal_inputs(1.0, 1.0, b, 1.0, end)).e_n;
}

json load_public_cases() {
  std::ifstream f(std::string(DRUMDEM_TEST_DATA) + "/public_cases.json");
  if (!f) throw std::runtime_error("cannot open public_cases.json");
  return json::parse(f);
}

// Relative error, or absolute error against `scale` when the published value is 0.
double relative_error(double got, double want, double scale) {
  const double denom = (want != 0.0) ? std::abs(want) : std::abs(scale);
  return std::abs(got - want) / denom;
}

// ------------------------------------------------------------------------------------------
// Elastic Hertz contact: closed forms of docs/verification.md "Closed forms"

TEST(ReferenceSolver, ElasticHertzMatchesClosedForms) {
  struct Case {
    double m, k, v;
  };
  for (const Case c : {Case{1.0, 1.0, 1.0}, Case{2.73622585958e-06, 17944979.8006, 0.1},
                       Case{7.06858347058e-06, 285887.299883, 3.0}}) {
    for (const auto end : {dv::EndCriterion::overlap, dv::EndCriterion::force}) {
      const auto r = dv::solve_reference_collision(normal_inputs(c.m, c.k, 0.0, c.v, end));
      // C = (4/5)^(3/5) sqrt(pi) Gamma(2/5)/Gamma(9/10), the full-precision form of 3.2180654597
      const double C = std::pow(0.8, 0.6) * std::sqrt(kPi) * std::tgamma(0.4) / std::tgamma(0.9);
      const double t_c_s = C * std::pow(c.m / c.k, 0.4) * std::pow(c.v, -0.2);
      const double xi_max_m = std::pow(5.0 * c.m * c.v * c.v / (4.0 * c.k), 0.4);
      EXPECT_NEAR(r.t_c_s / t_c_s, 1.0, 1e-12);
      EXPECT_NEAR(r.t_c_s / r.elastic_duration_s, 1.0, 1e-12);
      EXPECT_NEAR(r.xi_max_m / xi_max_m, 1.0, 1e-12);
      EXPECT_NEAR(r.t_xi_max_s / (0.5 * r.elastic_duration_s), 1.0, 1e-12);
      EXPECT_NEAR(r.e_n, 1.0, 1e-12);
      EXPECT_EQ(r.xi_end_m, 0.0);
    }
  }
}

TEST(ReferenceSolver, ElasticDurationConstantFromBetaFunction) {
  // t_c(m=k=v=1) = C = (4/5)^(3/5) sqrt(pi) Gamma(2/5)/Gamma(9/10)  (docs/verification.md "Closed forms")
  const double c = std::pow(0.8, 0.6) * std::sqrt(kPi) * std::tgamma(0.4) / std::tgamma(0.9);
  const auto r = dv::solve_reference_collision(normal_inputs(1, 1, 0, 1, dv::EndCriterion::overlap));
  EXPECT_NEAR(r.elastic_duration_s, c, 1e-14);
  EXPECT_NEAR(r.elastic_duration_s, kHertzDurationConstant, 1e-10);
}

// ------------------------------------------------------------------------------------------
// Published cases P1..P8

struct CaseRun {
  std::string id;
  std::map<std::string, double> got;    // same keys as "outputs"
  std::map<std::string, double> scale;  // scale for absolute errors of zero outputs
};

CaseRun run_public_case(const json& c) {
  const json& inp = c.at("inputs");
  const json& der = c.at("derived");
  const json& out = c.at("outputs");

  const double v = inp.at("impact_speed").get<double>();
  const double angle_rad = inp.at("impact_angle_deg").get<double>() * kPi / 180.0;
  const double r_i = inp.at("r_i").get<double>();
  const double omega0 = inp.value("omega0", 0.0);
  const double v_t0 = v * std::sin(angle_rad);

  dv::ReferenceInputs in;
  in.m_eff_kg = der.at("m_eff").get<double>();
  in.k_n = der.at("k_n").get<double>();
  in.eta_n = der.at("eta_n").get<double>();
  in.v_n0_m_s = v * std::cos(angle_rad);
  in.end =
      (inp.at("end_criterion").get<std::string>() == "force") ? dv::EndCriterion::force : dv::EndCriterion::overlap;
  in.mu = inp.value("mu", 0.0);
  in.k_t = der.value("k_t", 0.0);
  in.v_s0_m_s = out.contains("v_s0") ? out.at("v_s0").get<double>() : v_t0 + r_i * omega0;
  const double m_i = der.at("m_i").get<double>();
  const double I = der.value("I", 0.5 * m_i * r_i * r_i);         // disc: I = m r^2 / 2
  in.tangential_inverse_mass_per_kg = 1.0 / m_i + r_i * r_i / I;  // = 3/m_i (docs/model.md "Tangential force")

  const auto r = dv::solve_reference_collision(in);
  CaseRun run;
  run.id = c.at("id").get<std::string>();
  run.got = {{"t_c", r.t_c_s},
             {"xi_max", r.xi_max_m},
             {"t_xi_max", r.t_xi_max_s},
             {"e_n", r.e_n},
             {"xi_end", r.xi_end_m},
             {"t_hertz_elastic", r.elastic_duration_s},
             {"v_s0", in.v_s0_m_s},
             {"v_s_final", r.v_s_final_m_s},
             // Schema: F_t acts along +x on the disc, lever arm r_i (torque r_i F_t, omega ccw)
             {"v_t_final", v_t0 + r.tangential_impulse_Ns / m_i},
             {"omega_final", omega0 + r_i * r.tangential_impulse_Ns / I},
             {"e_t", in.v_s0_m_s != 0.0 ? -r.v_s_final_m_s / in.v_s0_m_s : 0.0}};
  run.scale = {{"xi_end", r.xi_max_m}};
  run.got["b"] = dv::dimensionless_damping(in.m_eff_kg, in.k_n, in.eta_n, in.v_n0_m_s);
  return run;
}

TEST(ReferenceSolver, ReproducesPublicCases) {
  const json data = load_public_cases();
  ASSERT_EQ(data.at("cases").size(), 8u);
  std::map<std::string, double> worst;  // largest relative error per output class
  for (const json& c : data.at("cases")) {
    const CaseRun run = run_public_case(c);
    SCOPED_TRACE(run.id);
    std::map<std::string, double> want;
    for (const auto& [key, value] : c.at("outputs").items()) want[key] = value.get<double>();
    want["b"] = c.at("derived").at("b").get<double>();
    for (const auto& [key, value] : want) {
      ASSERT_TRUE(run.got.count(key)) << "no solver value for output " << key;
      const double scale = run.scale.count(key) ? run.scale.at(key) : 1.0;
      const double err = relative_error(run.got.at(key), value, scale);
      // The published values are rounded to 12 significant digits (<= 5e-12 relative) from a solve
      // at eps 1e-13, ours at the same eps: 1e-11 (measured <= 4.5e-12).
      EXPECT_LT(err, 1e-11) << run.id << " " << key << ": got " << run.got.at(key) << ", published " << value;
      worst[key] = std::max(worst[key], err);
    }
  }
  std::cout << "[ reference ] max relative error per output class vs public_cases.json:\n";
  for (const auto& [key, err] : worst) std::cout << "    " << key << ": " << err << "\n";
}

// ------------------------------------------------------------------------------------------
// Small-dissipation series (docs/verification.md "Closed forms")

TEST(ReferenceSolver, FirstCoefficientIsExact) {
  // C1 = sqrt(pi) Gamma(3/5) / (2^(1/5) 5^(2/5) Gamma(21/10)) (docs/verification.md, Ramirez et al. 1999)
  const double c1 = std::sqrt(kPi) * std::tgamma(0.6) / (std::pow(2.0, 0.2) * std::pow(5.0, 0.4) * std::tgamma(2.1));
  EXPECT_NEAR(c1, kC1, 1e-10);
  for (const auto end : {dv::EndCriterion::overlap, dv::EndCriterion::force}) {
    // (1 + C2 b^2 - e_series)/b = C1 + O(b^(3/2)); b = 1e-6 leaves < 1e-9
    const double b = 1e-6;
    EXPECT_NEAR((1.0 + kC2 * b * b - dv::restitution_series(b, end)) / b, c1, 1e-9);
    EXPECT_EQ(dv::restitution_series(0.0, end), 1.0);
  }
  // The solver against the exact C1: (1 + C2 b^2 - e)/b = C1 + h6 b^2 + ... (overlap criterion);
  // at b = 1e-5 the remainder is 5e-11 and the solver's ~1e-15 absolute error adds 1e-10.
  const double b = 1e-5;
  EXPECT_NEAR((1.0 + kC2 * b * b - restitution_at(b, dv::EndCriterion::overlap)) / b, c1, 1e-9);
}

TEST(ReferenceSolver, TwoTermSeriesHoldsToOrderB3) {
  // e - (1 - C1 b + C2 b^2 [+ 4/15 b^(5/2) for the force criterion]) = b^3 (h6 [+ h7 b^(1/2)] + h8 b + R)
  // with h6 = -0.522883, h7 = -0.46145 (force), h8 = 0.34874 (docs/verification.md). The band on R comes from
  // the next terms and the fits: overlap h10 b^2 = -0.233 b^2 (bound 0.3 b^2); force the b^(9/2) term
  // of docs/model.md, coefficient 0.37-0.44 (bound 0.6 b^(3/2)); C2 known to 1e-7 gives 1e-7/b
  // (bound 1.5e-7/b); h6 and h8 to 1e-6 and 1e-4 b. Measured R: -3e-5 .. -2.2e-3 (overlap), up to
  // 1.2e-2 at b = 0.1 (force).
  for (const auto end : {dv::EndCriterion::overlap, dv::EndCriterion::force}) {
    for (const double b : {1e-3, 3e-3, 1e-2, 3e-2, 1e-1}) {
      SCOPED_TRACE(b);
      const bool force = end == dv::EndCriterion::force;
      double series = 1.0 - kC1 * b + kC2 * b * b;
      if (force) series += (4.0 / 15.0) * std::pow(b, 2.5);
      const double ratio = (restitution_at(b, end) - series) / std::pow(b, 3);
      const double predicted = -0.522883 + 0.34874 * b + (force ? -0.46145 * std::sqrt(b) : 0.0);
      const double band = 1.5e-7 / b + 1e-6 + 1e-4 * b + (force ? 0.6 * std::pow(b, 1.5) : 0.3 * b * b);
      EXPECT_NEAR(ratio, predicted, band);
    }
  }
}

TEST(ReferenceSolver, FullSeriesMatchesSolver) {
  // Truncation error of the series through b^4. Overlap: next term -0.233 b^5 (measured -0.22 .. -0.27
  // b^5 where the fit floor does not dominate; bound 0.5 b^5). Force: the solver shows a b^(9/2) term
  // (coefficient +0.37 .. +0.44, measured; docs/verification.md); bound b^(9/2).
  // The fitted C2 (+-1e-7, docs/verification.md) limits the series to ~1e-7 b^2 at the smallest b.
  for (const double b : {1e-3, 3e-3, 1e-2, 3e-2, 1e-1}) {
    SCOPED_TRACE(b);
    const double fit_floor = 1e-7 * b * b;
    const double e_overlap = restitution_at(b, dv::EndCriterion::overlap);
    EXPECT_LT(std::abs(e_overlap - dv::restitution_series(b, dv::EndCriterion::overlap)),
              0.5 * std::pow(b, 5) + fit_floor);
    const double e_force = restitution_at(b, dv::EndCriterion::force);
    EXPECT_LT(std::abs(e_force - dv::restitution_series(b, dv::EndCriterion::force)), std::pow(b, 4.5) + fit_floor);
    // Delayed recovery (Schwager & Pöschel 2008): e_force - e_overlap = (4/15) b^(5/2) + h7 b^(7/2) + ...,
    // h7 = -0.46145 (docs/verification.md): the deviation is -0.46 b at small b (measured -0.417 b at b = 0.1).
    EXPECT_NEAR((e_force - e_overlap) / std::pow(b, 2.5), 4.0 / 15.0, 0.5 * b);
  }
}

TEST(ReferenceSolver, ForceCriterionEndsAtZeroForce) {
  // At the end x + b x' = 0, i.e. xi_end = (3/2) A |V_n(end)| = b L e  (docs/verification.md "Closed forms")
  const double b = 0.2;
  const auto r = dv::solve_reference_collision(normal_inputs(1, 1, b, 1, dv::EndCriterion::force));
  EXPECT_NEAR(r.xi_end_m, b * r.e_n, 1e-13);
  const auto o = dv::solve_reference_collision(normal_inputs(1, 1, b, 1, dv::EndCriterion::overlap));
  EXPECT_LT(r.t_c_s, o.t_c_s);
  EXPECT_GT(r.e_n, o.e_n);
  EXPECT_EQ(r.xi_max_m, o.xi_max_m);  // identical trajectory up to the end
}

// ------------------------------------------------------------------------------------------
// Tangential limits (docs/verification.md "Tangential limits")

TEST(ReferenceSolver, GrossSlidingImpulseIsMuTimesNormalImpulse) {
  // tan(theta) >= 3: sliding throughout, P_t = -mu P_n, P_n = m v_n0 (1 + e_n),
  // Delta v_s = -3 mu (1 + e_n) v_n0 (disc, M_t = 3/m)  (docs/verification.md "Tangential limits").
  const double m = 3.14159265359e-06, k_n = 231668.693053, v_n0 = 0.2, mu = 0.5;
  auto make = [&](double A_s, dv::EndCriterion end) {
    auto in = normal_inputs(m, k_n, 1.5 * A_s * k_n, v_n0, end);
    in.mu = mu;
    in.k_t = 401.381861107;
    in.v_s0_m_s = 4.0 * v_n0;
    in.tangential_inverse_mass_per_kg = 3.0 / m;
    return in;
  };
  for (const auto end : {dv::EndCriterion::overlap, dv::EndCriterion::force}) {
    // Elastic: slip from the first instant (cap ~ t^(3/2) loses against the spring ~ t).
    const auto in = make(0.0, end);
    const auto r = dv::solve_reference_collision(in);
    EXPECT_NEAR(r.v_s_final_m_s, in.v_s0_m_s - 3.0 * mu * (1.0 + r.e_n) * v_n0, 1e-12);
    EXPECT_NEAR(r.tangential_impulse_Ns / (-mu * m * (1.0 + r.e_n) * v_n0), 1.0, 1e-12);
  }
  {
    // Damped, force criterion: a short initial stick phase (cap ~ t^(1/2) wins at first) makes the
    // impulse ratio slightly smaller than 1.
    const auto r = dv::solve_reference_collision(make(2e-6, dv::EndCriterion::force));
    const double ratio = r.tangential_impulse_Ns / (-mu * m * (1.0 + r.e_n) * v_n0);
    EXPECT_LT(ratio, 1.0);
    EXPECT_GT(ratio, 1.0 - 4e-8);  // measured 1 - 7.7e-9; the bound is 5x that
  }
  {
    // Damped, overlap criterion: the attractive tail (F_n < 0, cap 0) lowers P_n but not P_t,
    // so P_t exceeds mu P_n.
    const auto r = dv::solve_reference_collision(make(2e-6, dv::EndCriterion::overlap));
    EXPECT_GT(r.tangential_impulse_Ns / (-mu * m * (1.0 + r.e_n) * v_n0), 1.0);
  }
}

TEST(ReferenceSolver, TangentialPartDoesNotChangeNormalSolution) {
  const double m = 2.12057504117e-05, k_n = 28373504.3678;
  auto in = normal_inputs(m, k_n, 8.51205131035, 0.5, dv::EndCriterion::overlap);
  const auto normal_only = dv::solve_reference_collision(in);
  in.mu = 0.5;
  in.k_t = 22101.9580151;
  in.v_s0_m_s = 0.416025403784;
  in.tangential_inverse_mass_per_kg = 3.0 / m;
  const auto full = dv::solve_reference_collision(in);
  EXPECT_NEAR(full.e_n, normal_only.e_n, 1e-12);
  EXPECT_NEAR(full.t_c_s / normal_only.t_c_s, 1.0, 1e-12);
  EXPECT_NEAR(full.xi_max_m / normal_only.xi_max_m, 1.0, 1e-12);
  EXPECT_EQ(normal_only.v_s_final_m_s, 0.0);
  EXPECT_NE(full.v_s_final_m_s, in.v_s0_m_s);
}

// ------------------------------------------------------------------------------------------
// Dissipation for a target restitution

TEST(ReferenceSolver, DissipationForRestitutionRoundTrips) {
  const double m_eff = 1.57079632679e-06, k_n = 163814.503846, v = 1.0;  // two small discs (P1)
  for (const auto end : {dv::EndCriterion::overlap, dv::EndCriterion::force}) {
    const double A_s = dv::solve_dissipation_for_restitution(m_eff, k_n, v, 0.9, end);
    EXPECT_GT(A_s, 0.0);
    const auto r = dv::solve_reference_collision(normal_inputs(m_eff, k_n, 1.5 * A_s * k_n, v, end));
    EXPECT_NEAR(r.e_n, 0.9, 1e-10);
  }
  EXPECT_EQ(dv::solve_dissipation_for_restitution(m_eff, k_n, v, 1.0, dv::EndCriterion::overlap), 0.0);
}

// ------------------------------------------------------------------------------------------
// Bad inputs

void expect_invalid(const dv::ReferenceInputs& in, const std::string& field) {
  try {
    dv::solve_reference_collision(in);
    ADD_FAILURE() << "no exception for bad " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(ReferenceSolver, BadInputsThrow) {
  const auto good = normal_inputs(1.0, 1.0, 0.1, 1.0, dv::EndCriterion::overlap);
  auto in = good;
  in.m_eff_kg = 0.0;
  expect_invalid(in, "m_eff_kg");
  in = good;
  in.k_n = -1.0;
  expect_invalid(in, "k_n");
  in = good;
  in.eta_n = -0.1;
  expect_invalid(in, "eta_n");
  in = good;
  in.v_n0_m_s = 0.0;
  expect_invalid(in, "v_n0_m_s");
  in = good;
  in.v_n0_m_s = std::nan("");
  expect_invalid(in, "v_n0_m_s");
  in = good;
  in.mu = -0.5;
  expect_invalid(in, "mu");
  in = good;
  in.k_t = -1.0;
  expect_invalid(in, "k_t");
  in = good;
  in.rel_tol = 0.0;
  expect_invalid(in, "rel_tol");
  in = good;
  in.mu = 0.5;
  in.k_t = 1.0;
  in.v_s0_m_s = 0.1;
  in.tangential_inverse_mass_per_kg = 0.0;  // needed once the tangential part is active
  expect_invalid(in, "tangential_inverse_mass_per_kg");

  EXPECT_THROW(dv::solve_dissipation_for_restitution(1, 1, 1, 0.0, dv::EndCriterion::overlap), std::invalid_argument);
  EXPECT_THROW(dv::solve_dissipation_for_restitution(1, 1, 1, 1.1, dv::EndCriterion::overlap), std::invalid_argument);
  EXPECT_THROW(dv::solve_dissipation_for_restitution(-1, 1, 1, 0.9, dv::EndCriterion::overlap), std::invalid_argument);
  EXPECT_THROW(dv::dimensionless_damping(1, 0, 1, 1), std::invalid_argument);
  EXPECT_THROW(dv::restitution_series(-0.1, dv::EndCriterion::overlap), std::invalid_argument);
}

}  // namespace
