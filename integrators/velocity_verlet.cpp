#include "integrators/velocity_verlet.hpp"

#include <algorithm>
#include <utility>

#include <omp.h>

#include "integrators/factories.hpp"

namespace drumdem {

namespace {
constexpr std::size_t kParallelPairs = 4096;  // as the force kernel: below this one thread is faster
}  // namespace

std::unique_ptr<Integrator> make_velocity_verlet() { return std::make_unique<VelocityVerlet>(); }

IntegratorInfo VelocityVerlet::info() const {
  return {"verlet", 2, false,
          "velocity Verlet, translation and spin; dashpot at the predicted velocity, spring trapezoidal"};
}

void VelocityVerlet::prime(System& sys) {
  const Layout l = sys.state().layout();
  rates_[0].resize(l);
  rates_[1].resize(l);
  current_ = 0;
  sys.evaluate(sys.state().view(), sys.time(), rates_[0].view());
  ++stats_.force_evaluations;
  primed_ = true;
  epoch_ = sys.epoch();
  primed_for_ = &sys;
}

StepReport VelocityVerlet::advance(System& sys, double dt) {
  if (!primed_ || primed_for_ != &sys || (epoch_ != sys.epoch() && !carry_rates(sys))) prime(sys);
  const int threads = sys.state().layout().pairs >= kParallelPairs ? omp_get_max_threads() : 1;
  if (threads > 1 && advance_shared(sys, dt, threads)) return finish(sys, dt);
  const auto s = sys.state().view();
  const RatesView a = rates_[current_].view(), b = rates_[1 - current_].view();
  const std::size_t n = s.layout.discs;
  drift(s, a, dt, 0, n);
  // zeta* = zeta_n + dt s_n for the force, zeta_{n+1} = zeta* + dt/2 (s_{n+1} - s_n) and the
  // commit, all inside the force pass
  report_ = sys.evaluate_and_commit(sys.time() + dt, b, a.slip().data(), dt, 0.5 * dt);
  const KickResult k = kick(s, a, b, dt, sys.reference_x(), sys.reference_y(), 0, n);
  all_finite_ = k.non_finite == 0.0;
  max_d2_ = k.max_d2;
  return finish(sys, dt);
}

void VelocityVerlet::drift(MutableStateView s, RatesView a, double dt, std::size_t lo, std::size_t hi) {
  // Raw restrict pointers: the arrays never alias, and saying so lets the loops vectorise.
  double* __restrict x = s.x().data();
  double* __restrict y = s.y().data();
  double* __restrict vx = s.vx().data();
  double* __restrict vy = s.vy().data();
  double* __restrict w = s.spin().data();
  const double* __restrict ax = a.ax().data();
  const double* __restrict ay = a.ay().data();
  const double* __restrict al = a.alpha().data();
  const double half_dt2 = 0.5 * dt * dt;
  // (GCC 12 does not vectorise this loop by itself: "no vectype for stmt")
#pragma omp simd
  for (std::size_t i = lo; i < hi; ++i) {
    x[i] += dt * vx[i] + half_dt2 * ax[i];
    y[i] += dt * vy[i] + half_dt2 * ay[i];
    vx[i] += dt * ax[i];  // predicted v* = v_n + dt a_n
    vy[i] += dt * ay[i];
    w[i] += dt * al[i];
  }
}

VelocityVerlet::KickResult VelocityVerlet::kick(MutableStateView s, RatesView a, RatesView b, double dt,
                                                const double* x_ref, const double* y_ref, std::size_t lo,
                                                std::size_t hi) {
  const double* __restrict x = s.x().data();
  const double* __restrict y = s.y().data();
  double* __restrict vx = s.vx().data();
  double* __restrict vy = s.vy().data();
  double* __restrict w = s.spin().data();
  const double* __restrict ax = a.ax().data();
  const double* __restrict ay = a.ay().data();
  const double* __restrict al = a.alpha().data();
  const double* __restrict bx = b.ax().data();
  const double* __restrict by = b.ay().data();
  const double* __restrict bl = b.alpha().data();
  const double half_dt = 0.5 * dt;
  // The finiteness check of the discs rides on this pass: 0 * v is 0 for every finite v and NaN
  // otherwise, so the sum stays 0 unless some disc went non-finite (then the kernel names it).
  // The largest squared displacement from the last neighbour build rides along too
  // (System::note_max_displacement2); without a reference the positions are their own (0).
  const double* __restrict x0 = x_ref ? x_ref : x;
  const double* __restrict y0 = x_ref ? y_ref : y;
  double non_finite = 0.0, max_d2 = 0.0;
#pragma omp simd reduction(+ : non_finite) reduction(max : max_d2)
  for (std::size_t i = lo; i < hi; ++i) {  // v_{n+1} = v* + dt/2 (a_{n+1} - a_n)
    vx[i] += half_dt * (bx[i] - ax[i]);
    vy[i] += half_dt * (by[i] - ay[i]);
    w[i] += half_dt * (bl[i] - al[i]);
    non_finite += 0.0 * (x[i] + y[i] + vx[i] + vy[i] + w[i]);
    const double dx = x[i] - x0[i], dy = y[i] - y0[i];
    max_d2 = std::max(max_d2, dx * dx + dy * dy);
  }
  return {non_finite, max_d2};
}

// After a neighbour rebuild alone the cached rates stay valid: a_n is the same sum over the same
// touching pairs in the same order (bitwise), and each pair's slip follows it (0 for a new pair,
// which was apart). Saves the force evaluation of prime().
bool VelocityVerlet::carry_rates(System& sys) {
  const System::PairCarry& c = sys.last_pair_carry();
  if (c.from_epoch != epoch_ || c.to_epoch != sys.epoch()) return false;
  const Layout l = sys.state().layout();
  Rates& a = rates_[current_];
  if (a.layout().discs != l.discs || c.old_of_new.size() != l.pairs) return false;
  for (const std::size_t p : c.old_of_new)  // a map restored from a checkpoint must fit these rates
    if (p != System::PairCarry::kNewPair && p >= a.layout().pairs) return false;
  Rates carried(l);
  const RatesView from = a.view(), to = carried.view();
  std::copy(a.buffer().begin(), a.buffer().begin() + 3 * static_cast<std::ptrdiff_t>(l.discs), carried.buffer().begin());
  for (std::size_t q = 0; q < l.pairs; ++q)
    to.slip()[q] = c.old_of_new[q] == System::PairCarry::kNewPair ? 0.0 : from.slip()[c.old_of_new[q]];
  a = std::move(carried);
  rates_[1 - current_].resize(l);
  epoch_ = sys.epoch();
  return true;
}

// The whole step in one parallel region (docs/performance.md "Two threads"): each thread drifts,
// evaluates and kicks its own share of the discs (ThreadPartition). False when OpenMP gave fewer
// threads than asked; the step has then not begun.
bool VelocityVerlet::advance_shared(System& sys, double dt, int threads) {
  const ThreadPartition& part = sys.partition(threads);
  sys.prepare_shares(part);
  const auto s = sys.state().view();
  const RatesView a = rates_[current_].view(), b = rates_[1 - current_].view();
  const double t1 = sys.time() + dt;
  constexpr std::size_t kLine = 8;  // one partial per 64-byte line
  non_finite_.assign(static_cast<std::size_t>(threads) * 2 * kLine, 0.0);
  const double* x_ref = sys.reference_x();
  const double* y_ref = sys.reference_y();
  bool complete = true;
#pragma omp parallel num_threads(threads)
  {
    if (omp_get_num_threads() != threads) {
      complete = false;  // every thread sees the same count: all skip, no barrier is left waiting
    } else {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      const std::size_t lo = part.disc_begin[t], hi = part.disc_begin[t + 1];
      drift(s, a, dt, lo, hi);
#pragma omp barrier
      sys.evaluate_and_commit_share(static_cast<int>(t), part, t1, b, a.slip().data(), dt, 0.5 * dt);
      const KickResult k = kick(s, a, b, dt, x_ref, y_ref, lo, hi);
      non_finite_[2 * t * kLine] = k.non_finite;
      non_finite_[(2 * t + 1) * kLine] = k.max_d2;
    }
  }
  if (!complete) return false;
  report_ = sys.finish_shares(t1);
  double non_finite = 0.0;
  max_d2_ = 0.0;
  for (std::size_t t = 0; t < static_cast<std::size_t>(threads); ++t) {
    non_finite += non_finite_[2 * t * kLine];
    max_d2_ = std::max(max_d2_, non_finite_[(2 * t + 1) * kLine]);
  }
  all_finite_ = non_finite == 0.0;
  return true;
}

StepReport VelocityVerlet::finish(System& sys, double dt) {
  const double t1 = sys.time() + dt;
  current_ = 1 - current_;
  ++stats_.force_evaluations;
  sys.finish_commit(t1, report_, all_finite_);
  if (sys.reference_x()) sys.note_max_displacement2(max_d2_);
  ++stats_.steps;
  return {t1, 1};
}

// Layout of the saved state (all numbers as doubles, integers exact below 2^53):
//   [1 (tag), primed, current, epoch, steps, rejected, force evaluations,
//    then per rates buffer k = 0, 1: discs, pairs, buffer (3 discs + pairs values)]
void VelocityVerlet::save_state(std::vector<double>& out) const {
  out.insert(out.end(), {1.0, primed_ ? 1.0 : 0.0, static_cast<double>(current_), static_cast<double>(epoch_),
                         static_cast<double>(stats_.steps), static_cast<double>(stats_.rejected_steps),
                         static_cast<double>(stats_.force_evaluations)});
  for (const Rates& r : rates_) {
    out.push_back(static_cast<double>(r.layout().discs));
    out.push_back(static_cast<double>(r.layout().pairs));
    out.insert(out.end(), r.buffer().begin(), r.buffer().end());
  }
}

bool VelocityVerlet::restore_state(System& sys, const std::vector<double>& in) {
  std::size_t at = 0;
  auto next = [&](double& v) {
    if (at >= in.size()) return false;
    v = in[at++];
    return true;
  };
  double tag = 0, primed = 0, current = 0, epoch = 0, steps = 0, rejected = 0, evals = 0;
  if (!next(tag) || tag != 1.0 || !next(primed) || !next(current) || !next(epoch) || !next(steps) ||
      !next(rejected) || !next(evals) || (current != 0.0 && current != 1.0))
    return false;
  Rates restored[2];
  for (Rates& r : restored) {
    double discs = 0, pairs = 0;
    if (!next(discs) || !next(pairs) || discs < 0 || pairs < 0) return false;
    const Layout l{static_cast<std::size_t>(discs), static_cast<std::size_t>(pairs)};
    const std::size_t size = RatesView::size(l);
    if (in.size() - at < size) return false;
    r.resize(l);
    std::copy_n(in.begin() + static_cast<std::ptrdiff_t>(at), size, r.buffer().begin());
    at += size;
  }
  if (at != in.size()) return false;
  rates_[0] = std::move(restored[0]);
  rates_[1] = std::move(restored[1]);
  primed_ = primed != 0.0;
  current_ = static_cast<int>(current);
  epoch_ = static_cast<std::uint64_t>(epoch);
  primed_for_ = primed_ ? &sys : nullptr;
  stats_.steps = static_cast<std::uint64_t>(steps);
  stats_.rejected_steps = static_cast<std::uint64_t>(rejected);
  stats_.force_evaluations = static_cast<std::uint64_t>(evals);
  return true;
}

}  // namespace drumdem
