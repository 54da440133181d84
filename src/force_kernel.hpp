#pragma once
// The one force kernel: the only place that knows the physics (DESIGN.md "The one force kernel").
// evaluate() is a pure function of (configuration, velocities, history, time) -> (accelerations,
// angular accelerations, slip rates d(zeta)/dt). commit() runs after each accepted step: it opens
// and closes contacts, fixes k_t at onset, applies the Coulomb projection to zeta and books the
// dissipated energy. No integrator knows what a contact is.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "src/contacts.hpp"
#include "src/model.hpp"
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
  double xi_m = 0, xi_dot_m_s = 0, slip_m_s = 0, force_n = 0, nx = 0, ny = 0;
};

struct CommitReport {
  std::size_t contacts = 0;          // touching pairs after the commit
  double max_overlap_fraction = 0;   // largest xi / min(r_i, r_j)
};

class ForceKernel {
 public:
  ForceKernel(KernelSetup setup, const std::vector<std::uint32_t>& species_of_disc);

  void evaluate(ConstStateView s, const PairList& pairs, const ContactHistory& h, double t_s,
                RatesView out) const;
  // After an accepted step at time t_s. Mutates zeta (projection) and the history.
  // Throws InstabilityError on a non-finite state or an overlap beyond the allowed fraction.
  // One pass for an integrator that commits at the positions of its last evaluation (velocity
  // Verlet): evaluates as evaluate() does with the predicted spring zeta* = zeta +
  // zeta_predict_gain * slip_before[p], then for each pair applies the integrator's correction
  // zeta = zeta* + zeta_gain * (slip - slip_before[p]) and the commit rules (onset, Coulomb projection,
  // energy booking) while the pair's values are at hand. The discs' finiteness is not checked here:
  // the integrator calls check_discs() once its velocities are final.
  CommitReport evaluate_and_commit(MutableStateView s, const PairList& pairs, ContactHistory& h, double t_s,
                                   RatesView out, const double* slip_before, double zeta_predict_gain,
                                   double zeta_gain, EnergyLedger& ledger) const;
  // The fused pass shared by the threads of an enclosing OpenMP parallel region: every thread t
  // of part.threads calls it (it holds a barrier) and evaluates and commits its share of the
  // pairs and discs (ThreadPartition). Call prepare_shares(part) before the region (it sizes the
  // scratch; nothing is allocated inside) and finish_shares() after it: it combines the threads'
  // results in thread order, books the energy and throws on an overlap failure.
  void prepare_shares(const ThreadPartition& part) const;
  void evaluate_and_commit_share(int thread, const ThreadPartition& part, MutableStateView s, const PairList& pairs,
                                 ContactHistory& h, double t_s, RatesView out, const double* slip_before,
                                 double zeta_predict_gain, double zeta_gain) const;
  CommitReport finish_shares(ConstStateView s, const PairList& pairs, double t_s, EnergyLedger& ledger) const;
  // Throws InstabilityError naming the first disc with a non-finite position or velocity.
  void check_discs(ConstStateView s, double t_s) const;
  CommitReport commit(MutableStateView s, const PairList& pairs, ContactHistory& h, double t_s,
                      EnergyLedger& ledger) const;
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
  struct CommitSums {
    double damping_power_W = 0, wall_power_W = 0, friction_J = 0;
  };
  // The mutable history of the fused pass and its per-thread partial results.
  struct FusedPass {
    double* zeta;
    double* k_t;
    double* inv_k_t;
    double* impact_speed;
    std::uint8_t* touching;
    const double* slip_before;
    double zeta_predict_gain, zeta_gain;
    struct Part {
      CommitSums sums;
      double worst = 0;
      std::size_t contacts = 0;
    };
    std::vector<Part>* parts;  // one per thread, combined in thread order (the kernel's scratch)
  };
  // Raw pointers and constants of one pair loop (evaluate_pairs fills it, pair_range runs it).
  struct PairLoop {
    const ConstStateView* s;
    const double *x, *y, *vx, *vy, *w, *radius, *inv_m, *inv_i;
    const std::uint32_t *species, *pi, *pj;
    double* slip;
    double *zeta, *k_t, *inv_k_t;  // written in the fused pass only
    std::uint8_t* touching;
    double* impact_speed;
    const double* slip_before;
    double zeta_predict_gain, zeta_gain;
    const PairLaw* laws;
    std::size_t law_columns, n;
    double mu, v_floor, t_s;
  };
  // Where a pair loop writes disc j's share: the output for j in [lo, hi), else the crossing
  // buffers fx, fy, tq (nullptr: the output, for every j).
  struct Crossing {
    std::size_t lo, hi;
    double *fx = nullptr, *fy = nullptr, *tq = nullptr;
  };
  template <bool Friction, bool Damping, bool Clamp, bool Commit>
  void pair_range(const PairLoop& loop, std::size_t p0, std::size_t p1, double* fx, double* fy, double* tq,
                  FusedPass::Part* part, Crossing cross) const;
  PairLoop make_loop(const ConstStateView& s, const PairList& pairs, const ContactHistory& h, double t_s,
                     RatesView out, FusedPass* fused) const;
  void initialise_rates(RatesView out, std::size_t lo, std::size_t hi) const;  // gravity, no torque
  FusedPass fused_pass(MutableStateView s, ContactHistory& h, const double* slip_before, double zeta_predict_gain,
                       double zeta_gain) const;
  std::size_t share_stride() const { return (discs_.size() + 7) / 8 * 8; }  // 64-byte multiples
  static constexpr int kPlainMode = 0, kCommitMode = 1;
  // Calls f.template operator()<Friction, Damping, Clamp>() with the scene's capabilities as
  // compile-time constants (DESIGN.md "Capabilities"): each variant is its own loop.
  template <class F>
  void with_capabilities(F&& f) const {
    const bool clamp = setup_.contact.end == EndCriterion::force;
    switch ((friction_ ? 4 : 0) | (damping_ ? 2 : 0) | (clamp ? 1 : 0)) {
      case 0: return f.template operator()<false, false, false>();
      case 1: return f.template operator()<false, false, true>();
      case 2: return f.template operator()<false, true, false>();
      case 3: return f.template operator()<false, true, true>();
      case 4: return f.template operator()<true, false, false>();
      case 5: return f.template operator()<true, false, true>();
      case 6: return f.template operator()<true, true, false>();
      default: return f.template operator()<true, true, true>();
    }
  }
  template <bool Friction, bool Damping, bool Clamp, int Mode>
  void evaluate_pairs(ConstStateView s, const PairList& pairs, const ContactHistory& h, double t_s,
                      RatesView out, FusedPass* fused) const;
  [[noreturn]] void overlap_failure(std::size_t p, const PairList& pairs, double fraction, double t_s) const;
  void book(EnergyLedger& ledger, const CommitSums& sums, double t_s) const;
  // The commit rules of one touching pair (onset, projection, energy), shared by both paths.
  void commit_pair(std::size_t p, const PairList& pairs, double fraction, double xi_dot, double force_n,
                   double elastic_n, double t_s, MutableStateView s, ContactHistory& h, CommitReport& report,
                   CommitSums& sums) const;
  double wall_speed(std::size_t wall, double t_s) const;  // R Omega of a drum wall, 0 for a flat one

  // Pair lists shorter than this are evaluated on one thread (a parallel region costs microseconds).
  static constexpr std::size_t kParallelPairs = 4096;
  KernelSetup setup_;
  DiscProperties discs_;
  mutable std::vector<double> scratch_;  // per-thread force buffers of the OpenMP pair loop
  mutable std::vector<FusedPass::Part> fused_parts_;  // per-thread results of the fused pass, reused
  mutable std::vector<double> cross_;  // per-thread crossing buffers of the shared fused pass (all 0 between steps)
  PairTable table_;
  bool friction_ = false, damping_ = false;
};

}  // namespace drumdem
