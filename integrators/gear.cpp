#include "integrators/gear.hpp"

#include <algorithm>
#include <cmath>

#include "integrators/factories.hpp"
#include "integrators/nordsieck.hpp"
#include "src/error.hpp"

namespace drumdem {
namespace {

// Second-order corrector, velocity-dependent forces (Gear 1971; A&T 1987 App. E; integrators/gear.hpp).
constexpr double kSecond5[5] = {19.0 / 90.0, 3.0 / 4.0, 1.0, 1.0 / 2.0, 1.0 / 12.0};
constexpr double kSecond6[6] = {3.0 / 20.0, 251.0 / 360.0, 1.0, 11.0 / 18.0, 1.0 / 6.0, 1.0 / 60.0};

// Value i of K blocks of length m corrected in place towards the target t of its value 2
// (r_k += c_k (t - r2)); the corrected values in w.
template <int K>
[[gnu::always_inline]] inline void correct_at(double* __restrict r, std::size_t m, std::size_t i, const double* c,
                                              double target, double (&w)[K]) {
  const double delta = target - r[2 * m + i];
#pragma GCC unroll 8
  for (int k = 0; k < K; ++k) {
    w[k] = r[k * m + i] + c[k] * delta;
    r[k * m + i] = w[k];
  }
}

}  // namespace

std::unique_ptr<Integrator> make_gear(int values) { return std::make_unique<Gear>(values); }

Gear::Gear(int values) : values_(values), pairs_(values) {
  if (values != 5 && values != 6) reject("gear values", values, "allowed: 5 or 6");
}

IntegratorInfo Gear::info() const {
  if (values_ == 5)
    return {"gear5", 4, false,
            "Gear predictor-corrector, 5 Nordsieck values, velocity-dependent c0 = 19/90; zeta by the "
            "first-order Gear corrector"};
  return {"gear6", 5, false,
          "Gear predictor-corrector, 6 Nordsieck values, velocity-dependent c0 = 3/20; zeta by the "
          "first-order Gear corrector"};
}

void Gear::prime(System& sys, double dt) {
  const Layout l = sys.state().layout();
  n_ = l.discs;
  const std::size_t m = 3 * n_, p = l.pairs;
  r_.assign(values_ * m, 0.0);
  pairs_.assign(p);
  rates_.resize(l);
  trial_ = State(l);
  side_[0].resize(l);
  side_[1].resize(l);
  const auto s = sys.state().view();
  const double t = sys.time();
  sys.evaluate(s, t, rates_.view());
  // The rates at t - dt and t + dt along the Taylor trajectory (x +- dt v + dt^2/2 a, v +- dt a,
  // zeta +- dt slip): central differences give a', a'' (and slip', slip'') to O(dt^2).
  const RatesView a0 = rates_.view();
  const double half_dt2 = 0.5 * dt * dt;
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? -1.0 : 1.0;
    const auto tr = trial_.view();
    for (std::size_t i = 0; i < 2 * n_; ++i)
      tr.x().data()[i] = s.x().data()[i] + sign * dt * s.vx().data()[i] + half_dt2 * a0.ax().data()[i];
    for (std::size_t i = 0; i < m; ++i) tr.vx().data()[i] = s.vx().data()[i] + sign * dt * a0.ax().data()[i];
    for (std::size_t q = 0; q < p; ++q) tr.zeta()[q] = s.zeta()[q] + sign * dt * a0.slip()[q];
    sys.evaluate(tr, t + sign * dt, side_[side].view());
  }
  stats_.force_evaluations += 3;
  // Disc part: r0 = [x | y | theta = 0], r1 = dt [vx | vy | spin], r2 = dt^2/2 [ax | ay | alpha],
  // r3 = dt^3/6 a', r4 = dt^4/24 a'' (r5 = 0 for 6 values).
  const double* v = s.vx().data();     // [vx | vy | spin] are contiguous in the State
  const double* acc = a0.ax().data();  // [ax | ay | alpha] are contiguous in the rates
  const double* am = side_[0].view().ax().data();
  const double* ap = side_[1].view().ax().data();
  std::copy_n(s.x().data(), 2 * n_, r_.data());
  for (std::size_t i = 0; i < m; ++i) {
    r_[m + i] = dt * v[i];
    r_[2 * m + i] = half_dt2 * acc[i];
    r_[3 * m + i] = dt * dt / 12.0 * (ap[i] - am[i]);
    r_[4 * m + i] = dt * dt / 24.0 * (ap[i] - 2.0 * acc[i] + am[i]);
  }
  // Pair part: z0 = zeta, z1 = dt slip, z2 = dt^2/2 slip', z3 = dt^3/6 slip''. A pair at rest (zeta =
  // slip = 0) stays at rest: its onset is the corrector's switch-on rule.
  const auto zeta = s.zeta();
  const auto slip = a0.slip(), sm = side_[0].view().slip(), sp = side_[1].view().slip();
  std::vector<double>& z = pairs_.values();
  for (std::size_t q = 0; q < p; ++q) {
    z[q] = zeta[q];
    if (zeta[q] == 0.0 && slip[q] == 0.0) continue;
    z[p + q] = dt * slip[q];
    z[2 * p + q] = dt / 4.0 * (sp[q] - sm[q]);
    z[3 * p + q] = dt / 6.0 * (sp[q] - 2.0 * slip[q] + sm[q]);
  }
  pairs_.index();
  dt_ = dt;
  primed_ = true;
  epoch_ = sys.epoch();
  primed_for_ = &sys;
}

