#pragma once
// SUNDIALS ARKODE ERKStep (explicit Runge–Kutta) behind the Integrator interface
// (Reynolds et al., ARKODE User Guide v6.4, ERKStep C interface).
//
// The ODE is the System's flat state y = [x | y | vx | vy | spin | zeta] (src/state.hpp) with
//   dy/dt = [vx | vy | ax | ay | alpha | slip],
// [ax | ay | alpha | slip] written by System::evaluate() straight into ARKODE's derivative vector
// (a RatesView at dydt + 2n); the state is read in place through a ConstStateView on ARKODE's
// N_Vector data. No copies in the right-hand side.
//
// Modes:
//  - adaptive (default): one advance(dt) integrates to t + dt with as many internal steps as the
//    embedded error estimate asks for (rel_tol, per-component abs_tol, below); t + dt is an ARKODE
//    stop time, so every advance ends on an accepted step and nothing is interpolated.
//  - fixed (options.fixed_step, registry name "arkode-fixed"): exactly one step of dt per advance,
//    classical 4th-order Runge–Kutta (Kutta 1901) as a user Butcher table, no error control, in
//    ARK_ONE_STEP mode without a stop time (one step of dt lands on t + dt; a stop time would
//    shorten it by 4 ulp and evaluate the interpolant there).
//
// Cost (issue #14, docs/performance.md): ARKODE's vectors carry drumdem's vectorised operations
// (arkode_vector_ops.hpp: a stage is one pass however many terms it has), the error weights are
// one pass (ERKStepWFtolerances; the fixed step fills them once), and the overlap check of each
// stage is measured inside its force pass (System::evaluate_watching_overlap).
//
// History: System::commit(t) runs in ARKODE's post-step hook (ERKStepSetPostprocessStepFn), which
// ARKODE calls only after an accepted step: the hook copies the accepted y into sys.state(),
// commits (contact onset/release, Coulomb projection of zeta) and copies the projected zeta back
// into ARKODE's y. ARKODE then re-evaluates f at the committed state (arkCompleteStep calls the
// full right-hand side in "start" mode when a post-step hook is set), so no ERKStepReset is needed
// after a projection or a contact change. Cost: one O(size) copy in and an O(pairs) copy out per
// accepted step; no extra force evaluation.
//
// Absolute tolerances (ERKStepSVtolerances), abs_tol being dimensionless:
//   x, y, zeta: abs_tol * L       L = smallest disc radius [m]
//   vx, vy:     abs_tol * U       U = speed_scale_m_s (1 m/s: impact and drum-wall speeds are O(1 m/s))
//   spin:       abs_tol * U / L
// and the error weight of component i is 1 / (rel_tol |y_i| + atol_i) (ARKODE User Guide §ERKStep
// tolerances).
//
// Recoverable failures: the right-hand side returns +1 (reject) when a trial stage is non-finite
// or overlaps any pair deeper than contact.max_overlap_fraction of the smaller radius. ERKStep 6.4
// does not retry such a step itself (erkStep_TakeStep maps any f > 0 to ARK_UNREC_RHSFUNC_ERR,
// measured with the installed 6.4.1), so advance() does: it restarts ARKODE from the last committed
// state with ERKStepReset and a first step of a quarter of the failed one. Each recovery costs the
// failed stages plus one evaluation at the restart and forgets the step-size history.
// The same applies, in adaptive mode, to an accepted y that is itself too deep (checked in the
// post-step hook); in fixed mode any rejection is an instability, and commit() throws it.
//
// Tunnelling: the error estimate cannot see a contact that no stage touches. A trial step long
// enough to carry two discs through each other has force-free stages, a zero error estimate, and
// is accepted (measured: P1 at 10 m/s, one step of 20 t_c, the discs pass through). So each step
// is capped at max_travel_fraction * L / (2 v_max) (ERKStepSetMaxStep, set per advance): two discs
// close in by at most half the smallest radius per step, and with stages every quarter step a
// missed contact would be shallower than ~0.1 % of r. Approaching discs whose stages do overlap
// get large forces, a large error estimate, and a smaller step. The cap binds only in free flight
// (1 mm discs at 1.6 m/s: 1.6e-4 s, above the contact durations).
#include <cstdint>
#include <memory>

#include "integrators/integrator.hpp"

namespace drumdem {

struct ArkodeErkSettings {
  IntegratorOptions options;
  double first_step_s = 0;       // adaptive: first internal step to attempt; 0 = ARKODE's estimate
  int table = -1;                // adaptive: ARKODE_ERKTableID; -1 = drumdem's default (see .cpp)
  double speed_scale_m_s = 1.0;  // U of the velocity tolerances above
  // adaptive: largest step = max_travel_fraction * L / (2 v_max), v_max the fastest disc at the
  // start of each advance (0 = no limit). See "Tunnelling" above.
  double max_travel_fraction = 0.5;
  int max_recoveries = 60;  // consecutive rejected trial stages before giving up
};

class ArkodeErk final : public Integrator {
 public:
  explicit ArkodeErk(const ArkodeErkSettings& settings);
  ~ArkodeErk() override;
  ArkodeErk(const ArkodeErk&) = delete;
  ArkodeErk& operator=(const ArkodeErk&) = delete;

  StepReport advance(System& system, double dt_s) override;
  IntegratorInfo info() const override;
  IntegratorStats stats() const override;
  // Steps restarted because a trial stage was rejected by the right-hand side (overlap, non-finite).
  std::uint64_t recoveries() const;

 private:
  struct Impl;  // keeps SUNDIALS types out of this header
  std::unique_ptr<Impl> impl_;
};

}  // namespace drumdem
