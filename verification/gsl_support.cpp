// Event location shared by the reference solvers (verification/gsl_support.hpp).
#include "verification/gsl_support.hpp"

namespace drumdem::verification::gsl {

double locate_event(gsl_root_fsolver* solver, const std::function<double(double)>& g, double g0) {
  auto call = [](double theta, void* p) { return (*static_cast<const std::function<double(double)>*>(p))(theta); };
  gsl_function fn{call, const_cast<std::function<double(double)>*>(&g)};

  double lo = 0.0;
  if (g0 == 0.0) {
    // Fresh mode (the function starts exactly at 0): find a point inside the step where it is > 0.
    double theta = 0.5;
    for (int k = 0; k < 60 && lo == 0.0; ++k, theta *= 0.5)
      if (g(theta) > 0.0) lo = theta;
    if (lo == 0.0) return 0.0;  // leaves immediately
  }
  if (!(g(1.0) < 0.0)) return 1.0;  // sign change only by rounding of the accepted step

  gsl_root_fsolver_set(solver, &fn, lo, 1.0);
  double root = 1.0;
  for (int iter = 0; iter < 200; ++iter) {
    if (gsl_root_fsolver_iterate(solver) != GSL_SUCCESS) break;
    root = gsl_root_fsolver_root(solver);
    const double a = gsl_root_fsolver_x_lower(solver);
    const double c = gsl_root_fsolver_x_upper(solver);
    if (gsl_root_test_interval(a, c, 1e-16, 1e-15) == GSL_SUCCESS) {
      root = c;  // upper end: the event function has (just) changed sign
      break;
    }
  }
  return root;
}

}  // namespace drumdem::verification::gsl
