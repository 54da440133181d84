// Block averaging (src/drum/block_average.hpp) on series whose standard error of the mean is known:
// an AR(1) series x_t = phi x_{t-1} + e_t with stationary variance sigma^2, whose mean has variance
// sigma^2/n [(1+phi)/(1-phi) - 2 phi (1 - phi^n) / (n (1-phi)^2)] (exact; the first term alone for
// large n), white noise (phi = 0), and the degenerate short series.
#include <gtest/gtest.h>

#include <cmath>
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
  EXPECT_NEAR(*b.standard_error, std::sqrt(14.0 / 18.0), 1e-12);
  EXPECT_NE(b.reason.find("independent"), std::string::npos);
}

}  // namespace
}  // namespace drumdem::drum
