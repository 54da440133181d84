#pragma once
// Velocity Verlet, the integrator of the drum runs: the scheme, the cached rates and checkpoints
// here; its fast step (drift, fused evaluate-and-commit pass, kick) in integrators/verlet_step.*.
#include "integrators/integrator.hpp"
#include "integrators/verlet_step.hpp"

namespace drumdem {

// Velocity Verlet for translation and spin (Swope et al. 1982), with the velocity-dependent
// forces (damping, tangential spring) handled as documented in docs/model.md "Time integration (velocity Verlet)":
//   x_{n+1}   = x_n + dt v_n + dt^2/2 a_n
//   v*        = v_n + dt a_n                          (predicted velocity for the dashpot)
//   zeta*     = zeta_n + dt s_n                       (predicted spring for the trial force)
//   a_{n+1}, s_{n+1} = kernel(x_{n+1}, v*, zeta*, t_{n+1})
//   v_{n+1}   = v_n + dt/2 (a_n + a_{n+1})
//   zeta_{n+1} = zeta_n + dt/2 (s_n + s_{n+1})        (trapezoid), then commit (Coulomb projection)
// The force evaluation at x_{n+1}, the zeta correction and the commit are one pass over the
// pairs (VerletStep): the Coulomb cap and the onset speed use F_n and V_n at v*, an O(dt^2)
// difference from F_n at v_{n+1}.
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
  VerletStep step_;
  Rates rates_[2];
  int current_ = 0;
  bool primed_ = false;
  std::uint64_t epoch_ = 0;
  const System* primed_for_ = nullptr;
  IntegratorStats stats_;
};

}  // namespace drumdem
