// SUNDIALS ARKODE ERKStep behind the Integrator interface; see arkode_erk.hpp for the design.
// API: ARKODE User Guide v6.4 (sundials.readthedocs.io, "Using the ERKStep time-stepping module"),
// checked against the installed 6.4.1 headers (arkode/arkode_erkstep.h) and arkode.c/erkstep.c
// (LLNL/sundials): arkCompleteStep applies the post-step hook to ycur, then re-evaluates f there.
#include "integrators/arkode_erk.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "integrators/arkode_vector_ops.hpp"
#include "integrators/factories.hpp"
#include "src/error.hpp"

namespace drumdem {
namespace {

// RAII owners of the SUNDIALS objects.
struct ContextFree {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorFree {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct StepperFree {
  void operator()(void* m) const { ERKStepFree(&m); }
};
struct TableFree {
  void operator()(ARKodeButcherTable b) const { ARKodeButcherTable_Free(b); }
};
using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextFree>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorFree>;
using StepperPtr = std::unique_ptr<void, StepperFree>;
using TablePtr = std::unique_ptr<std::remove_pointer_t<ARKodeButcherTable>, TableFree>;

// Adaptive default: ARKODE's own order-4 default, Zonneveld 4(3), 5 stages (Zonneveld 1963,
// ARKODE User Guide "Butcher tables"). Measured on P1..P8 at outputs every t_c/10 (see
// tests/test_arkode.cpp): its e_n error falls steadily with rel_tol, while Dormand–Prince 5(4)
// (table 8) and Verner 6(5) (table 10) scatter by 10x around their trend for similar work and
// Bogacki–Shampine 3(2) (table 1) needs ~1.5x the force evaluations for e_n error 1e-5.
constexpr int kDefaultTable = ARKODE_ZONNEVELD_5_3_4;
constexpr long kMaxStepsPerAdvance = 1000000;
constexpr double kRetryShrink = 0.25;  // first step after a rejected trial stage, x failed step

std::string flag_name(int flag) {
  char* p = ERKStepGetReturnFlagName(flag);  // malloc'd by SUNDIALS
  std::string s = p ? p : "ARK_UNKNOWN";
  std::free(p);
  return s;
}

// Classical 4th-order Runge–Kutta (Kutta 1901; Butcher 2008, Numerical Methods for ODEs, §23),
// no embedding: only for ERKStepSetFixedStep.
TablePtr classical_rk4() {
  double c[4] = {0.0, 0.5, 0.5, 1.0};
  double A[16] = {0.0, 0.0, 0.0, 0.0,  //
                  0.5, 0.0, 0.0, 0.0,  //
                  0.0, 0.5, 0.0, 0.0,  //
                  0.0, 0.0, 1.0, 0.0};
  double b[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
  TablePtr t(ARKodeButcherTable_Create(4, 4, 0, c, A, b, nullptr));
  if (!t) throw std::runtime_error("arkode: ARKodeButcherTable_Create returned NULL");
  return t;
}

// Any inf or nan makes the sum nan (x * 0 is nan for x = inf); one branch-free, vectorised pass.
bool all_finite(const double* v, std::size_t n) {
  double acc = 0.0;
#pragma omp simd reduction(+ : acc)
  for (std::size_t k = 0; k < n; ++k) acc += v[k] * 0.0;
  return acc == 0.0;
}

}  // namespace

struct ArkodeErk::Impl {
  explicit Impl(const ArkodeErkSettings& s) : cfg(s) {}

  ArkodeErkSettings cfg;
  // Destroyed in reverse order: the stepper, then the vectors, then the context.
  ContextPtr ctx;
  VectorPtr y_state;  // wraps sys.state()'s buffer (N_VMake_Serial: the data is not owned)
  VectorPtr y_out;    // ERKStepEvolve's output; unused, the post-step hook keeps sys.state()
  VectorPtr atol;
  arkode_ops::ErrorWeightData weights;  // atol and rel_tol, for error_weights
  N_Vector weights_set_for = nullptr;   // fixed step: the weight vector error_weights last filled
  sunindextype weights_length = 0;
  StepperPtr mem;

  System* sys = nullptr;
  std::uint64_t epoch = 0;
  Layout layout;
  double t_synced = 0;  // sys.time() at which ARKODE's y equals sys.state()
  double t_stop = 0, dt_advance = 0, dt_fixed = 0, overlap_limit = 0;
  double length_scale = 1;  // L = smallest disc radius [m]

