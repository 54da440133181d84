#pragma once
// What the reference solvers share of GSL: owning handles for the ODE and root-finding objects,
// a scoped switch of GSL's aborting error handler, and the location of an event inside one
// accepted step (Brent's method on the length of a single step from the last accepted state).
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>

#include <functional>
#include <memory>

namespace drumdem::verification::gsl {

struct StepDeleter {
  void operator()(gsl_odeiv2_step* p) const { gsl_odeiv2_step_free(p); }
};
struct ControlDeleter {
  void operator()(gsl_odeiv2_control* p) const { gsl_odeiv2_control_free(p); }
};
struct EvolveDeleter {
  void operator()(gsl_odeiv2_evolve* p) const { gsl_odeiv2_evolve_free(p); }
};
struct RootDeleter {
  void operator()(gsl_root_fsolver* p) const { gsl_root_fsolver_free(p); }
};
using Step = std::unique_ptr<gsl_odeiv2_step, StepDeleter>;
using Control = std::unique_ptr<gsl_odeiv2_control, ControlDeleter>;
using Evolve = std::unique_ptr<gsl_odeiv2_evolve, EvolveDeleter>;
using RootSolver = std::unique_ptr<gsl_root_fsolver, RootDeleter>;

// GSL's default error handler aborts; during a solve we want status codes (turned into exceptions).
// Note: the handler is process-global, so concurrent solves from several threads race on it.
struct ErrorHandlerOff {
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  ErrorHandlerOff() = default;
  ErrorHandlerOff(const ErrorHandlerOff&) = delete;
  ErrorHandlerOff& operator=(const ErrorHandlerOff&) = delete;
  ~ErrorHandlerOff() { gsl_set_error_handler(old); }
};

// The step fraction theta in [0, 1] at which g(theta) first becomes < 0, for an event function g
// evaluated on single steps of fraction theta from the last accepted state, g(1) < 0 expected.
// g0 = g(0); when g0 == 0 (a mode just entered) a point inside the step where g > 0 is searched
// first, and 0 is returned if there is none (the event happens at once). Returns the upper end of
// the final bracket: the event function has (just) changed sign there. 1 if g(1) >= 0 (the sign
// change was a rounding artefact of the accepted step).
double locate_event(gsl_root_fsolver* solver, const std::function<double(double)>& g, double g0);

}  // namespace drumdem::verification::gsl
