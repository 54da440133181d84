// drumdem's serial N_Vector operations for ARKODE; see arkode_vector_ops.hpp.
#include "integrators/arkode_vector_ops.hpp"

#include <cmath>

namespace drumdem::arkode_ops {
namespace {

using Index = sunindextype;

double* data(N_Vector v) { return NV_DATA_S(v); }
Index length(N_Vector v) { return NV_LENGTH_S(v); }

// Element j is read from every input before z[j] is written, so z may be any of the inputs (SUNDIALS
// allows it for every operation below).
void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  const Index n = length(x);
#pragma omp simd
  for (Index j = 0; j < n; ++j) zd[j] = a * xd[j] + b * yd[j];
}

void constant(double c, N_Vector z) {
  double* zd = data(z);
  const Index n = length(z);
#pragma omp simd
  for (Index j = 0; j < n; ++j) zd[j] = c;
}

void product(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  const Index n = length(x);
#pragma omp simd
  for (Index j = 0; j < n; ++j) zd[j] = xd[j] * yd[j];
}

void scale(double c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  const Index n = length(x);
  if (c == 1.0) {  // a copy (ARKODE's most frequent use)
    if (xd != zd)
      for (Index j = 0; j < n; ++j) zd[j] = xd[j];
    return;
  }
#pragma omp simd
  for (Index j = 0; j < n; ++j) zd[j] = c * xd[j];
}

void absolute(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  const Index n = length(x);
#pragma omp simd
  for (Index j = 0; j < n; ++j) zd[j] = std::abs(xd[j]);
}

void inverse(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  const Index n = length(x);
#pragma omp simd
  for (Index j = 0; j < n; ++j) zd[j] = 1.0 / xd[j];
}

void add_constant(N_Vector x, double b, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  const Index n = length(x);
#pragma omp simd
  for (Index j = 0; j < n; ++j) zd[j] = xd[j] + b;
}

double weighted_square_sum(N_Vector x, N_Vector w) {
  const double *xd = data(x), *wd = data(w);
  const Index n = length(x);
  double sum = 0.0;
#pragma omp simd reduction(+ : sum)
  for (Index j = 0; j < n; ++j) {
    const double e = xd[j] * wd[j];
    sum += e * e;
  }
  return sum;
}

double wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<double>(length(x)));
}

double max_norm(N_Vector x) {
  const double* xd = data(x);
  const Index n = length(x);
  double m = 0.0;
#pragma omp simd reduction(max : m)
  for (Index j = 0; j < n; ++j) m = std::fmax(m, std::abs(xd[j]));
  return m;
}

double minimum(N_Vector x) {
  const double* xd = data(x);
  const Index n = length(x);
  if (n == 0) return 0.0;
  double m = xd[0];
#pragma omp simd reduction(min : m)
  for (Index j = 0; j < n; ++j) m = std::fmin(m, xd[j]);
  return m;
}

// z = sum_i c_i X_i in one pass of N terms (a compile-time count: the terms are unrolled and the
// loop is vectorised), added in the order of the stock operation (c0 X0 + c1 X1, then + c_i X_i).
template <int N>
void combine(const double* c, N_Vector* X, N_Vector z) {
  const double* xs[N];
  double cs[N];
  for (int i = 0; i < N; ++i) {
    xs[i] = data(X[i]);
    cs[i] = c[i];
  }
  double* zd = data(z);
  const Index n = length(z);
#pragma omp simd
  for (Index j = 0; j < n; ++j) {
    double sum = cs[0] * xs[0][j] + cs[1] * xs[1][j];
    for (int i = 2; i < N; ++i) sum += cs[i] * xs[i][j];
    zd[j] = sum;
  }
}

int linear_combination(int nvec, double* c, N_Vector* X, N_Vector z) {
  switch (nvec) {
    case 1:
      scale(c[0], X[0], z);
      return 0;
    case 2:
      return combine<2>(c, X, z), 0;
    case 3:
      return combine<3>(c, X, z), 0;
    case 4:
      return combine<4>(c, X, z), 0;
    case 5:
      return combine<5>(c, X, z), 0;
    case 6:
      return combine<6>(c, X, z), 0;
    case 7:
      return combine<7>(c, X, z), 0;
    case 8:
      return combine<8>(c, X, z), 0;
    default:
      break;
  }
  if (nvec < 1) return -1;
  linear_sum(c[0], X[0], c[1], X[1], z);  // longer tables: pass by pass, as the stock operation
  for (int i = 2; i < nvec; ++i) linear_sum(c[i], X[i], 1.0, z, z);
  return 0;
}

// Z_i = a_i x + Y_i.
int scale_add_multi(int nvec, double* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  if (nvec < 1) return -1;
  for (int i = 0; i < nvec; ++i) linear_sum(a[i], x, 1.0, Y[i], Z[i]);
  return 0;
}

}  // namespace

void install_fast_serial_ops(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvmaxnorm = max_norm;
  ops->nvmaxnormlocal = max_norm;
  ops->nvmin = minimum;
  ops->nvminlocal = minimum;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
}

int error_weights(N_Vector y, N_Vector w, const ErrorWeightData& e) {
  const double *yd = data(y), *ad = data(e.abs_tol);
  double* wd = data(w);
  const Index n = length(y);
  const double rel = e.rel_tol;
  double smallest = 1.0;
#pragma omp simd reduction(min : smallest)
  for (Index j = 0; j < n; ++j) {
    const double tol = rel * std::abs(yd[j]) + ad[j];
    smallest = std::fmin(smallest, tol);
    wd[j] = 1.0 / tol;
  }
  return smallest > 0.0 ? 0 : -1;  // as ARKODE's own weights: a weight must be finite and positive
}

}  // namespace drumdem::arkode_ops
