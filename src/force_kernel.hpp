#pragma once
// The one force kernel: the only place that knows the physics. evaluate() is a pure function of
// (configuration, velocities, history, time) -> (accelerations, angular accelerations, slip rates
// d(zeta)/dt); commit() runs after each accepted step: it opens and closes contacts, fixes k_t at
// onset, applies the Coulomb projection to zeta and books the dissipated energy. Both are passes of
// the one pair loop (src/pair_loop.hpp) over the one pair evaluator (src/pair_evaluator.hpp),
// whose building blocks the kernel also offers to an integrator with a pass of its own.
// force_kernel.cpp: construction and evaluate(); kernel_commit.cpp: commit and the measurements.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "src/contacts.hpp"
#include "src/model.hpp"
#include "src/pair_loop.hpp"
#include "src/pair_table.hpp"
#include "src/state.hpp"
#include "src/thread_partition.hpp"

namespace drumdem {

struct KernelSetup {
  std::vector<Material> materials;
  std::vector<Species> species;
  double thickness_m = 1.0e-3;
  ContactSettings contact;
  std::vector<FlatWall> flat_walls;
  std::vector<DrumWall> drums;
  double gravity_x_m_s2 = 0, gravity_y_m_s2 = 0;
};

// Static per-disc properties (not integrated), structure of arrays.
struct DiscProperties {
  std::vector<double> radius_m, mass_kg, inertia_kg_m2, inv_mass, inv_inertia;
  std::vector<std::uint32_t> species;
  std::size_t size() const { return radius_m.size(); }
};

struct MechanicalEnergy {
  double kinetic_J = 0, normal_elastic_J = 0, tangential_elastic_J = 0, gravitational_J = 0;
  double total() const { return kinetic_J + normal_elastic_J + tangential_elastic_J + gravitational_J; }
};

// Signed contact kinematics of one pair, computed whether or not it touches (for verification and
// observers, never the hot loop): xi < 0 is a gap; force_n is the law's F_n (0 when apart).
struct PairKinematics {
  double xi_m = 0, vn_m_s = 0, slip_m_s = 0, force_n = 0, nx = 0, ny = 0;
};

struct CommitReport {
  std::size_t contacts = 0;         // touching pairs after the commit
  double max_overlap_fraction = 0;  // largest xi / min(r_i, r_j)
};

class ForceKernel {
 public:
  ForceKernel(KernelSetup setup, const std::vector<std::uint32_t>& species_of_disc);

  // Rates at (s, t_s). With shares of more than one thread, the pass is shared among that many
  // OpenMP threads (src/thread_partition.hpp); the sums are deterministic for a thread count.
  void evaluate(ConstStateView s, const PairList& pairs, const ContactHistory& h, double t_s, RatesView out,
                PairShares* shares = nullptr) const;
  // evaluate(), and the largest xi / min(r_i, r_j) over the touching pairs (0 when none touch),
  // measured in the same pass: max_overlap_fraction() at no extra pass over the pairs, for an
  // integrator that rejects a trial stage beyond the limit.
  double evaluate_watching_overlap(ConstStateView s, const PairList& pairs, const ContactHistory& h, double t_s,
                                   RatesView out, PairShares* shares = nullptr) const;
  // After an accepted step at time t_s. Mutates zeta (projection) and the history.
  // Throws InstabilityError on a non-finite state or an overlap beyond the allowed fraction.
  CommitReport commit(MutableStateView s, const PairList& pairs, ContactHistory& h, double t_s,
                      EnergyLedger& ledger) const;

  // Building blocks of a pass over the pairs of an integrator's own (src/pair_loop.hpp):
  PairLoopInputs loop_inputs(ConstStateView s, const PairList& pairs, double t_s) const;
  const Capabilities& capabilities() const { return capabilities_; }
  // The discs [lo, hi) of out before the pairs add in: gravity, no angular acceleration.
  void initialise_rates(RatesView out, std::size_t lo, std::size_t hi) const;
  // The end of every commit pass: checks the overlap limit against sums.worst_fraction (throws
  // InstabilityError naming the first pair beyond it) and books sums into the ledger.
  CommitReport finish_commit(ConstStateView s, const PairList& pairs, const CommitSums& sums, double t_s,
                             EnergyLedger& ledger) const;
  // Throws InstabilityError naming the first disc with a non-finite position or velocity.
  void check_discs(ConstStateView s, double t_s) const;

  MechanicalEnergy energy(ConstStateView s, const PairList& pairs, const ContactHistory& h) const;
  PairKinematics kinematics(ConstStateView s, const PairList& pairs, std::size_t p, double t_s) const;
  // Largest xi / min(r_i, r_j) over the touching pairs at an arbitrary (trial) state, 0 when none
  // touch. Pure; lets an integrator reject a trial stage before commit() would throw.
  double max_overlap_fraction(ConstStateView s, const PairList& pairs, double t_s) const;

  // Disc k takes the static properties of old disc order[k] (a reordering of the discs).
  void permute_discs(const std::vector<std::uint32_t>& order);
  // Changes the drum wall's rotation schedule (e.g. start the spin-up after settling).
  void set_drum_motion(std::size_t drum, double omega_rad_s, double spin_up_start_s, double spin_up_duration_s);

  const DiscProperties& discs() const { return discs_; }
  const KernelSetup& setup() const { return setup_; }
  const PairTable& table() const { return table_; }
  // Law of pair p, for verification and reports.
  const PairLaw& law(const PairList& pairs, std::size_t p) const;

 private:
  template <bool Watch>
  double evaluate_pass(ConstStateView s, const PairList& pairs, const ContactHistory& h, double t_s, RatesView out,
                       PairShares* shares) const;
  [[noreturn]] void overlap_failure(std::size_t p, const PairList& pairs, double fraction, double t_s) const;

  KernelSetup setup_;
  DiscProperties discs_;
  PairTable table_;
  Capabilities capabilities_;
};

}  // namespace drumdem