void Gear::restart_pairs(System& sys, double dt) {
  const Layout l = sys.state().layout();
  const std::size_t p = l.pairs;
  rates_.resize(l);
  const auto s = sys.state().view();
  sys.evaluate(s, sys.time(), rates_.view());
  ++stats_.force_evaluations;
  pairs_.assign(p);
  std::vector<double>& z = pairs_.values();
  const auto zeta = s.zeta();
  const auto slip = rates_.view().slip();
  for (std::size_t q = 0; q < p; ++q) {
    z[q] = zeta[q];
    z[p + q] = dt * slip[q];
  }
  pairs_.index();
  epoch_ = sys.epoch();
}

// After a neighbour rebuild alone (System::last_pair_carry), the pair values follow pair identity:
// the forces do not depend on which apart pairs are listed, so nothing restarts.
bool Gear::carry_pairs(System& sys) {
  const PairCarry& c = sys.last_pair_carry();
  if (c.from_epoch != epoch_ || c.to_epoch != sys.epoch() || c.old_of_new.size() != sys.state().layout().pairs ||
      !pairs_.carry(c))
    return false;
  rates_.resize(sys.state().layout());
  epoch_ = sys.epoch();
  return true;
}

void Gear::rescale(double dt) {
  const double ratio = dt / dt_;
  double f = 1.0;
  const std::size_t m = 3 * n_;
  for (int k = 1; k < values_; ++k) {
    f *= ratio;
    for (std::size_t i = 0; i < m; ++i) r_[k * m + i] *= f;
  }
  pairs_.rescale(ratio);
  dt_ = dt;
}

// Does the State still hold what the last step wrote? Bitwise: v was written as r1 * (1/dt), the
// same expression as here. One vectorised pass, no early exit: the usual answer is yes.
bool Gear::discs_in_sync(const System& sys) const {
  const auto s = sys.state().view();
  if (s.layout.discs != n_) return false;
  const std::size_t m = 3 * n_;
  const double inv_dt = 1.0 / dt_;
  const double* x = s.x().data();
  const double* v = s.vx().data();
  const double* r = r_.data();
  // A count in a double, the form GCC 12 vectorises in every build; summed in any order (exact).
  double mismatches = 0;
#pragma omp simd reduction(+ : mismatches)
  for (std::size_t i = 0; i < 2 * n_; ++i) mismatches += x[i] != r[i] ? 1.0 : 0.0;
#pragma omp simd reduction(+ : mismatches)
  for (std::size_t i = 0; i < m; ++i) mismatches += v[i] != r[m + i] * inv_dt ? 1.0 : 0.0;
  return mismatches == 0;
}

StepReport Gear::advance(System& sys, double dt) {
  if (!(dt > 0) || !std::isfinite(dt)) reject("dt_s", dt, "must be finite and > 0 [s]");
  if (!primed_ || primed_for_ != &sys || !discs_in_sync(sys)) {
    prime(sys, dt);
  } else {
    if (dt != dt_) rescale(dt);
    if (epoch_ != sys.epoch() && !carry_pairs(sys)) {
      restart_pairs(sys, dt);
    } else if (!pairs_.in_sync(sys.state().view().zeta())) {
      prime(sys, dt);
    }
  }
  if (values_ == 5) return step<5>(sys, dt);
  return step<6>(sys, dt);
}

