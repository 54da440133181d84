#pragma once
#include "integrators/integrator.hpp"

namespace drumdem {

// Velocity Verlet for translation and spin (Swope et al. 1982), with the velocity-dependent
// forces (damping, tangential spring) handled as documented in docs/model.md §Integration:
//   x_{n+1}   = x_n + dt v_n + dt^2/2 a_n
//   v*        = v_n + dt a_n                          (predicted velocity for the dashpot)
//   zeta*     = zeta_n + dt s_n                       (predicted spring for the trial force)
//   a_{n+1}, s_{n+1} = kernel(x_{n+1}, v*, zeta*, t_{n+1})
//   v_{n+1}   = v_n + dt/2 (a_n + a_{n+1})
//   zeta_{n+1} = zeta_n + dt/2 (s_n + s_{n+1})        (trapezoid), then commit (Coulomb projection)
// The force evaluation at x_{n+1}, the zeta correction and the commit are one pass over the
// pairs (System::evaluate_and_commit): the Coulomb cap and the onset speed use F_n and V_n at v*,
// an O(dt^2) difference from F_n at v_{n+1}.
// One force evaluation per step; the rates are cached between steps and recomputed when the
// System's epoch changes (new pair list).
class VelocityVerlet final : public Integrator {
 public:
  StepReport advance(System& system, double dt_s) override;
  IntegratorInfo info() const override;
  IntegratorStats stats() const override { return stats_; }
  // Exact: both cached rates buffers, the current index, the priming epoch and the counters.
  void save_state(std::vector<double>& out) const override;
  bool restore_state(System& system, const std::vector<double>& in) override;

 private:
  void prime(System& system);
  bool carry_rates(System& system);
  static void drift(MutableStateView s, RatesView a, double dt, std::size_t lo, std::size_t hi);
  struct KickResult {
    double non_finite;  // 0 when every disc of the range is finite after the kick, NaN otherwise
    double max_d2;      // largest squared displacement from the reference (0 without one) [m^2]
  };
  static KickResult kick(MutableStateView s, RatesView a, RatesView b, double dt, const double* x_ref,
                         const double* y_ref, std::size_t lo, std::size_t hi);
  bool advance_shared(System& system, double dt, int threads);
  StepReport finish(System& system, double dt);
  CommitReport report_;  // of the step in progress
  bool all_finite_ = true;
  double max_d2_ = 0;
  std::vector<double> non_finite_;  // per-thread partials of the shared step
  Rates rates_[2];
  int current_ = 0;
  bool primed_ = false;
  std::uint64_t epoch_ = 0;
  const System* primed_for_ = nullptr;
  IntegratorStats stats_;
};

}  // namespace drumdem
