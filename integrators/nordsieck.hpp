#pragma once
// The Nordsieck predictor of one variable of Gear's method (integrators/gear.hpp), shared by its
// disc part (integrators/gear.cpp) and its pair part (integrators/gear_pairs.cpp).
#include <cstddef>

namespace drumdem::nordsieck {

// r_j <- sum_{k>=j} C(k,j) r_k by repeated summation (the Pascal triangle; Allen & Tildesley 1987,
// program F.2), on K values held in registers: the same additions in the same order as the
// textbook's K(K-1)/2 passes over whole blocks. Unrolled, so that a loop over variables calling it
// vectorises across them.
template <int K>
[[gnu::always_inline]] inline void pascal(double (&v)[K]) {
#pragma GCC unroll 8
  for (int j = 0; j < K - 1; ++j)
#pragma GCC unroll 8
    for (int k = K - 1; k > j; --k) v[k - 1] += v[k];
}

// Value i of K blocks of length m (block k at r + k m), predicted in place; the predicted values in w.
template <int K>
[[gnu::always_inline]] inline void predict_at(double* __restrict r, std::size_t m, std::size_t i, double (&w)[K]) {
#pragma GCC unroll 8
  for (int k = 0; k < K; ++k) w[k] = r[k * m + i];
  pascal<K>(w);
#pragma GCC unroll 8
  for (int k = 0; k < K; ++k) r[k * m + i] = w[k];
}

}  // namespace drumdem::nordsieck