// One step with K values: every loop is one pass over the data with the K values of an entry in
// registers (predict, then the trial state; correct, then the state), none over whole blocks; the
// disc loops vectorise across discs (`omp simd`: entry i touches only its own values, which GCC 12
// cannot prove for blocks k * m apart), the pair part runs over its moving pairs (gear_pairs.hpp).
template <int K>
StepReport Gear::step(System& sys, double dt) {
  constexpr const double* c = K == 5 ? kSecond5 : kSecond6;
  const std::size_t n = n_, m = 3 * n;
  double* __restrict r = r_.data();
  // The predicted state is the trial state of the one force evaluation.
  const auto s = sys.state().view();
  double* __restrict x = s.x().data();   // [x | y]
  double* __restrict v = s.vx().data();  // [vx | vy | spin]
  double* __restrict zeta = s.zeta().data();
  const double inv_dt = 1.0 / dt;
#pragma omp simd
  for (std::size_t i = 0; i < 2 * n; ++i) {
    double w[K];
    nordsieck::predict_at<K>(r, m, i, w);
    x[i] = w[0];
    v[i] = w[1] * inv_dt;
  }
#pragma omp simd
  for (std::size_t i = 2 * n; i < m; ++i) {  // theta: the State has no angle
    double w[K];
    nordsieck::predict_at<K>(r, m, i, w);
    v[i] = w[1] * inv_dt;
  }
  pairs_.predict<K>(zeta);
  const double t1 = sys.time() + dt;
  const RatesView rates = rates_.view();
  sys.evaluate(s, t1, rates);
  ++stats_.force_evaluations;

  // Corrector, second order: D = dt^2/2 a - r2 (A&T 1987 program F.2); x and v from the corrected
  // values in registers (reloading a just stored vector stalls the loop).
  const double* __restrict acc = rates.ax().data();  // [ax | ay | alpha]
  const double half_dt2 = 0.5 * dt * dt;
#pragma omp simd
  for (std::size_t i = 0; i < 2 * n; ++i) {
    double w[K];
    correct_at<K>(r, m, i, c, half_dt2 * acc[i], w);
    x[i] = w[0];
    v[i] = w[1] * inv_dt;
  }
#pragma omp simd
  for (std::size_t i = 2 * n; i < m; ++i) {
    double w[K];
    correct_at<K>(r, m, i, c, half_dt2 * acc[i], w);
    v[i] = w[1] * inv_dt;
  }
  // Corrector, first order: D = dt slip - z1 (GearPairs).
  pairs_.correct<K>(rates.slip().data(), dt, zeta);
  sys.commit(t1);
  pairs_.reflect<K>(zeta);  // the kernel's history rules (projection, clearing)
  ++stats_.steps;
  return {t1, 1};
}

// Layout of the saved state (all numbers as doubles, integers exact below 2^53):
//   [2 (tag), values, primed, n, p, dt, epoch, steps, rejected, force evaluations, r (values * 3n), z (values * p)]
void Gear::save_state(std::vector<double>& out) const {
  out.insert(out.end(),
             {2.0, static_cast<double>(values_), primed_ ? 1.0 : 0.0, static_cast<double>(n_),
              static_cast<double>(pairs_.pairs()), dt_, static_cast<double>(epoch_), static_cast<double>(stats_.steps),
              static_cast<double>(stats_.rejected_steps), static_cast<double>(stats_.force_evaluations)});
  out.insert(out.end(), r_.begin(), r_.end());
  out.insert(out.end(), pairs_.values().begin(), pairs_.values().end());
}

bool Gear::restore_state(System& sys, const std::vector<double>& in) {
  constexpr std::size_t head = 10;
  std::uint64_t n = 0, p = 0, epoch = 0, steps = 0, rejected = 0, evals = 0;
  if (in.size() < head || in[0] != 2.0 || in[1] != static_cast<double>(values_) || !saved_count(in[3], n) ||
      !saved_count(in[4], p) || !std::isfinite(in[5]) || in[5] < 0 || !saved_count(in[6], epoch) ||
      !saved_count(in[7], steps) || !saved_count(in[8], rejected) || !saved_count(in[9], evals))
    return false;
  const std::size_t r_size = static_cast<std::size_t>(values_) * 3 * n, z_size = static_cast<std::size_t>(values_) * p;
  if (in.size() != head + r_size + z_size) return false;
  primed_ = in[2] != 0.0;
  n_ = n;
  dt_ = in[5];
  epoch_ = epoch;
  stats_.steps = steps;
  stats_.rejected_steps = rejected;
  stats_.force_evaluations = evals;
  const auto begin = in.begin() + static_cast<std::ptrdiff_t>(head);
  r_.assign(begin, begin + static_cast<std::ptrdiff_t>(r_size));
  pairs_.assign(p);
  std::copy(begin + static_cast<std::ptrdiff_t>(r_size), in.end(), pairs_.values().begin());
  pairs_.index();
  // The rates buffer is overwritten by every evaluation; it only needs the size it had.
  rates_.resize(Layout{n_, pairs_.pairs()});
  trial_ = State();
  side_[0].resize(Layout{});
  side_[1].resize(Layout{});
  primed_for_ = primed_ ? &sys : nullptr;
  return true;
}

}  // namespace drumdem