  // Set by the callbacks (no allocation there), read by advance().
  bool rejected = false;
  const char* reject_reason = "";
  double reject_t = 0, reject_value = 0;
  std::exception_ptr error;
  std::string last_message;  // ARKODE's last error or warning text
  std::uint64_t steps_this_advance = 0;

  std::uint64_t evaluations = 0, recoveries = 0;
  IntegratorStats earlier;  // counts of ARKODE instances bound to a previous System

  bool fixed() const { return cfg.options.fixed_step; }

  void check(int flag, const char* call) const {
    if (flag >= 0) return;
    std::string msg = std::string("arkode: ") + call + " returned " + flag_name(flag);
    if (!last_message.empty()) msg += " (" + last_message + ")";
    throw std::runtime_error(msg);
  }

  // ---- callbacks (C frames: no exception may leave them) ----
  void flag_rejection(const char* why, double t, double value) {
    rejected = true;
    reject_reason = why;
    reject_t = t;
    reject_value = value;
  }

  static int rhs(double t, N_Vector y, N_Vector ydot, void* user_data) {
    Impl& self = *static_cast<Impl*>(user_data);
    try {
      const Layout l = self.layout;
      const std::size_t n = l.discs, size = l.size();
      const double* yd = N_VGetArrayPointer(y);
      double* d = N_VGetArrayPointer(ydot);
      if (!all_finite(yd, size)) {
        self.flag_rejection("non-finite trial state", t, 0);
        return 1;
      }
      const ConstStateView s{l, yd};
      std::copy(yd + 2 * n, yd + 4 * n, d);  // dx/dt = vx, dy/dt = vy
      // The overlap check rides on the force pass (the same measure as max_overlap_fraction).
      const double worst = self.sys->evaluate_watching_overlap(s, t, RatesView{l, d + 2 * n});
      ++self.evaluations;
      if (worst > self.overlap_limit) {
        self.flag_rejection("trial overlap beyond max_overlap_fraction", t, worst);
        return 1;
      }
      if (!all_finite(d + 2 * n, size - 2 * n)) {
        self.flag_rejection("non-finite rates", t, 0);
        return 1;
      }
      return 0;
    } catch (...) {
      self.error = std::current_exception();
      return -1;
    }
  }

  // After each accepted step: commit in sys, hand the projected zeta back to ARKODE.
  static int post_step(double t, N_Vector y, void* user_data) {
    Impl& self = *static_cast<Impl*>(user_data);
    try {
      const Layout l = self.layout;
      double* yd = N_VGetArrayPointer(y);
      if (!all_finite(yd, l.size())) {
        self.flag_rejection("non-finite accepted state", t, 0);
        return 1;
      }
      // Adaptive: an accepted state too deep is a recoverable rejection. Fixed step: any rejection is
      // an instability, and commit() below throws one naming the pair, so no pass is spent here.
      if (!self.fixed()) {
        const double worst = self.sys->max_overlap_fraction(ConstStateView{l, yd}, t);
        if (worst > self.overlap_limit) {
          self.flag_rejection("accepted overlap beyond max_overlap_fraction", t, worst);
          return 1;
        }
      }
      State& st = self.sys->state();
      std::copy(yd, yd + l.size(), st.buffer().data());
      // ARKODE shortens the last step by 4 ulp so as not to pass t_stop (arkode.c); land on it.
      const double snap = 100 * std::numeric_limits<double>::epsilon() * (std::abs(self.t_stop) + self.dt_advance);
      self.sys->commit(std::abs(t - self.t_stop) <= snap ? self.t_stop : t);
      const auto zeta = st.view().zeta();
      std::copy(zeta.begin(), zeta.end(), yd + 5 * l.discs);
      ++self.steps_this_advance;
      return 0;
    } catch (...) {
      self.error = std::current_exception();
      return -1;
    }
  }

  // The error weights of ERKStepSVtolerances (rel_tol, the per-component atol), in one pass.
  // Fixed step: the weights enter only ARKODE's "too much accuracy" check (no error test, no step
  // estimate), so they are computed once per weight vector, not at every step.
  static int error_weights(N_Vector y, N_Vector w, void* user_data) {
    Impl& self = *static_cast<Impl*>(user_data);
    if (self.fixed() && w == self.weights_set_for && N_VGetLength(w) == self.weights_length) return 0;
    self.weights_set_for = w;
    self.weights_length = N_VGetLength(w);
    return arkode_ops::error_weights(y, w, self.weights);
  }

