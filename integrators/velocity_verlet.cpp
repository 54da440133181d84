#include "integrators/velocity_verlet.hpp"

#include <algorithm>
#include <utility>

#include "integrators/factories.hpp"

namespace drumdem {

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
  step_.advance(sys, dt, rates_[current_].view(), rates_[1 - current_].view());
  current_ = 1 - current_;
  ++stats_.force_evaluations;
  ++stats_.steps;
  return {sys.time(), 1};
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
  std::copy(a.buffer().begin(), a.buffer().begin() + 3 * static_cast<std::ptrdiff_t>(l.discs),
            carried.buffer().begin());
  for (std::size_t q = 0; q < l.pairs; ++q)
    to.slip()[q] = c.old_of_new[q] == System::PairCarry::kNewPair ? 0.0 : from.slip()[c.old_of_new[q]];
  a = std::move(carried);
  rates_[1 - current_].resize(l);
  epoch_ = sys.epoch();
  return true;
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
  auto next_count = [&](std::uint64_t& v) {
    double d = 0;
    return next(d) && saved_count(d, v);
  };
  double tag = 0, primed = 0, current = 0;
  std::uint64_t epoch = 0, steps = 0, rejected = 0, evals = 0;
  if (!next(tag) || tag != 1.0 || !next(primed) || !next(current) || !next_count(epoch) || !next_count(steps) ||
      !next_count(rejected) || !next_count(evals) || (current != 0.0 && current != 1.0))
    return false;
  Rates restored[2];
  for (Rates& r : restored) {
    std::uint64_t discs = 0, pairs = 0;
    if (!next_count(discs) || !next_count(pairs)) return false;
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
  epoch_ = epoch;
  primed_for_ = primed_ ? &sys : nullptr;
  stats_.steps = steps;
  stats_.rejected_steps = rejected;
  stats_.force_evaluations = evals;
  return true;
}

}  // namespace drumdem
