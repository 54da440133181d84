#include "integrators/gear_pairs.hpp"

#include <algorithm>

#include "integrators/nordsieck.hpp"

namespace drumdem {
namespace {

// First-order corrector (Gear 1971; A&T 1987 App. E; integrators/gear.hpp).
constexpr double kFirst5[5] = {251.0 / 720.0, 1.0, 11.0 / 12.0, 1.0 / 3.0, 1.0 / 24.0};
constexpr double kFirst6[6] = {95.0 / 288.0, 1.0, 25.0 / 24.0, 35.0 / 72.0, 5.0 / 48.0, 1.0 / 120.0};

}  // namespace

void GearPairs::assign(std::size_t pairs) {
  p_ = pairs;
  z_.assign(values_ * p_, 0.0);
  index();
}

void GearPairs::index() {
  resting_.assign(p_, 1.0);
  moving_.clear();
  moving_.reserve(p_);  // an onset appends within an epoch: never beyond p_
  for (std::size_t q = 0; q < p_; ++q) {
    bool rest = true;
    for (int k = 0; k < values_; ++k) rest = rest && z_[k * p_ + q] == 0.0;
    if (rest) continue;
    resting_[q] = 0.0;
    moving_.push_back(q);
  }
}

bool GearPairs::carry(const PairCarry& c) {
  const std::size_t p = c.old_of_new.size();
  for (const std::size_t old : c.old_of_new)  // a map restored from a checkpoint must fit these values
    if (old != PairCarry::kNewPair && old >= p_) return false;
  scratch_.assign(values_ * p, 0.0);
  for (std::size_t q = 0; q < p; ++q) {
    const std::size_t old = c.old_of_new[q];
    if (old == PairCarry::kNewPair) continue;  // apart before the rebuild: at rest
    for (int k = 0; k < values_; ++k) scratch_[k * p + q] = z_[k * p_ + old];
  }
  z_.swap(scratch_);
  p_ = p;
  index();
  return true;
}

void GearPairs::rescale(double ratio) {
  double f = 1.0;
  for (int k = 1; k < values_; ++k) {
    f *= ratio;
    for (std::size_t q = 0; q < p_; ++q) z_[k * p_ + q] *= f;
  }
  index();  // a value may underflow to 0
}

bool GearPairs::in_sync(std::span<const double> zeta) const {
  if (zeta.size() != p_) return false;
  double mismatches = 0;  // vectorised (gear.cpp, discs_in_sync), no early exit: the usual answer is yes
  const double* a = zeta.data();
  const double* z = z_.data();
#pragma omp simd reduction(+ : mismatches)
  for (std::size_t q = 0; q < p_; ++q) mismatches += a[q] != z[q] ? 1.0 : 0.0;
  return mismatches == 0;
}

template <int K>
void GearPairs::predict(double* __restrict zeta) {
  double* __restrict z = z_.data();
  double w[K];
  for (const std::size_t q : moving_) {
    nordsieck::predict_at<K>(z, p_, q, w);
    zeta[q] = w[0];
  }
}

// D = dt slip - z1, z_k += d_k D. A pair at rest whose slip switches on starts with the trapezoid
// z0 = dt/2 slip, z1 = dt slip (gear.hpp).
template <int K>
void GearPairs::correct(const double* __restrict slip, double dt, double* __restrict zeta) {
  constexpr const double* d = K == 5 ? kFirst5 : kFirst6;
  double* __restrict z = z_.data();
  const std::size_t p = p_;
  for (const std::size_t q : moving_) {
    const double delta = dt * slip[q] - z[p + q];
#pragma GCC unroll 8
    for (int k = 0; k < K; ++k) z[k * p + q] += d[k] * delta;
    zeta[q] = z[q];
  }
  // The onsets are few: find them a block at a time with a vectorised test, then look inside.
  double* rest = resting_.data();
  constexpr std::size_t kBlock = 64;
  for (std::size_t b = 0; b < p; b += kBlock) {
    const std::size_t e = std::min(p, b + kBlock);
    double onsets = 0;
#pragma omp simd reduction(+ : onsets)
    for (std::size_t q = b; q < e; ++q) onsets += (rest[q] != 0.0) & (dt * slip[q] != 0.0) ? 1.0 : 0.0;
    if (onsets == 0) continue;
    for (std::size_t q = b; q < e; ++q) {
      const double rate = dt * slip[q];
      if (rest[q] == 0.0 || rate == 0.0) continue;
      z[q] = 0.5 * rate;
      z[p + q] = rate;
      zeta[q] = z[q];
      rest[q] = 0.0;
      moving_.push_back(q);
    }
  }
}

// The kernel's history rules: a pair whose zeta the commit changed gets z0 = committed zeta and
// z2.. = 0 (the history of a truncated spring is not smooth), and z1 = 0 too if it was cleared.
template <int K>
void GearPairs::reflect(const double* __restrict zeta) {
  double* __restrict z = z_.data();
  const std::size_t p = p_;
  std::size_t kept = 0;
  for (const std::size_t q : moving_) {
    if (zeta[q] != z[q]) {
      z[q] = zeta[q];
#pragma GCC unroll 8
      for (int k = 2; k < K; ++k) z[k * p + q] = 0.0;
      if (zeta[q] == 0.0) z[p + q] = 0.0;
    }
    bool rest = true;
#pragma GCC unroll 8
    for (int k = 0; k < K; ++k) rest = rest && z[k * p + q] == 0.0;
    if (rest)
      resting_[q] = 1.0;
    else
      moving_[kept++] = q;
  }
  moving_.resize(kept);
}

template void GearPairs::predict<5>(double*);
template void GearPairs::predict<6>(double*);
template void GearPairs::correct<5>(const double*, double, double*);
template void GearPairs::correct<6>(const double*, double, double*);
template void GearPairs::reflect<5>(const double*);
template void GearPairs::reflect<6>(const double*);

}  // namespace drumdem
