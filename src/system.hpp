#pragma once
// What an integrator advances: the state, the pair list and its history, the kernel and the time.
// Every integrator calls evaluate() at trial states, may check max_overlap_fraction() first, and
// commits each accepted step with commit(), or with evaluate_and_commit() when its own pass over
// the pairs evaluates and commits in one (velocity Verlet, integrators/verlet_step.*). The rest is
// shared by all: the state, pairs, history and time, the epoch, the threads' share of the pairs,
// neighbour maintenance and checkpoints. No integrator sees a contact.
#include <cstdint>
#include <vector>

#include "src/contacts.hpp"
#include "src/force_kernel.hpp"
#include "src/neighbours.hpp"
#include "src/state.hpp"
#include "src/thread_partition.hpp"

namespace drumdem {

// The last System::replace_pairs as a map from new to old pair index (see System::last_pair_carry).
struct PairCarry {
  static constexpr std::size_t kNewPair = static_cast<std::size_t>(-1);
  std::uint64_t from_epoch = ~std::uint64_t{0}, to_epoch = ~std::uint64_t{0};
  std::vector<std::size_t> old_of_new;
};

// Everything that evolves in a System, for checkpoints (src/drum/checkpoint.*): restoring it into
// a System built from the same scene puts it back bit for bit.
struct SystemSnapshot {
  State state;
  PairList pairs;
  ContactHistory history;
  EnergyLedger ledger;
  CommitReport last_commit;
  double t_s = 0;
  std::uint64_t steps = 0, evaluations = 0, epoch = 0;
  std::vector<DrumWall> drums;         // the kernel's drum walls (their motion: omega, spin-up start, duration)
  std::vector<std::uint32_t> species;  // per disc, in the current (possibly reordered) disc order
  PairCarry
      carry;  // the last rebuild's pair map: an integrator restored between it and its next step carries across it
};

// What a commit writes, handed to an integrator's own commit pass (System::evaluate_and_commit).
struct CommitTarget {
  MutableStateView state;
  const PairList& pairs;
  ContactHistory& history;
  EnergyLedger& ledger;
};

class System {
 public:
  System(ForceKernel kernel, const std::vector<Disc>& discs, PairList pairs, double t0_s = 0.0);

  // Rates at an arbitrary (trial) state: pure, no mutation of history. Shared among the OpenMP
  // threads from kParallelPairs pairs on (shares()).
  void evaluate(ConstStateView s, double t_s, RatesView out) const;
  // evaluate(), returning max_overlap_fraction(s, t_s) measured in the same pass.
  double evaluate_watching_overlap(ConstStateView s, double t_s, RatesView out) const;
  // Largest overlap / smaller radius at a (trial) state; pure (see ForceKernel).
  double max_overlap_fraction(ConstStateView s, double t_s) const {
    return kernel_.max_overlap_fraction(s, pairs_, t_s);
  }
  // After an accepted step that left the state at time t_s.
  CommitReport commit(double t_s);
  // The same for an integrator whose own pass evaluates the rates at the accepted state and applies
  // the kernel's commit rules on the way (src/pair_loop.hpp): pass(CommitTarget) does both, ends
  // with ForceKernel::finish_commit and returns its report; this counts one evaluation and records
  // the step as commit(t_s) does.
  template <class Pass>
  CommitReport evaluate_and_commit(double t_s, Pass&& pass) {
    ++evaluations_;
    watch_.max_d2_m2.reset();
    const CommitReport report = pass(CommitTarget{state_.view(), pairs_, history_, ledger_});
    t_s_ = t_s;
    ++steps_;
    last_commit_ = report;
    return report;
  }

  // The partition of the pair list among `threads` threads and its scratch, kept until the pair
  // list changes (src/thread_partition.hpp); evaluate() shares its pass with it, and so may an
  // integrator's own pass.
  PairShares& shares(int threads) const;
  // The positions at the last neighbour build and an integrator's note of the largest displacement
  // since (src/neighbours.hpp). The note is cleared whenever the System changes the state itself.
  NeighbourWatch& neighbour_watch() { return watch_; }
  const NeighbourWatch& neighbour_watch() const { return watch_; }

  // Renumbers the discs: new disc k is old disc order[k] (a permutation). The state, the discs'
  // properties, the positions at the last build and the pair list follow; a disc pair whose
  // indices come out descending is stored ascending with its spring zeta negated (zeta lies along
  // t = z x n, and n flips with the order). Integrators start afresh (new epoch).
  void reorder_discs(const std::vector<std::uint32_t>& order);
  // A new candidate-pair list (neighbour rebuild). zeta and history follow pair identity.
  void replace_pairs(PairList pairs);
  // The last replace_pairs as a map from new to old pair index (kNewPair: not in the old list),
  // for an integrator that carries its per-pair data across a rebuild instead of starting afresh
  // (the forces do not depend on which apart pairs are listed). Valid for an integrator primed at
  // epoch from_epoch when the System is now at to_epoch: that call was the only change since.
  using PairCarry = drumdem::PairCarry;
  const PairCarry& last_pair_carry() const { return carry_; }
  // A new rotation schedule of a drum wall; integrators start afresh (new epoch).
  void set_drum_motion(std::size_t drum, double omega_rad_s, double spin_up_start_s, double spin_up_duration_s) {
    kernel_.set_drum_motion(drum, omega_rad_s, spin_up_start_s, spin_up_duration_s);
    watch_.max_d2_m2.reset();
    ++epoch_;
  }
  // Incremented whenever the layout or the history changes outside an integrator, so that an
  // integrator caching rates or a state length knows to start again.
  std::uint64_t epoch() const { return epoch_; }

  State& state() { return state_; }
  const State& state() const { return state_; }
  const PairList& pairs() const { return pairs_; }
  const ContactHistory& history() const { return history_; }
  const ForceKernel& kernel() const { return kernel_; }
  const EnergyLedger& ledger() const { return ledger_; }
  double time() const { return t_s_; }
  std::uint64_t steps() const { return steps_; }
  std::uint64_t evaluations() const { return evaluations_; }
  const CommitReport& last_commit() const { return last_commit_; }

  // Checkpoints: a copy of everything that evolves, and its exact restoration into a System of the
  // same discs and drums (std::invalid_argument on a mismatch). restore() sets the epoch to the
  // snapshot's, so an integrator restored with its own state (Integrator::restore_state) goes on
  // exactly as it would have.
  SystemSnapshot snapshot() const;
  void restore(const SystemSnapshot& snapshot);
  // The ledger's tangential power and stored spring energy at the last commit, booked afresh from the
  // state (a commit of a committed state changes no contact), for a snapshot that lacks them: one of
  // a checkpoint older than format 5 under the truncated law (src/drum/checkpoint.hpp).
  void rebook_tangential();

 private:
  ForceKernel kernel_;
  State state_;
  PairList pairs_;
  ContactHistory history_;
  EnergyLedger ledger_;
  CommitReport last_commit_;
  double t_s_ = 0;
  std::uint64_t steps_ = 0, epoch_ = 0;
  mutable std::uint64_t evaluations_ = 0;
  PairCarry carry_;
  NeighbourWatch watch_;
  mutable PairShares shares_;  // of the pair list at shares_epoch_
  mutable std::uint64_t shares_epoch_ = ~std::uint64_t{0};
};

}  // namespace drumdem
