#pragma once
// What an integrator advances: the state, the pair list and its history, the kernel and the time.
// Integrators see arrays and two calls, evaluate() and commit(); they never see a contact.
#include <cstdint>
#include <span>
#include <vector>

#include "src/contacts.hpp"
#include "src/force_kernel.hpp"
#include "src/state.hpp"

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
  std::vector<DrumWall> drums;  // the kernel's drum walls (their motion: omega, spin-up start, duration)
  std::vector<std::uint32_t> species;  // per disc, in the current (possibly reordered) disc order
  PairCarry carry;  // the last rebuild's pair map: an integrator restored between it and its next step carries across it
};

class System {
 public:
  System(ForceKernel kernel, const std::vector<Disc>& discs, PairList pairs, double t0_s = 0.0);

  // Rates at an arbitrary (trial) state: pure, no mutation of history.
  void evaluate(ConstStateView s, double t_s, RatesView out) const {
    ++evaluations_;
    kernel_.evaluate(s, pairs_, history_, t_s, out);
  }
  // Largest overlap / smaller radius at a (trial) state; pure (see ForceKernel).
  double max_overlap_fraction(ConstStateView s, double t_s) const {
    return kernel_.max_overlap_fraction(s, pairs_, t_s);
  }
  // After an accepted step that left the state at time t_s.
  CommitReport commit(double t_s);
  // The fused alternative for an integrator whose force evaluation is at the positions it then
  // commits (ForceKernel::evaluate_and_commit): evaluate, correct zeta and commit the pairs in one
  // pass over the state at time t_s; then, once the velocities are final, finish_commit(t_s).
  CommitReport evaluate_and_commit(double t_s, RatesView out, const double* slip_before, double zeta_predict_gain,
                                   double zeta_gain) {
    ++evaluations_;
    return kernel_.evaluate_and_commit(state_.view(), pairs_, history_, t_s, out, slip_before, zeta_predict_gain,
                                       zeta_gain, ledger_);
  }
  // discs_known_finite: the integrator has checked every disc's position and velocity already.
  // The same pass shared by the threads of an OpenMP parallel region (ForceKernel::
  // evaluate_and_commit_share): partition() before the region, prepare_shares(part) before it,
  // evaluate_and_commit_share() by every thread inside it, finish_shares() after it.
  const ThreadPartition& partition(int threads);
  void prepare_shares(const ThreadPartition& part) const { kernel_.prepare_shares(part); }
  void evaluate_and_commit_share(int thread, const ThreadPartition& part, double t_s, RatesView out,
                                 const double* slip_before, double zeta_predict_gain, double zeta_gain) {
    kernel_.evaluate_and_commit_share(thread, part, state_.view(), pairs_, history_, t_s, out, slip_before,
                                      zeta_predict_gain, zeta_gain);
  }
  CommitReport finish_shares(double t_s) {
    ++evaluations_;
    return kernel_.finish_shares(state_.view(), pairs_, t_s, ledger_);
  }
  void finish_commit(double t_s, const CommitReport& report, bool discs_known_finite = false) {
    if (!discs_known_finite) kernel_.check_discs(state_.view(), t_s);
    t_s_ = t_s;
    ++steps_;
    last_commit_ = report;
  }

  // The positions at the last neighbour build, kept so that an integrator can measure the largest
  // displacement since then inside its own last pass over the discs (Verlet's kick) instead of a
  // separate pass, and note it; maintain_neighbours then uses the note (docs/performance.md).
  void set_displacement_reference(std::span<const double> x0, std::span<const double> y0);
  std::uint64_t displacement_reference_id() const { return reference_id_; }
  // The reference positions, or nullptr when none matches the disc count.
  const double* reference_x() const { return x_ref_.size() == state_.layout().discs && has_reference_ ? x_ref_.data() : nullptr; }
  const double* reference_y() const { return reference_x() ? y_ref_.data() : nullptr; }
  // The largest squared displacement from the reference of the state after the step just finished.
  void note_max_displacement2(double d2_m2) {
    noted_d2_ = d2_m2;
    noted_step_ = steps_;
    noted_epoch_ = epoch_;
  }
  // The note, when it is of the current state (no step, restore or renumbering since).
  bool noted_max_displacement2(double& d2_m2) const {
    if (noted_step_ != steps_ || noted_epoch_ != epoch_ || !reference_x()) return false;
    d2_m2 = noted_d2_;
    return true;
  }

  // Renumbers the discs: new disc k is old disc order[k] (a permutation). The state, the discs'
  // properties and the pair list follow; a disc pair whose indices come out descending is stored
  // ascending with its spring zeta negated (zeta lies along t = z x n, and n flips with the order).
  // Integrators start afresh (new epoch).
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
  std::vector<double> x_ref_, y_ref_;  // set_displacement_reference
  bool has_reference_ = false;
  std::uint64_t reference_id_ = 0, noted_step_ = ~std::uint64_t{0}, noted_epoch_ = ~std::uint64_t{0};
  double noted_d2_ = 0;
  ThreadPartition partition_;  // of the pair list at partition_epoch_
  std::uint64_t partition_epoch_ = ~std::uint64_t{0};
};

}  // namespace drumdem
