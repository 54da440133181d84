// Block averaging (src/drum/block_average.hpp) on series whose standard error of the mean is known:
// an AR(1) series x_t = phi x_{t-1} + e_t with stationary variance sigma^2, whose mean has variance
// sigma^2/n [(1+phi)/(1-phi) - 2 phi (1 - phi^n) / (n (1-phi)^2)] (exact; the first term alone for
// large n), white noise (phi = 0), and the degenerate short series.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "src/drum/block_average.hpp"

namespace drumdem::drum {
namespace {

std::vector<double> ar1(std::size_t n, double phi, double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma * std::sqrt(1 - phi * phi));  // stationary variance sigma^2
  std::vector<double> x(n);
  double v = std::normal_distribution<double>(0.0, sigma)(rng);  // start in the stationary state
  for (std::size_t t = 0; t < n; ++t) {
    v = phi * v + noise(rng);
    x[t] = v + 3.0;  // a mean away from 0
  }
  return x;
}

double ar1_standard_error(std::size_t n, double phi, double sigma) {
  const double nn = static_cast<double>(n);
  return std::sqrt(sigma * sigma / nn *
                   ((1 + phi) / (1 - phi) - 2 * phi * (1 - std::pow(phi, nn)) / (nn * (1 - phi) * (1 - phi))));
}

TEST(BlockAverage, RecoversTheCorrelatedErrorOfAnAr1Series) {
  const std::size_t n = 1 << 16;
  const double phi = 0.8, sigma = 0.5;
  const double exact = ar1_standard_error(n, phi, sigma);
  for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
    const BlockAverage b = block_average(ar1(n, phi, sigma, seed));
    ASSERT_TRUE(b.standard_error && b.n_eff);
    EXPECT_TRUE(b.plateau) << "seed " << seed;
    // the estimate's own error at the chosen level is error_of_error; 3 of it, plus the 10 % by
    // which blocks only a few correlation times long still underestimate (Flyvbjerg & Petersen Fig. 4)
    double own = 0;
    for (const BlockLevel& L : b.levels)
      if (L.block_size == b.block_size) own = L.error_of_error;
    EXPECT_NEAR(*b.standard_error, exact, 3 * own + 0.1 * exact) << "seed " << seed << ", block " << b.block_size;
    // the naive error (independent samples) is low by sqrt((1+phi)/(1-phi)) = 3
    EXPECT_NEAR(b.levels[0].standard_error / exact, 1 / 3.0, 0.03);
    // n_eff = n (naive/SE)^2, near n (1-phi)/(1+phi) = n/9 (the SE band above, squared); treating
    // the samples as independent would give n
    EXPECT_NEAR(*b.n_eff, n * std::pow(b.levels[0].standard_error / *b.standard_error, 2), 1e-6 * n);
    EXPECT_GT(*b.n_eff, 0.5 * n / 9.0);
    EXPECT_LT(*b.n_eff, 2.0 * n / 9.0);
    EXPECT_GT(b.block_size, 4u);  // correlation time (1+phi)/(1-phi) = 9 samples: blocks longer than that
  }
}

// A window of 20 samples (one a rotation, the drum's summary) of a series correlated from one
// sample to the next: blocking alone cannot resolve it (its levels have 10 and 5 blocks, their
// estimates too uncertain to rise above the naive one), the lag-1 widening does. Over 400 series
// with phi = 0.6 (the drum's chi: 0.4-0.7 about its trend): the median ratio of the reported error
// to the exact one, and that of blocking's own level.
TEST(BlockAverage, AShortCorrelatedWindowIsWidenedByItsLag1Autocorrelation) {
  const std::size_t n = 20;
  const double phi = 0.6, sigma = 1.0;
  const double exact = ar1_standard_error(n, phi, sigma);
  std::vector<double> reported, blocking;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const BlockAverage b = block_average(ar1(n, phi, sigma, seed));
    ASSERT_TRUE(b.standard_error && b.ar1_standard_error && b.lag1_autocorrelation);
    for (const BlockLevel& L : b.levels)
      if (L.block_size == b.block_size) blocking.push_back(L.standard_error / exact);
    reported.push_back(*b.standard_error / exact);
    EXPECT_GE(*b.standard_error, b.levels[0].standard_error);  // never below the naive error
    EXPECT_EQ(b.method, *b.ar1_standard_error > blocking.back() * exact ? "lag-1 (AR(1))" : "blocking");
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  // phi from 20 samples after the bias correction (block_average.cpp) still leaves the widened
  // error ~10 % low (the naive error about the sample mean is low too); blocking alone is low by
  // about the naive factor sqrt((1-phi)/(1+phi)) = 0.5
  std::printf("median ratio to the exact error: reported %.3f, blocking alone %.3f\n", median(reported),
              median(blocking));
  EXPECT_GT(median(reported), 0.8);
  EXPECT_LT(median(reported), 1.2);
  EXPECT_LT(median(blocking), 0.65);
  // white noise of the same length is not widened beyond a few per cent (phi < 0 is taken as 0)
  std::vector<double> white;
  for (std::uint64_t seed = 1; seed <= 400; ++seed)
    white.push_back(*block_average(ar1(n, 0.0, sigma, seed)).standard_error / ar1_standard_error(n, 0.0, sigma));
  std::printf("white noise: median ratio %.3f\n", median(white));
  EXPECT_GT(median(white), 0.9);
  EXPECT_LT(median(white), 1.15);
}

