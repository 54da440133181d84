#include "verification/convergence.hpp"

#include <cmath>
#include <stdexcept>

namespace drumdem::verification {

OrderFit fit_order(const std::vector<double>& step, const std::vector<double>& error) {
  std::vector<double> lx, ly;
  for (std::size_t k = 0; k < step.size() && k < error.size(); ++k)
    if (error[k] > 0 && step[k] > 0) {
      lx.push_back(std::log(step[k]));
      ly.push_back(std::log(error[k]));
    }
  if (lx.size() < 2) throw std::invalid_argument("fit_order: fewer than two non-zero errors");
  const double n = static_cast<double>(lx.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k < lx.size(); ++k) {
    sx += lx[k];
    sy += ly[k];
    sxx += lx[k] * lx[k];
    sxy += lx[k] * ly[k];
    syy += ly[k] * ly[k];
  }
  OrderFit f;
  const double vxx = sxx - sx * sx / n, vxy = sxy - sx * sy / n, vyy = syy - sy * sy / n;
  f.order = vxy / vxx;
  f.log_constant = (sy - f.order * sx) / n;
  f.r_squared = vyy > 0 ? vxy * vxy / (vxx * vyy) : 1.0;
  return f;
}

}  // namespace drumdem::verification
