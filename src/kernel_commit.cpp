// The force kernel's commit and what it measures off the hot path: the overlap check, the
// finiteness check, the energies and the kinematics of one pair (src/force_kernel.hpp).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "src/contact_law.hpp"
#include "src/error.hpp"
#include "src/force_kernel.hpp"
#include "src/pair_loop.hpp"

namespace drumdem {
namespace {

// The commit of the state as it is: the spring zeta the integrator reached is truncated, a pair
// found apart has its history cleared (unconditionally: an ODE integrator's trial stages may have
// moved the spring of a pair that touched only inside the step).
struct CommitPass {
  static constexpr bool kForces = false;
  pair::HistoryArrays h;
  CommitSums sums;
  [[gnu::always_inline]] bool committed(std::size_t p) const { return h.touching[p]; }
  [[gnu::always_inline]] double k_t(std::size_t p) const { return h.k_t[p]; }
  [[gnu::always_inline]] double spring(std::size_t p) const { return h.zeta[p]; }
  [[gnu::always_inline]] void apart(std::size_t p) const { pair::clear_history(h, p); }
  template <bool Friction, bool Damping, bool Untruncated>
  [[gnu::always_inline]] void contact(std::size_t p, const PairLaw& law, const pair::Geometry& g,
                                      const pair::NormalForce& f, bool wall, double spring, double v_floor_m_s) {
    pair::commit_contact<Friction, Damping, Untruncated>(law, g, f, wall, spring, v_floor_m_s, h, p, sums);
  }
};

}  // namespace

CommitReport ForceKernel::commit(MutableStateView s, const PairList& pairs, ContactHistory& h, double t_s,
                                 EnergyLedger& ledger) const {
  check_discs(s, t_s);
  const PairLoopInputs in = loop_inputs(s, pairs, t_s);
  CommitPass pass{{s.zeta().data(), h.k_t.data(), h.inv_k_t.data(), h.impact_speed_m_s.data(), h.touching.data()}, {}};
  with_commit_capabilities(capabilities_, [&]<bool F, bool D, bool C, bool U, bool A>() {
    pair_loop<F, D, C, U, A>(in, 0, pairs.size(), pass, {});
  });
  pass.sums.contacts = count_contacts(h.touching.data(), 0, pairs.size());
  return finish_commit(s, pairs, pass.sums, t_s, ledger);
}

CommitReport ForceKernel::finish_commit(ConstStateView s, const PairList& pairs, const CommitSums& sums, double t_s,
                                        EnergyLedger& ledger) const {
  const double limit = setup_.contact.max_overlap_fraction;
  if (sums.worst_fraction > limit) {
    // the first pair beyond the limit, in pair order (the rare path: the run stops here)
    const PairLoopInputs in = loop_inputs(s, pairs, t_s);
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      pair::Geometry g;
      if (!pair_geometry<true>(in, p, g)) continue;
      const double fraction = g.xi_m * pair_law(in, p).inv_r_min;
      if (fraction > limit) overlap_failure(p, pairs, fraction, t_s);
    }
  }
  ledger.book(sums, t_s);
  return {sums.contacts, sums.worst_fraction};
}

double ForceKernel::max_overlap_fraction(ConstStateView s, const PairList& pairs, double t_s) const {
  const PairLoopInputs in = loop_inputs(s, pairs, t_s);
  double worst = 0;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    pair::Geometry g;
    if (!pair_geometry<true>(in, p, g)) continue;
    worst = std::max(worst, g.xi_m * pair_law(in, p).inv_r_min);  // xi / min(r_i, r_j), as every commit
  }
  return worst;
}

void ForceKernel::overlap_failure(std::size_t p, const PairList& pairs, double fraction, double t_s) const {
  const std::size_t n = discs_.size();
  const std::uint32_t i = pairs.i[p], j = pairs.j[p];
  std::ostringstream os;
  os << "t = " << t_s << " s: pair " << p << " (disc " << i << ", "
     << (j < n ? "disc " + std::to_string(j) : "wall " + std::to_string(j - n)) << ") overlaps by " << fraction
     << " of the smaller radius, beyond max_overlap_fraction = " << setup_.contact.max_overlap_fraction
     << (j >= n && fraction >= 1 ? ": the disc has left the drum" : "")
     << ": the time step is too large for this contact";
  throw InstabilityError(os.str());
}

void ForceKernel::check_discs(ConstStateView s, double t_s) const {
  for (std::size_t i = 0; i < discs_.size(); ++i) {
    if (!std::isfinite(s.x()[i] + s.y()[i] + s.vx()[i] + s.vy()[i] + s.spin()[i])) {
      std::ostringstream os;
      os << "t = " << t_s << " s: disc " << i << " has a non-finite position or velocity";
      throw InstabilityError(os.str());
    }
  }
}

PairKinematics ForceKernel::kinematics(ConstStateView s, const PairList& pairs, std::size_t p, double t_s) const {
  const PairLoopInputs in = loop_inputs(s, pairs, t_s);
  PairKinematics k;
  pair::Geometry g;
  if (pair_geometry<false>(in, p, g)) {
    const PairLaw& law = pair_law(in, p);
    k.force_n =
        (capabilities_.clamp ? pair::normal_force<true, true>(law, g) : pair::normal_force<true, false>(law, g)).f_n_N;
  }
  k.xi_m = g.xi_m;
  k.vn_m_s = g.vn_m_s;
  k.slip_m_s = g.vs_m_s;
  k.nx = g.nx;
  k.ny = g.ny;
  return k;
}

MechanicalEnergy ForceKernel::energy(ConstStateView s, const PairList& pairs, const ContactHistory& h) const {
  MechanicalEnergy e;
  for (std::size_t i = 0; i < discs_.size(); ++i) {
    const double vx = s.vx()[i], vy = s.vy()[i], spin = s.spin()[i];
    e.kinetic_J += 0.5 * discs_.mass_kg[i] * (vx * vx + vy * vy) + 0.5 * discs_.inertia_kg_m2[i] * spin * spin;
    e.gravitational_J -= discs_.mass_kg[i] * (setup_.gravity_x_m_s2 * s.x()[i] + setup_.gravity_y_m_s2 * s.y()[i]);
  }
  const PairLoopInputs in = loop_inputs(s, pairs, 0.0);
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    pair::Geometry g;
    if (!pair_geometry<true>(in, p, g)) continue;
    e.normal_elastic_J += contact::normal_elastic_energy(pair_law(in, p).k_n, g.xi_m);
    if (!h.touching[p]) continue;
    if (!capabilities_.untruncated) {
      e.tangential_elastic_J += 0.5 * h.k_t[p] * s.zeta()[p] * s.zeta()[p];
    } else {  // the capped force's energy F_t^2 / (2 k_t) (docs/model.md "Energy and momentum budgets")
      const PairLaw& law = pair_law(in, p);
      const double f_n =
          (capabilities_.clamp ? pair::normal_force<true, true>(law, g) : pair::normal_force<true, false>(law, g))
              .f_n_N;
      const double f_t = contact::tangential_force(h.k_t[p], s.zeta()[p], law.mu, f_n);
      e.tangential_elastic_J += 0.5 * f_t * f_t * h.inv_k_t[p];
    }
  }
  return e;
}

}  // namespace drumdem
