#pragma once
// The integration machinery the reference collision solvers share (docs/verification.md "The 1-D
// reference"): GSL rk8pd on the dimensionless contact, with u = sqrt(x) as the independent variable
// near x = 0 (from the touch until x' = 1/2, and from where x is back at that switch value down to
// x = 0; dtau/du = 2u/x' makes the right-hand side polynomial and hits x = 0 exactly) and tau around
// maximum compression; events found by a sign change over an accepted step and located by Brent's
// method on single steps from the last accepted state. A problem supplies its rates in tau, its own
// events (F_n = 0, stick/slip) and what they do.
#include <array>
#include <optional>
#include <vector>

#include "verification/gsl_support.hpp"

namespace drumdem::verification::phased {

constexpr std::size_t kMaxDim = 10;

// A scaled damping b (1 - e_n ~ b) below which both reference solvers take the contact as
// undamped: the effect lies far below their tolerance, while with b > 0 the contact starts in
// stick, whose end, at tau ~ b^2 (1e-50 for A ~ 1e-30 s with the study's discs), cannot be
// located (a rebound above e = 1 came out of the round-off, or GSL's step failed).
constexpr double kNegligibleDamping = 1e-20;
using Vec = std::array<double, kMaxDim>;
enum class Variable { u_forward, tau, u_backward };

// The state at one point of the contact, whatever the current independent variable. y[0] is the
// integrator's (x in the tau phase, tau in the u phases) and is kept apart as x and tau;
// y[1] = p = dx/dtau; y[2..] belong to the problem.
struct Point {
  double tau = 0, x = 0, sqrt_x = 0;  // sqrt_x is exactly u in the u phases (no sqrt of a rounded x)
  Vec y{};
};

class Solver {
 public:
  Solver(std::size_t dim, double rel_tol);
  virtual ~Solver() = default;
  // The GSL system points at this object: neither copyable nor movable.
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  // From the touch (x = 0, p = 1 in start) to the end of the contact: x back to 0, or a problem
  // event that ends it. Returns the state at the end.
  Point run(const Point& start);
  double tau_max() const { return tau_max_; }
  double x_max() const { return x_max_; }

 protected:
  // d y[k] / d tau for k = 1 .. dim-1 (y[0]: handled here).
  virtual void tau_rates(const Point& st, double* rates) const = 0;
  // The problem's active events (ids >= 0), in order of precedence at a tie.
  virtual void active_events(std::vector<int>& events) const = 0;
  // Event function: the event is a crossing from >= 0 to < 0; nullopt where it is undefined.
  virtual std::optional<double> event_value(int event, const Point& st) const = 0;
  // True for an event that ends a mode entered by a problem event and so starts at 0 there.
  virtual bool starts_at_zero(int event) const = 0;
  // Applies the problem's event at st (its components may change); true when the contact ends.
  virtual bool apply_event(int event, Point& st) = 0;
  bool max_found() const { return max_found_; }
  Variable variable() const { return var_; }

 private:
  static int rhs(double t, const double y[], double dydt[], void* self);
  Point unpack(double t, const double* y) const;
  Point single_step(double t0, const Vec& y0, double h, double theta) const;
  void enter_phase(Variable var, const Point& st, double h_start);
  std::optional<double> value(int event, const Point& st) const;
  bool apply(int event, Point st);

  std::size_t dim_;
  gsl_odeiv2_system sys_{};
  gsl::Step step_;
  gsl::Control control_;
  gsl::Evolve evolve_;
  gsl::RootSolver root_;
  Variable var_ = Variable::u_forward;
  double t_ = 0, h_ = 0;
  Vec y_{};
  bool max_found_ = false;
  bool fresh_ = false;   // a problem event changed a mode at the start of the current step
  double x_switch_ = 0;  // x at the u -> tau handover, reused for tau -> u
  double tau_max_ = 0, x_max_ = 0;
  Point end_;
};

}  // namespace drumdem::verification::phased