  static void on_error(int, const char*, const char* function, char* msg, void* user_data) {
    Impl& self = *static_cast<Impl*>(user_data);
    try {
      self.last_message = std::string(function ? function : "") + ": " + (msg ? msg : "");
    } catch (...) {
    }
  }

  // ---- set-up ----
  void make_vectors(System& s) {
    layout = s.state().layout();
    const auto len = static_cast<sunindextype>(layout.size());
    y_state.reset(N_VMake_Serial(len, s.state().buffer().data(), ctx.get()));
    y_out.reset(N_VNew_Serial(len, ctx.get()));
    atol.reset(N_VNew_Serial(len, ctx.get()));
    if (!y_state || !y_out || !atol) throw std::runtime_error("arkode: N_Vector allocation failed");
    // drumdem's vectorised operations (arkode_vector_ops.hpp); ARKODE's clones of y_state inherit them.
    for (N_Vector v : {y_state.get(), y_out.get(), atol.get()}) arkode_ops::install_fast_serial_ops(v);
    weights = {atol.get(), cfg.options.rel_tol};
    weights_set_for = nullptr;  // ARKODE's vectors are new (create, resize): fill the weights again
    // Per-component absolute tolerances (arkode_erk.hpp): a length for x, y, zeta, a speed for v.
    const auto& radius = s.kernel().discs().radius_m;
    const double L = radius.empty() ? 1.0 : *std::min_element(radius.begin(), radius.end());
    length_scale = L;
    const double U = cfg.speed_scale_m_s, a = cfg.options.abs_tol;
    const MutableStateView tol{layout, N_VGetArrayPointer(atol.get())};
    std::fill(tol.x().begin(), tol.x().end(), a * L);
    std::fill(tol.y().begin(), tol.y().end(), a * L);
    std::fill(tol.vx().begin(), tol.vx().end(), a * U);
    std::fill(tol.vy().begin(), tol.vy().end(), a * U);
    std::fill(tol.spin().begin(), tol.spin().end(), a * U / L);
    std::fill(tol.zeta().begin(), tol.zeta().end(), a * L);
  }

  void create(System& s) {
    if (mem) {
      const IntegratorStats now = arkode_counts();
      earlier.steps += now.steps;
      earlier.rejected_steps += now.rejected_steps;
    }
    mem.reset();
    if (!ctx) {
      SUNContext c = nullptr;
      check(SUNContext_Create(nullptr, &c), "SUNContext_Create");
      ctx.reset(c);
    }
    make_vectors(s);
    void* m = ERKStepCreate(&Impl::rhs, s.time(), y_state.get(), ctx.get());
    if (!m) throw std::runtime_error("arkode: ERKStepCreate returned NULL");
    mem.reset(m);
    check(ERKStepSetErrHandlerFn(m, &Impl::on_error, this), "ERKStepSetErrHandlerFn");
    check(ERKStepSetUserData(m, this), "ERKStepSetUserData");
    check(ERKStepSetPostprocessStepFn(m, &Impl::post_step), "ERKStepSetPostprocessStepFn");
    if (fixed()) {
      const TablePtr rk4 = classical_rk4();
      check(ERKStepSetTable(m, rk4.get()), "ERKStepSetTable");  // ERKStep keeps its own copy
    } else {
      const int id = cfg.table < 0 ? kDefaultTable : cfg.table;
      check(ERKStepSetTableNum(m, static_cast<ARKODE_ERKTableID>(id)), "ERKStepSetTableNum");
      if (cfg.first_step_s > 0) check(ERKStepSetInitStep(m, cfg.first_step_s), "ERKStepSetInitStep");
    }
    check(ERKStepWFtolerances(m, &Impl::error_weights), "ERKStepWFtolerances");
    check(ERKStepSetMaxNumSteps(m, kMaxStepsPerAdvance), "ERKStepSetMaxNumSteps");
    dt_fixed = 0;
    sys = &s;
    epoch = s.epoch();
    t_synced = s.time();
    overlap_limit = s.kernel().setup().contact.max_overlap_fraction;
  }