TEST(BlockAverage, WhiteNoiseKeepsTheNaiveError) {
  const std::size_t n = 1 << 14;
  const BlockAverage b = block_average(ar1(n, 0.0, 1.0, 5));
  ASSERT_TRUE(b.standard_error);
  EXPECT_NEAR(*b.standard_error, 1 / std::sqrt(static_cast<double>(n)), 0.1 / std::sqrt(static_cast<double>(n)));
  EXPECT_NEAR(*b.n_eff / static_cast<double>(n), 1.0, 0.25);
}

TEST(BlockAverage, OneSampleHasNoStandardErrorAndSaysWhy) {
  const BlockAverage one = block_average({0.2});
  ASSERT_TRUE(one.mean);
  EXPECT_DOUBLE_EQ(*one.mean, 0.2);
  EXPECT_FALSE(one.standard_error);
  EXPECT_FALSE(one.n_eff);
  EXPECT_NE(one.reason.find("single sample"), std::string::npos);
  const BlockAverage none = block_average({});
  EXPECT_FALSE(none.mean);
  EXPECT_FALSE(none.standard_error);
}

TEST(BlockAverage, ShortSeriesAreTreatedAsIndependentAndSaySo) {
  const BlockAverage b = block_average({1.0, 2.0, 4.0});
  ASSERT_TRUE(b.standard_error);
  EXPECT_EQ(b.block_size, 1u);
  EXPECT_FALSE(b.plateau);
  // mean 7/3, sum of squares about it 14/3: SE = sqrt(14/3 / 2 / 3)
  // mean 7/3, deviations -4/3, -1/3, 5/3: lag-1 sum 4/9 - 5/9 < 0, so no widening
  EXPECT_NEAR(*b.standard_error, std::sqrt(14.0 / 18.0), 1e-12);
  EXPECT_NEAR(*b.lag1_autocorrelation, (-1.0 / 9) / (14.0 / 3), 1e-12);
  EXPECT_EQ(b.method, "blocking");
  EXPECT_NE(b.reason.find("independent"), std::string::npos);
}

// A window that drifts (a straight line: r -> 1) widens to the cap and says its error is a lower
// bound; an AR(1) series of moderate phi, long enough for blocking's plateau, is no lower bound.
TEST(BlockAverage, AWideningAtItsCapIsALowerBoundAndSaysSo) {
  std::vector<double> line(21);
  for (std::size_t i = 0; i < line.size(); ++i) line[i] = 0.2 + 0.003 * static_cast<double>(i);
  const BlockAverage b = block_average(line);
  ASSERT_TRUE(b.standard_error);
  EXPECT_EQ(b.method, "lag-1 (AR(1))");
  EXPECT_TRUE(b.lower_bound);
  EXPECT_NE(b.reason.find("at its cap"), std::string::npos) << b.reason;
  // naive error times sqrt(1.95/0.05), the cap's factor 6.2
  EXPECT_NEAR(*b.standard_error, b.levels[0].standard_error * std::sqrt(1.95 / 0.05), 1e-12);
  const BlockAverage a = block_average(ar1(1 << 14, 0.5, 1.0, 3));
  EXPECT_TRUE(a.plateau);
  EXPECT_FALSE(a.lower_bound) << a.reason;
}

}  // namespace
}  // namespace drumdem::drum
