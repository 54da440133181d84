#pragma once
// The one loop over the pairs, for every pass (the HOOMD driver shape): per pair the evaluator of
// src/pair_evaluator.hpp, and around it what the pass does with the result (a Pass policy): the
// plain evaluation writes the slips, the commit applies the commit rules, velocity Verlet's fused
// step does both with its own spring prediction (integrators/verlet_step.cpp). A fast pass earns
// its speed by how it loops and stores, never by a second copy of the formulas.
#include <cstddef>
#include <cstdint>

#include "src/contact_law.hpp"
#include "src/pair_evaluator.hpp"
#include "src/pair_table.hpp"
#include "src/state.hpp"
#include "src/thread_partition.hpp"

namespace drumdem {

// What a pass reads, as raw pointers and constants (ForceKernel::loop_inputs).
struct PairLoopInputs {
  pair::DiscArrays discs;
  const double *inv_mass, *inv_inertia;
  const std::uint32_t* species;  // of each disc
  const std::uint32_t *pi, *pj;  // the pair list
  const PairLaw* laws;           // PairTable::laws(): law of (species s, column c) at s * law_columns + c
  std::size_t law_columns, species_count, discs_count;
  pair::Walls walls;
  double v_floor_m_s, t_s;
  bool contact_arm;  // LeverArm::contact_point, for pair_geometry (the passes compile it in)
};

// Where a pass writes the accelerations: into ax, ay, alpha for the discs [lo, hi), and for a
// partner disc j outside them into the crossing buffers cx, cy, ct (a thread's share of a pass,
// src/thread_partition.hpp). A pass that owns every disc has [lo, hi) = [0, n).
struct ForceOut {
  double *ax, *ay, *alpha;
  std::size_t lo, hi;
  double *cx, *cy, *ct;
  static ForceOut whole(RatesView r) {
    return {r.ax().data(),  r.ay().data(), r.alpha().data(), 0,
            r.layout.discs, r.ax().data(), r.ay().data(),    r.alpha().data()};
  }
};

// The scene's capabilities: each combination is its own compiled loop (a scene pays only for
// what it uses, docs/performance.md).
struct Capabilities {
  bool friction = false, damping = false, clamp = false;  // clamp: the force end criterion
  bool untruncated = false;  // the untruncated tangential law (with friction): changes the commit only
  bool contact_arm = false;  // LeverArm::contact_point (with friction): changes the disc–disc arms only
};
// Calls f.template operator()<Friction, Damping, Clamp, ContactArm>() with c as compile-time
// constants (the contact-point arm only with friction: without F_t the arms are moot).
template <class F>
void with_capabilities(const Capabilities& c, F&& f) {
  switch ((c.friction ? 4 : 0) | (c.damping ? 2 : 0) | (c.clamp ? 1 : 0)) {
    case 0:
      return f.template operator()<false, false, false, false>();
    case 1:
      return f.template operator()<false, false, true, false>();
    case 2:
      return f.template operator()<false, true, false, false>();
    case 3:
      return f.template operator()<false, true, true, false>();
    case 4:
      return c.contact_arm ? f.template operator()<true, false, false, true>()
                           : f.template operator()<true, false, false, false>();
    case 5:
      return c.contact_arm ? f.template operator()<true, false, true, true>()
                           : f.template operator()<true, false, true, false>();
    case 6:
      return c.contact_arm ? f.template operator()<true, true, false, true>()
                           : f.template operator()<true, true, false, false>();
    default:
      return c.contact_arm ? f.template operator()<true, true, true, true>()
                           : f.template operator()<true, true, true, false>();
  }
}

// For the passes that commit: calls f.template operator()<Friction, Damping, Clamp, Untruncated,
// ContactArm>(), the tangential law compiled in too (hoisted out of the pair loop; without friction
// it is moot).
template <class F>
void with_commit_capabilities(const Capabilities& c, F&& f) {
  if (c.friction && c.untruncated)
    return with_capabilities(c, [&]<bool Fr, bool D, bool C, bool A>() { f.template operator()<Fr, D, C, true, A>(); });
  with_capabilities(c, [&]<bool Fr, bool D, bool C, bool A>() { f.template operator()<Fr, D, C, false, A>(); });
}

// The pairs [p0, p1) through the evaluator. A Pass provides:
//   static constexpr bool kForces             whether the pass applies forces (the commit does not)
//   bool committed(p), double k_t(p)          the pair's history, for its tangential stiffness
//   double spring(p)                          the spring length the force sees
//   void apart(p)                             the pair does not touch
//   void contact<Friction, Damping, Untruncated>(p, law, g, f, wall, spring, v_floor)   a touching pair,
//                                             after F_n (Untruncated: the tangential law, for a commit)
// Everything the loop reads is held in locals (registers): read through a struct in memory, each
// store would make the compiler reload it (docs/performance.md).
template <bool Friction, bool Damping, bool Clamp, bool Untruncated = false, bool ContactArm = false, class Pass>
[[gnu::always_inline]] inline void pair_loop(const PairLoopInputs& in, std::size_t p0, std::size_t p1, Pass& pass,
                                             const ForceOut& out) {
  const pair::DiscArrays d = in.discs;
  const pair::Walls walls = in.walls;
  const double* __restrict inv_m = in.inv_mass;
  const double* __restrict inv_i = in.inv_inertia;
  const std::uint32_t* __restrict species = in.species;
  const std::uint32_t* __restrict pi = in.pi;
  const std::uint32_t* __restrict pj = in.pj;
  const PairLaw* __restrict laws = in.laws;
  const std::size_t n = in.discs_count, columns = in.law_columns, wall_column = in.species_count;
  const double v_floor = in.v_floor_m_s, t_s = in.t_s;
  double* __restrict ax = out.ax;
  double* __restrict ay = out.ay;
  double* __restrict alpha = out.alpha;
  // disc j's share goes to the output when this pass owns j, else to the crossing buffers
  const std::size_t own_lo = out.lo, own_span = out.hi - out.lo;
  double* const cx = out.cx;
  double* const cy = out.cy;
  double* const ct = out.ct;
  for (std::size_t p = p0; p < p1; ++p) {
    const std::uint32_t i = pi[p], j = pj[p];
    pair::Geometry g;
    const PairLaw* law;
    const bool wall = j >= n;
    if (!wall) {
      if (!pair::disc_disc<true, ContactArm>(d, i, j, g)) {
        pass.apart(p);
        continue;
      }
      law = laws + species[i] * columns + species[j];
    } else {
      if (!pair::disc_wall<true>(d, walls, i, j - n, t_s, g)) {
        pass.apart(p);
        continue;
      }
      law = laws + species[i] * columns + wall_column + (j - n);
    }
    const pair::NormalForce f = pair::normal_force<Damping, Clamp>(*law, g);
    const double spring = pass.spring(p);
    double f_t = 0.0;
    if constexpr (Friction && Pass::kForces)
      f_t = contact::tangential_force(pair::contact_stiffness(pass.committed(p), pass.k_t(p), *law, g.vn_m_s, v_floor),
                                      spring, law->mu, f.f_n_N);
    pass.template contact<Friction, Damping, Untruncated>(p, *law, g, f, wall, spring, v_floor);
    if constexpr (Pass::kForces) {
      const pair::PairForce F = pair::pair_force(g, f.f_n_N, f_t);
      ax[i] += F.fx_N * inv_m[i];
      ay[i] += F.fy_N * inv_m[i];
      alpha[i] += F.torque_i_N_m * inv_i[i];
      if (!wall) {
        const bool own = j - own_lo < own_span;  // unsigned: j in [lo, hi)
        double* const tx = own ? ax : cx;
        double* const ty = own ? ay : cy;
        double* const tt = own ? alpha : ct;
        tx[j] -= F.fx_N * inv_m[j];
        ty[j] -= F.fy_N * inv_m[j];
        tt[j] += F.torque_j_N_m * inv_i[j];
      }
    }
  }
}

// Thread t's part of a pass shared by the threads of an enclosing OpenMP parallel region, every one
// of which must call it: run(p0, p1, out) over t's pairs with an output that sends a partner owned
// by another thread to t's crossing buffers; then, after a barrier, the other threads' shares of
// t's discs are added in (PairShares::gather).
template <class Run>
void shared_pair_pass(std::size_t t, PairShares& shares, RatesView rates, Run&& run) {
  const ThreadPartition& part = shares.partition();
  double* const c = shares.crossing(t);
  const std::size_t stride = shares.stride();
  const ForceOut out{rates.ax().data(),  rates.ay().data(),      rates.alpha().data(),
                     part.disc_begin[t], part.disc_begin[t + 1], c,
                     c + stride,         c + 2 * stride};
  run(part.pair_begin[t], part.pair_begin[t + 1], out);
#pragma omp barrier
  shares.gather(t, out.ax, out.ay, out.alpha);
}

// Pair p alone, off the hot path: its geometry (EarlyOut as in pair::disc_disc) and its law.
template <bool EarlyOut>
bool pair_geometry(const PairLoopInputs& in, std::size_t p, pair::Geometry& g) {
  const std::uint32_t i = in.pi[p], j = in.pj[p];
  if (j < in.discs_count)
    return in.contact_arm ? pair::disc_disc<EarlyOut, true>(in.discs, i, j, g)
                          : pair::disc_disc<EarlyOut, false>(in.discs, i, j, g);
  return pair::disc_wall<EarlyOut>(in.discs, in.walls, i, j - in.discs_count, in.t_s, g);
}
inline const PairLaw& pair_law(const PairLoopInputs& in, std::size_t p) {
  const std::uint32_t i = in.pi[p], j = in.pj[p];
  const std::size_t column = j < in.discs_count ? in.species[j] : in.species_count + (j - in.discs_count);
  return in.laws[in.species[i] * in.law_columns + column];
}

// The touching pairs among [p0, p1) after a commit.
inline std::size_t count_contacts(const std::uint8_t* touching, std::size_t p0, std::size_t p1) {
  std::size_t contacts = 0;
  for (std::size_t p = p0; p < p1; ++p) contacts += touching[p];
  return contacts;
}

}  // namespace drumdem
