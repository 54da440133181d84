#pragma once
// Velocity Verlet's fast step, owned by VelocityVerlet (integrators/velocity_verlet.cpp): the
// drift, one pass over the pairs that evaluates the forces at the new positions and commits them,
// and the kick, on one thread or shared among several (docs/performance.md "Two threads"). The
// pass is the kernel's pair loop over the kernel's pair evaluator (src/pair_loop.hpp); what is
// Verlet's own is the step-size-dependent spring: the prediction zeta* = zeta_n + dt s_n the force
// sees and the trapezoid correction zeta_{n+1} = zeta* + dt/2 (s_{n+1} - s_n) that is committed.
#include <vector>

#include "src/system.hpp"

namespace drumdem {

class VerletStep {
 public:
  // One step of dt from the rates a (at the state's time) into b (at the new time): drift,
  // evaluate-and-commit, kick, then a note of the largest displacement since the last neighbour
  // build (System::neighbour_watch). Throws InstabilityError as a commit does.
  void advance(System& sys, double dt_s, RatesView a, RatesView b);
  // The fused pass alone at the System's state (for benchmarks): the rates into out and the commit
  // at the System's time, with the spring prediction of a step dt_s from the slips of `before`
  // (dt_s = 0: the state's own spring).
  CommitReport evaluate_and_commit(System& sys, double dt_s, RatesView before, RatesView out);

 private:
  struct KickResult {
    double non_finite;  // 0 when every disc of the range is finite after the kick, NaN otherwise
    double max_d2;      // largest squared displacement from the positions at the last build [m^2]
  };
  bool advance_shared(const ForceKernel& kernel, CommitTarget& c, PairShares& shares, double t1, double dt_s,
                      RatesView a, RatesView b, const PositionsAtBuild* at_build, CommitReport& report, KickResult& k);
  static void drift(MutableStateView s, RatesView a, double dt, std::size_t lo, std::size_t hi);
  static KickResult kick(MutableStateView s, RatesView a, RatesView b, double dt, const PositionsAtBuild* at_build,
                         std::size_t lo, std::size_t hi);
  std::vector<CommitSums> sums_;      // per thread, combined in thread order
  std::vector<double> kick_results_;  // per thread, one 64-byte line each
};

}  // namespace drumdem
