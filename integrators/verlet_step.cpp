#include "integrators/verlet_step.hpp"

#include <omp.h>

#include <algorithm>

#include "src/pair_loop.hpp"

namespace drumdem {
namespace {

// Verlet's pass over the pairs: the force sees the predicted spring, the commit gets the corrected
// one (docs/model.md "Time integration"); the contact law is the kernel's evaluator throughout.
struct VerletPass {
  static constexpr bool kForces = true;
  pair::HistoryArrays h;
  double* slip;
  const double* slip_before;  // s_n
  double dt_s, half_dt_s;
  CommitSums sums;
  [[gnu::always_inline]] bool committed(std::size_t p) const { return h.touching[p]; }
  [[gnu::always_inline]] double k_t(std::size_t p) const { return h.k_t[p]; }
  // zeta* = zeta_n + dt s_n
  [[gnu::always_inline]] double spring(std::size_t p) const { return h.zeta[p] + dt_s * slip_before[p]; }
  // A committed state keeps the history of an apart pair zero, so only a separation writes: the
  // lines of long-apart pairs stay clean (docs/performance.md).
  [[gnu::always_inline]] void apart(std::size_t p) const {
    slip[p] = 0.0;
    if (h.touching[p]) pair::clear_history(h, p);
  }
  template <bool Friction, bool Damping, bool Untruncated>
  [[gnu::always_inline]] void contact(std::size_t p, const PairLaw& law, const pair::Geometry& g,
                                      const pair::NormalForce& f, bool wall, double spring, double v_floor_m_s) {
    slip[p] = Friction ? g.vs_m_s : 0.0;
    // zeta_{n+1} = zeta* + dt/2 (s_{n+1} - s_n), the trapezoid rule, for a committed contact; a contact
    // that began inside this step gets the slip over the part of the step in contact
    // (pair::onset_spring: second order, where the trapezoid rule's dt/2 s_{n+1} is first order)
    const double zeta = h.touching[p] ? spring + half_dt_s * (g.vs_m_s - slip_before[p]) : pair::onset_spring(g, dt_s);
    pair::commit_contact<Friction, Damping, Untruncated>(law, g, f, wall, zeta, v_floor_m_s, h, p, sums);
  }
};

// The pass over the pairs [p0, p1) into out, with the scene's capabilities compiled in.
CommitSums run_pass(const ForceKernel& kernel, const PairLoopInputs& in, const VerletPass& proto, std::size_t p0,
                    std::size_t p1, const ForceOut& out) {
  CommitSums sums;
  with_commit_capabilities(kernel.capabilities(), [&]<bool F, bool D, bool C, bool U, bool A>() {
    VerletPass pass = proto;
    pair_loop<F, D, C, U, A>(in, p0, p1, pass, out);
    sums = pass.sums;
  });
  sums.contacts = count_contacts(proto.h.touching, p0, p1);
  return sums;
}

VerletPass make_pass(CommitTarget& c, RatesView before, RatesView out, double dt_s) {
  ContactHistory& h = c.history;
  return {{c.state.zeta().data(), h.k_t.data(), h.inv_k_t.data(), h.impact_speed_m_s.data(), h.touching.data()},
          out.slip().data(),
          before.slip().data(),
          dt_s,
          0.5 * dt_s,
          {}};
}

// Thread t's part of the shared pass, inside the parallel region, and the threads' results.
struct Share {
  const ForceKernel& kernel;
  PairShares& shares;
  const PairLoopInputs& in;
  const VerletPass& pass;
  RatesView out;
  std::vector<CommitSums>& sums;
  void operator()(std::size_t t) const {
    kernel.initialise_rates(out, shares.disc_begin(t), shares.disc_begin(t + 1));
    shared_pair_pass(t, shares, out, [&](std::size_t p0, std::size_t p1, const ForceOut& o) {
      sums[t] = run_pass(kernel, in, pass, p0, p1, o);
    });
  }
  // The threads' results in thread order (deterministic for a thread count).
  CommitSums combined() const {
    CommitSums all;
    for (const CommitSums& s : sums) all.add(s);
    return all;
  }
};

}  // namespace

void VerletStep::advance(System& sys, double dt, RatesView a, RatesView b) {
  const std::size_t n = sys.state().layout().discs;
  const int threads = pair_pass_threads(sys.pairs().size());
  const PositionsAtBuild* at_build = sys.neighbour_watch().reference(n);
  PairShares* shares = threads > 1 ? &sys.shares(threads) : nullptr;
  const ForceKernel& kernel = sys.kernel();
  const double t1 = sys.time() + dt;
  KickResult k{0.0, 0.0};
  sys.evaluate_and_commit(t1, [&](CommitTarget c) {
    CommitReport report;
    if (!shares || !advance_shared(kernel, c, *shares, t1, dt, a, b, at_build, report, k)) {
      drift(c.state, a, dt, 0, n);
      const PairLoopInputs in = kernel.loop_inputs(c.state, c.pairs, t1);
      kernel.initialise_rates(b, 0, n);
      const CommitSums sums = run_pass(kernel, in, make_pass(c, a, b, dt), 0, c.pairs.size(), ForceOut::whole(b));
      report = kernel.finish_commit(c.state, c.pairs, sums, t1, c.ledger);
      k = kick(c.state, a, b, dt, at_build, 0, n);
    }
    if (k.non_finite != 0.0) kernel.check_discs(c.state, t1);  // throws, naming the disc
    return report;
  });
  if (at_build) sys.neighbour_watch().max_d2_m2 = k.max_d2;
}

// The whole step in one parallel region: each thread drifts, evaluates and kicks its own share of
// the discs. False when OpenMP gave fewer threads than asked; the step has then not begun.
bool VerletStep::advance_shared(const ForceKernel& kernel, CommitTarget& c, PairShares& shares, double t1, double dt,
                                RatesView a, RatesView b, const PositionsAtBuild* at_build, CommitReport& report,
                                KickResult& k) {
  const auto threads = static_cast<std::size_t>(shares.threads());
  constexpr std::size_t kLine = 8;  // one partial per 64-byte line
  kick_results_.assign(threads * 2 * kLine, 0.0);
  sums_.assign(threads, CommitSums{});
  const PairLoopInputs in = kernel.loop_inputs(c.state, c.pairs, t1);
  const VerletPass pass = make_pass(c, a, b, dt);
  const Share share{kernel, shares, in, pass, b, sums_};
  const MutableStateView s = c.state;
  bool complete = true;
#pragma omp parallel num_threads(static_cast <int>(threads))
  {
    if (static_cast<std::size_t>(omp_get_num_threads()) != threads) {
      complete = false;  // every thread sees the same count: all skip, no barrier is left waiting
    } else {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      const std::size_t lo = shares.disc_begin(t), hi = shares.disc_begin(t + 1);
      drift(s, a, dt, lo, hi);
#pragma omp barrier
      share(t);
      const KickResult mine = kick(s, a, b, dt, at_build, lo, hi);
      kick_results_[2 * t * kLine] = mine.non_finite;
      kick_results_[(2 * t + 1) * kLine] = mine.max_d2;
    }
  }
  if (!complete) return false;
  report = kernel.finish_commit(s, c.pairs, share.combined(), t1, c.ledger);
  k = {0.0, 0.0};
  for (std::size_t t = 0; t < threads; ++t) {
    k.non_finite += kick_results_[2 * t * kLine];
    k.max_d2 = std::max(k.max_d2, kick_results_[(2 * t + 1) * kLine]);
  }
  return true;
}

CommitReport VerletStep::evaluate_and_commit(System& sys, double dt, RatesView before, RatesView out) {
  const int threads = pair_pass_threads(sys.pairs().size());
  const double t_s = sys.time();
  return sys.evaluate_and_commit(t_s, [&](CommitTarget c) {
    const ForceKernel& kernel = sys.kernel();
    const PairLoopInputs in = kernel.loop_inputs(c.state, c.pairs, t_s);
    const VerletPass pass = make_pass(c, before, out, dt);
    sums_.assign(static_cast<std::size_t>(threads), CommitSums{});
    bool shared = threads > 1;
    if (shared) {
      const Share share{kernel, sys.shares(threads), in, pass, out, sums_};
#pragma omp parallel num_threads(threads)
      {
        if (omp_get_num_threads() != threads)
          shared = false;
        else
          share(static_cast<std::size_t>(omp_get_thread_num()));
      }
      if (shared) return kernel.finish_commit(c.state, c.pairs, share.combined(), t_s, c.ledger);
    }
    kernel.initialise_rates(out, 0, c.state.layout.discs);
    const CommitSums sums = run_pass(kernel, in, pass, 0, c.pairs.size(), ForceOut::whole(out));
    return kernel.finish_commit(c.state, c.pairs, sums, t_s, c.ledger);
  });
}

void VerletStep::drift(MutableStateView s, RatesView a, double dt, std::size_t lo, std::size_t hi) {
  // Raw restrict pointers: the arrays never alias, and saying so lets the loops vectorise.
  double* __restrict x = s.x().data();
  double* __restrict y = s.y().data();
  double* __restrict vx = s.vx().data();
  double* __restrict vy = s.vy().data();
  double* __restrict spin = s.spin().data();
  const double* __restrict ax = a.ax().data();
  const double* __restrict ay = a.ay().data();
  const double* __restrict al = a.alpha().data();
  const double half_dt2 = 0.5 * dt * dt;
#pragma omp simd  // GCC 12 does not vectorise this loop by itself
  for (std::size_t i = lo; i < hi; ++i) {
    x[i] += dt * vx[i] + half_dt2 * ax[i];
    y[i] += dt * vy[i] + half_dt2 * ay[i];
    vx[i] += dt * ax[i];  // predicted v* = v_n + dt a_n
    vy[i] += dt * ay[i];
    spin[i] += dt * al[i];
  }
}

VerletStep::KickResult VerletStep::kick(MutableStateView s, RatesView a, RatesView b, double dt,
                                        const PositionsAtBuild* at_build, std::size_t lo, std::size_t hi) {
  const double* __restrict x = s.x().data();
  const double* __restrict y = s.y().data();
  double* __restrict vx = s.vx().data();
  double* __restrict vy = s.vy().data();
  double* __restrict spin = s.spin().data();
  const double* __restrict ax = a.ax().data();
  const double* __restrict ay = a.ay().data();
  const double* __restrict al = a.alpha().data();
  const double* __restrict bx = b.ax().data();
  const double* __restrict by = b.ay().data();
  const double* __restrict bl = b.alpha().data();
  const double half_dt = 0.5 * dt;
  // The finiteness check of the discs rides on this pass: 0 * v is 0 for every finite v and NaN
  // otherwise, so the sum stays 0 unless some disc went non-finite (then the kernel names it).
  // The largest squared displacement since the last neighbour build rides along too; without the
  // positions at the build the positions are their own (0).
  const double* __restrict x0 = at_build ? at_build->x_m.data() : x;
  const double* __restrict y0 = at_build ? at_build->y_m.data() : y;
  double non_finite = 0.0, max_d2 = 0.0;
#pragma omp simd reduction(+ : non_finite) reduction(max : max_d2)
  for (std::size_t i = lo; i < hi; ++i) {  // v_{n+1} = v* + dt/2 (a_{n+1} - a_n)
    vx[i] += half_dt * (bx[i] - ax[i]);
    vy[i] += half_dt * (by[i] - ay[i]);
    spin[i] += half_dt * (bl[i] - al[i]);
    non_finite += 0.0 * (x[i] + y[i] + vx[i] + vy[i] + spin[i]);
    const double dx = x[i] - x0[i], dy = y[i] - y0[i];
    max_d2 = std::max(max_d2, dx * dx + dy * dy);
  }
  return {non_finite, max_d2};
}

}  // namespace drumdem
