// Block averaging of a correlated series (src/drum/block_average.hpp; Flyvbjerg & Petersen 1989).
#include "src/drum/block_average.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace drumdem::drum {

BlockAverage block_average(const std::vector<double>& series) {
  BlockAverage r;
  r.samples = series.size();
  if (series.empty()) {
    r.reason = "no samples in the window";
    return r;
  }
  double sum = 0;
  for (double x : series) sum += x;
  r.mean = sum / static_cast<double>(series.size());
  if (series.size() < 2) {
    r.reason = "a single sample: no standard error can be estimated from one sample";
    return r;
  }
  // Flyvbjerg & Petersen eqs. (20)-(28): at each level the naive standard error of the blocked
  // series, c0 / (n' - 1) with c0 its variance about the mean, and that estimate's error.
  std::vector<double> x = series;
  std::size_t block = 1;
  while (x.size() >= 2) {
    const double n = static_cast<double>(x.size());
    double c0 = 0;
    for (double v : x) c0 += (v - *r.mean) * (v - *r.mean);
    c0 /= n;
    const double s = std::sqrt(c0 / (n - 1));
    r.levels.push_back({block, x.size(), s, s / std::sqrt(2 * (n - 1))});
    std::vector<double> half(x.size() / 2);  // an odd last sample is dropped (eq. 20)
    for (std::size_t i = 0; i < half.size(); ++i) half[i] = 0.5 * (x[2 * i] + x[2 * i + 1]);
    x = std::move(half);
    block *= 2;
  }
  std::size_t considered = 1;  // level 0 always; later ones while they keep kMinBlocks blocks
  while (considered < r.levels.size() && r.levels[considered].blocks >= kMinBlocks) ++considered;
  std::size_t chosen = considered - 1;
  for (std::size_t b = 0; b < considered; ++b) {
    bool exceeded = false;
    for (std::size_t c = b + 1; c < considered; ++c)
      exceeded = exceeded || r.levels[c].standard_error - r.levels[c].error_of_error >
                                 r.levels[b].standard_error + r.levels[b].error_of_error;
    if (!exceeded) {
      chosen = b;
      r.plateau = considered > 1 && b + 1 < considered;
      break;
    }
  }
  if (!r.plateau)
    r.reason = considered == 1
                   ? "too few samples for blocks of more than one (fewer than " + std::to_string(2 * kMinBlocks) +
                         "): the samples are treated as independent but for their lag-1 autocorrelation"
                   : "no plateau: the estimate still rises at the largest block size with " +
                         std::to_string(kMinBlocks) + " blocks, so it is a lower bound";
  const BlockLevel& L = r.levels[chosen];
  r.block_size = L.block_size;
  r.standard_error = L.standard_error;
  r.method = "blocking";
  const double naive = r.levels[0].standard_error;
  // The lag-1 autocorrelation about the mean and the AR(1) widening (see the header).
  double c0 = 0, c1 = 0;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const double d = series[i] - *r.mean;
    c0 += d * d;
    if (i + 1 < series.size()) c1 += d * (series[i + 1] - *r.mean);
  }
  r.lag1_autocorrelation = c0 > 0 ? c1 / c0 : 0.0;
  // r about the sample mean is biased low, E[r] = phi - (1 + 3 phi)/n (Kendall, Biometrika 41, 403
  // (1954); Marriott & Pope, Biometrika 41, 390 (1954)): inverted, phi = (n r + 1)/(n - 3), from
  // 2 kMinBlocks samples on (for fewer the inversion is too noisy to use).
  const double n = static_cast<double>(series.size());
  const double phi =
      series.size() >= 2 * kMinBlocks ? (n * *r.lag1_autocorrelation + 1) / (n - 3) : *r.lag1_autocorrelation;
  const double lag1 = std::clamp(phi, 0.0, kMaxLag1);
  r.ar1_standard_error = naive * std::sqrt((1 + lag1) / (1 - lag1));
  r.lower_bound = !r.plateau && considered > 1;  // blocking's, still rising (reason above)
  if (*r.ar1_standard_error > *r.standard_error) {
    r.standard_error = r.ar1_standard_error;
    r.method = "lag-1 (AR(1))";
    // still a lower bound if blocking's rose to its last level (a correlation longer than its
    // blocks, which one lag cannot measure either), and one if phi is at its cap
    const bool capped = phi >= kMaxLag1;
    r.lower_bound = r.lower_bound || capped;
    if (capped) {
      std::ostringstream os;
      os.precision(3);
      os << "lag-1 autocorrelation at its cap (phi " << phi << " >= " << kMaxLag1
         << ": a trend across the window, or a correlation longer than it), so the error is a lower bound";
      r.reason = os.str();
    }
  }
  r.n_eff = *r.standard_error > 0
                ? static_cast<double>(r.samples) * (naive / *r.standard_error) * (naive / *r.standard_error)
                : static_cast<double>(r.samples);
  return r;
}

}  // namespace drumdem::drum
