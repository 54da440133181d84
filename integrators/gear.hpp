#pragma once
// Gear predictor–corrector, 5 or 6 Nordsieck values (Gear 1971, Numerical Initial
// Value Problems in ODEs, Prentice-Hall; Allen & Tildesley 1987, Computer Simulation of Liquids,
// App. E and program F.2; Pöschel & Schwager 2005, Computational Granular Dynamics, Springer).
//
// Variables. Second order: x, y and an orientation angle theta per disc (theta'' = alpha, theta' =
// spin; theta is kept only here, the State has no angle: the kernel never reads it). First order:
// the tangential spring zeta per pair (zeta' = slip from the kernel). Each keeps K = 5 or 6
// Nordsieck-scaled values r_k = dt^k/k! d^k r/dt^k, k = 0..K-1.
//
// One step, one force evaluation:
//   predict   r_j <- sum_{k>=j} C(k,j) r_k                 (Pascal triangle = Taylor to order K-1)
//   evaluate  a, alpha, slip = kernel(r0, r1/dt, zeta0; t+dt)   at the predicted state
//   correct   second order: D = dt^2/2 a - r2,  r_k += c_k D
//             first order:  D = dt slip  - z1,  z_k += d_k D
//   write x, y, v = r1/dt, spin = theta1/dt, zeta = z0 into the State and commit(t+dt).
//
// Second-order coefficients c_k: the velocity-dependent-force variants (docs/integrators.md), because the
// Kuwabara–Kono dashpot and the tangential spring's slip depend on velocity:
//   5 values: 19/90, 3/4, 1, 1/2, 1/12         (19/120 for position-only forces; A&T F.2 `gear.f`;
//                                                19/90 in the Pöschel–Schwager-style granular code)
//   6 values: 3/20, 251/360, 1, 11/18, 1/6, 1/60 (3/16 for position-only forces; Gear 1971)
// First-order coefficients d_k for zeta (Gear 1971; A&T 1987 App. E [recalled]; the 5-value row is
// [confirmed] as "Gear corrector coefficients for a first-order equation" in public MD code), same
// number of values as the positions so the two parts have matching order:
//   5 values: 251/720, 1, 11/12, 1/3, 1/24
//   6 values: 95/288, 1, 25/24, 35/72, 5/48, 1/120
// d_1..d_{K-1} are the Nordsieck form of the Adams–Moulton corrector (derived here: d(x) is the
// integral of (x+1)...(x+K-2) from -1, normalised to d_1 = 1); Gear's d_0 is the Adams–Moulton
// weight of the next order (251/720, 95/288), which raises the order of the value by one.
//
// Start, restarts and rebuilds (no allocation per step; buffers are resized only in these paths):
//  * first step, or the State was changed outside the integrator (it no longer holds, bitwise, what
//    the integrator wrote, e.g. a user reset velocities), or the disc count changed: everything
//    restarts from the current state with consistent higher derivatives: r0 = x, r1 = dt v,
//    r2 = dt^2/2 a, r3 = dt^3/6 a', r4 = dt^4/24 a'' (r5 = 0), z0 = zeta, z1 = dt slip,
//    z2 = dt^2/2 slip', z3 = dt^3/6 slip'' (z4.. = 0), with a', a'', slip', slip'' from central
//    differences of the rates at t -+ dt along the Taylor trajectory (x -+ dt v + dt^2/2 a, v -+ dt a,
//    zeta -+ dt slip): 3 force evaluations. [derived] The Nordsieck values are then wrong by O(dt^5)
//    only. With the textbook start (r3 = r4 = 0) a damped or velocity-dependent
//    problem carries an O(dt^3) error in r3, which v = r1/dt turns into a permanent O(dt^2) error:
//    both Gear variants then measure order 2 on a smooth contact (tests/test_gear.cpp), against 4
//    and 5 with this start. A pair at rest (zeta = slip = 0) stays at rest (see onset below).
//  * a neighbour rebuild alone (a new pair list, System::last_pair_carry names it the only change
//    since the last step): nothing restarts, a rebuild changes no force. The disc values are kept
//    and the pair values follow pair identity through the old-to-new map (integrators/gear_pairs.*);
//    a new pair was apart and starts at rest. No evaluation and no restart error.
//  * any other new epoch with the disc part unchanged (a new drum motion; a checkpoint's map that
//    does not fit): only the pair part restarts, from one evaluation at the current state:
//    z0 = zeta, z1 = dt slip, higher = 0, an O(dt^2) error in zeta for pairs in contact.
//  * a new dt: the Nordsieck values are rescaled, r_k *= (dt_new/dt_old)^k (the standard Nordsieck
//    step change, Gear 1971) — no evaluation, no restart.
// Contact history rules are the kernel's, reflected here without knowing what a contact is:
//  * commit may change zeta (Coulomb projection, history cleared on separation). Such a pair gets
//    z0 = committed zeta and z2.. = 0 (the history of a truncated spring is not smooth); if the
//    committed zeta is 0, z1 = 0 as well (a separated pair rests at exactly 0).
//  * a pair whose Nordsieck values are all exactly 0 and whose slip switches on (contact onset)
//    starts with the trapezoidal (2-value Adams–Moulton) value z0 = dt/2 slip, z1 = dt slip,
//    higher = 0: the rate jumps at onset, so its higher derivatives would otherwise carry a spurious
//    slip/dt that rings through the corrector.
// Cost: such a pair at rest (most candidate pairs of a drum) predicts 0 and corrects to 0 until its
// onset, so the pair part runs over a list of the moving pairs and scans the rest for an onset
// only (integrators/gear_pairs.hpp); the results are those of running every pair.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "integrators/gear_pairs.hpp"
#include "integrators/integrator.hpp"

namespace drumdem {

class Gear final : public Integrator {
 public:
  explicit Gear(int values);  // 5 or 6, else InputError
  StepReport advance(System& system, double dt_s) override;
  IntegratorInfo info() const override;
  IntegratorStats stats() const override { return stats_; }
  // Exact: the Nordsieck values of discs and pairs, dt, the priming epoch and the counters (the
  // start-only buffers are scratch, refilled by every start).
  void save_state(std::vector<double>& out) const override;
  bool restore_state(System& system, const std::vector<double>& in) override;

 private:
  void prime(System& system, double dt);          // restart everything (three evaluations)
  void restart_pairs(System& system, double dt);  // restart the pair part (one evaluation)
  bool carry_pairs(System& system);               // follow a neighbour rebuild (no evaluation)
  void rescale(double dt);
  template <int K>
  StepReport step(System& system, double dt);  // predict, evaluate, correct, commit: K = values_
  bool discs_in_sync(const System& system) const;

  int values_;
  std::size_t n_ = 0;
  std::vector<double> r_;  // values_ blocks of 3n: [x | y | theta], block k at k * 3n
  GearPairs pairs_;        // values_ blocks of p: zeta, and which pairs move
  Rates rates_;
  State trial_;    // start only: the Taylor states at t -+ dt
  Rates side_[2];  // start only: the rates there
  double dt_ = 0;
  bool primed_ = false;
  std::uint64_t epoch_ = 0;
  const System* primed_for_ = nullptr;
  IntegratorStats stats_;
};

}  // namespace drumdem