  // Restart ARKODE from sys.state() at sys.time(), first step h (adaptive; 0 = ARKODE's estimate).
  void restart(double h) {
    if (!fixed()) check(ERKStepSetInitStep(mem.get(), h), "ERKStepSetInitStep");
    check(ERKStepReset(mem.get(), sys->time(), y_state.get()), "ERKStepReset");
  }

  double planned_step() const {
    double h = 0;
    check(ERKStepGetCurrentStep(mem.get(), &h), "ERKStepGetCurrentStep");
    return h;
  }

  // Bring ARKODE in line with the System: a new System, a new epoch (pair list, layout) or a
  // state moved in time outside this integrator.
  void sync(System& s) {
    if (&s != sys || !mem) return create(s);
    if (s.epoch() != epoch || s.time() != t_synced) {
      if (s.state().layout().size() != layout.size()) {  // neighbour rebuild: new length
        make_vectors(s);
        check(ERKStepResize(mem.get(), y_state.get(), 1.0, s.time(), nullptr, nullptr), "ERKStepResize");
        check(ERKStepWFtolerances(mem.get(), &Impl::error_weights), "ERKStepWFtolerances");
      } else {
        layout = s.state().layout();
        N_VSetArrayPointer(s.state().buffer().data(), y_state.get());
        restart(planned_step());
      }
      epoch = s.epoch();
      t_synced = s.time();
      overlap_limit = s.kernel().setup().contact.max_overlap_fraction;
    }
    N_VSetArrayPointer(s.state().buffer().data(), y_state.get());  // the buffer may have moved
  }

  // Tunnelling guard (arkode_erk.hpp): the step in which two discs close in by max_travel_fraction * L.
  double travel_limit(const System& s) const {
    const auto v = s.state().view();
    double v2 = 0;
    for (std::size_t i = 0; i < v.layout.discs; ++i) v2 = std::max(v2, v.vx()[i] * v.vx()[i] + v.vy()[i] * v.vy()[i]);
    return v2 > 0 ? cfg.max_travel_fraction * length_scale / (2 * std::sqrt(v2)) : 0.0;  // 0: no limit
  }

  IntegratorStats arkode_counts() const {
    IntegratorStats c;
    if (!mem) return c;
    long steps = 0, attempts = 0;
    check(ERKStepGetNumSteps(mem.get(), &steps), "ERKStepGetNumSteps");
    check(ERKStepGetNumStepAttempts(mem.get(), &attempts), "ERKStepGetNumStepAttempts");
    c.steps = static_cast<std::uint64_t>(steps);
    c.rejected_steps = static_cast<std::uint64_t>(attempts - steps);
    return c;
  }

  [[noreturn]] void give_up(const char* what) const {
    std::ostringstream os;
    os.precision(6);
    os << "t = " << reject_t << " s: arkode " << what << ": " << reject_reason;
    if (reject_value > 0) os << " (" << reject_value << " of the smaller radius, limit " << overlap_limit << ")";
    os << "; dt = " << dt_advance << " s";
    throw InstabilityError(os.str());
  }

  StepReport advance(System& s, double dt) {
    if (!(dt > 0) || !std::isfinite(dt)) reject_input(dt);
    if (s.state().layout().size() == 0) {  // nothing to integrate
      s.commit(s.time() + dt);
      return {s.time(), 1};
    }
    sync(s);
    void* m = mem.get();
    const double target = s.time() + dt;
    t_stop = target;
    dt_advance = dt;
    if (fixed() && dt != dt_fixed) {
      check(ERKStepSetFixedStep(m, dt), "ERKStepSetFixedStep");
      dt_fixed = dt;
    }
    if (!fixed() && cfg.max_travel_fraction > 0) check(ERKStepSetMaxStep(m, travel_limit(s)), "ERKStepSetMaxStep");
    // Adaptive: t + dt is a stop time. Fixed: one internal step of exactly dt in ARK_ONE_STEP mode
    // lands on t + dt by itself (tn + h) and returns ARKODE's own state, where a stop time would
    // shorten the step by 4 ulp and evaluate the interpolant at the stop time, a pass over
    // four vectors per step.
    if (!fixed()) check(ERKStepSetStopTime(m, target), "ERKStepSetStopTime");
    steps_this_advance = 0;
    int consecutive = 0;
    std::uint64_t steps_at_last_failure = 0;
    while (true) {
      rejected = false;
      last_message.clear();
      double t_ret = 0;
      const int flag = ERKStepEvolve(m, target, y_out.get(), &t_ret, fixed() ? ARK_ONE_STEP : ARK_NORMAL);
      if (error) std::rethrow_exception(std::exchange(error, nullptr));
      if (flag >= 0) break;
      if (!rejected) check(flag, "ERKStepEvolve");
      if (fixed()) give_up("fixed step rejected");
      // A rejected trial stage: restart from the committed state with a smaller first step.
      if (steps_this_advance > steps_at_last_failure) consecutive = 0;
      steps_at_last_failure = steps_this_advance;
      if (++consecutive > cfg.max_recoveries) give_up("step size collapsed after repeated rejections");
      const double remaining = target - s.time();
      double h = planned_step();
      if (!(h > 0) || h > remaining) h = remaining;
      ++recoveries;
      restart(kRetryShrink * h);
      check(ERKStepSetStopTime(m, target), "ERKStepSetStopTime");  // ERKStepReset clears t_stop
    }
    if (s.time() != target) {
      std::ostringstream os;
      os.precision(17);
      os << "arkode: ERKStepEvolve returned at t = " << s.time() << " s instead of the stop time " << target;
      throw std::runtime_error(os.str());
    }
    t_synced = s.time();
    return {s.time(), steps_this_advance};
  }

  [[noreturn]] static void reject_input(double dt) { drumdem::reject("dt", dt, "must be a finite time step > 0 [s]"); }
};

ArkodeErk::ArkodeErk(const ArkodeErkSettings& settings) : impl_(std::make_unique<Impl>(settings)) {
  const IntegratorOptions& o = settings.options;
  if (!(o.rel_tol > 0 && o.rel_tol < 1)) reject("rel_tol", o.rel_tol, "must lie in (0, 1)");
  if (!(o.abs_tol > 0)) reject("abs_tol", o.abs_tol, "must be > 0 (scaled per component, see arkode_erk.hpp)");
  if (!(settings.speed_scale_m_s > 0)) reject("speed_scale_m_s", settings.speed_scale_m_s, "must be > 0 [m/s]");
  if (!(settings.first_step_s >= 0)) reject("first_step_s", settings.first_step_s, "must be >= 0 [s]");
  if (settings.table > ARKODE_MAX_ERK_NUM) reject("table", settings.table, "must name an ARKODE ERK table");
  if (!(settings.max_travel_fraction >= 0))
    reject("max_travel_fraction", settings.max_travel_fraction, "must be >= 0 (0 = no step limit)");
  if (settings.max_recoveries < 1) reject("max_recoveries", settings.max_recoveries, "must be >= 1");
}

ArkodeErk::~ArkodeErk() = default;

StepReport ArkodeErk::advance(System& system, double dt_s) { return impl_->advance(system, dt_s); }

IntegratorInfo ArkodeErk::info() const {
  const ArkodeErkSettings& c = impl_->cfg;
  if (c.options.fixed_step)
    return {"arkode-fixed", 4, false, "SUNDIALS ARKODE ERKStep, classical RK4, one fixed step of dt per advance"};
  const int id = c.table < 0 ? kDefaultTable : c.table;
  const TablePtr t(ARKodeButcherTable_LoadERK(static_cast<ARKODE_ERKTableID>(id)));
  std::ostringstream os;
  os << "SUNDIALS ARKODE ERKStep, adaptive "
     << (id == ARKODE_ZONNEVELD_5_3_4 ? std::string("Zonneveld 4(3)") : "ERK table " + std::to_string(id)) << " ("
     << (t ? t->stages : 0) << " stages), rel_tol " << c.options.rel_tol << ", abs_tol " << c.options.abs_tol
     << " x (r_min for lengths, " << c.speed_scale_m_s << " m/s for speeds)";
  return {"arkode", t ? t->q : 0, true, os.str()};
}

IntegratorStats ArkodeErk::stats() const {
  IntegratorStats s = impl_->arkode_counts();
  s.steps += impl_->earlier.steps;
  s.rejected_steps += impl_->earlier.rejected_steps;
  s.force_evaluations = impl_->evaluations;  // kernel calls made by this integrator's right-hand side
  return s;
}

std::uint64_t ArkodeErk::recoveries() const { return impl_->recoveries; }

std::unique_ptr<Integrator> make_arkode_erk(const IntegratorOptions& options) {
  ArkodeErkSettings s;
  s.options = options;
  return std::make_unique<ArkodeErk>(s);
}

}  // namespace drumdem
