#include "src/force_kernel.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>

#include "src/error.hpp"
#include "src/pair_loop.hpp"

namespace drumdem {
namespace {

// The plain evaluation: the state's spring, the slips out, no history written.
struct EvaluatePass {
  static constexpr bool kForces = true;
  const double* zeta;
  const double* k_t_of;
  const std::uint8_t* touching;
  double* slip;
  [[gnu::always_inline]] bool committed(std::size_t p) const { return touching[p]; }
  [[gnu::always_inline]] double k_t(std::size_t p) const { return k_t_of[p]; }
  [[gnu::always_inline]] double spring(std::size_t p) const { return zeta[p]; }
  [[gnu::always_inline]] void apart(std::size_t p) const { slip[p] = 0.0; }
  template <bool Friction, bool Damping, bool>
  [[gnu::always_inline]] void contact(std::size_t p, const PairLaw&, const pair::Geometry& g, const pair::NormalForce&,
                                      bool, double, double) const {
    slip[p] = Friction ? g.vs_m_s : 0.0;
  }
};

// The same, keeping the largest xi / min(r_i, r_j) over the touching pairs (max_overlap_fraction's
// measure) on the way. A pass of its own, so that the plain evaluation is not changed by it.
struct WatchingEvaluatePass : EvaluatePass {
  double worst = 0.0;
  template <bool Friction, bool Damping, bool Untruncated>
  [[gnu::always_inline]] void contact(std::size_t p, const PairLaw& law, const pair::Geometry& g,
                                      const pair::NormalForce& f, bool wall, double spring, double v_floor) {
    EvaluatePass::contact<Friction, Damping, Untruncated>(p, law, g, f, wall, spring, v_floor);
    worst = std::max(worst, g.xi_m * law.inv_r_min);
  }
};

}  // namespace

ForceKernel::ForceKernel(KernelSetup setup, const std::vector<std::uint32_t>& species_of_disc)
    : setup_(std::move(setup)) {
  for (std::size_t m = 0; m < setup_.materials.size(); ++m)
    validate(setup_.materials[m], "materials[" + std::to_string(m) + "].");
  for (std::size_t s = 0; s < setup_.species.size(); ++s)
    validate(setup_.species[s], setup_.materials.size(), "species[" + std::to_string(s) + "].");
  validate(setup_.contact, "contact.");
  for (std::size_t d = 0; d < setup_.drums.size(); ++d)
    if (const auto mu = setup_.drums[d].friction_mu; mu && !(*mu >= 0 && std::isfinite(*mu)))
      reject("drums[" + std::to_string(d) + "].friction_mu", *mu, "must be a finite number >= 0");
  if (!(setup_.thickness_m > 0)) reject("thickness_m", setup_.thickness_m, "must be > 0 [m]");
  table_ =
      PairTable(setup_.materials, setup_.species, setup_.thickness_m, setup_.contact, setup_.flat_walls, setup_.drums);
  const std::size_t n = species_of_disc.size();
  discs_.species = species_of_disc;
  for (auto* v : {&discs_.radius_m, &discs_.mass_kg, &discs_.inertia_kg_m2, &discs_.inv_mass, &discs_.inv_inertia})
    v->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (species_of_disc[i] >= setup_.species.size())
      reject("disc[" + std::to_string(i) + "].species", species_of_disc[i], "must name a defined species");
    const Species& sp = setup_.species[species_of_disc[i]];
    discs_.radius_m[i] = sp.radius_m;
    discs_.mass_kg[i] = disc_mass(sp, setup_.thickness_m);
    discs_.inertia_kg_m2[i] = disc_inertia(sp, setup_.thickness_m);
    discs_.inv_mass[i] = 1.0 / discs_.mass_kg[i];
    discs_.inv_inertia[i] = 1.0 / discs_.inertia_kg_m2[i];
  }
  capabilities_.friction = setup_.contact.friction_mu > 0;
  for (const DrumWall& d : setup_.drums)
    capabilities_.friction = capabilities_.friction || d.friction_mu.value_or(0) > 0;
  for (const Material& m : setup_.materials) capabilities_.damping = capabilities_.damping || m.dissipation_a_s > 0;
  capabilities_.clamp = setup_.contact.end == EndCriterion::force;
  capabilities_.untruncated = setup_.contact.tangential_law == TangentialLaw::untruncated;
  capabilities_.contact_arm = setup_.contact.lever_arm == LeverArm::contact_point;
}

void ForceKernel::permute_discs(const std::vector<std::uint32_t>& order) {
  auto permute = [&](auto& v) {
    auto old = v;
    for (std::size_t k = 0; k < order.size(); ++k) v[k] = old[order[k]];
  };
  permute(discs_.radius_m);
  permute(discs_.mass_kg);
  permute(discs_.inertia_kg_m2);
  permute(discs_.inv_mass);
  permute(discs_.inv_inertia);
  permute(discs_.species);
}

void ForceKernel::set_drum_motion(std::size_t drum, double omega_rad_s, double start_s, double duration_s) {
  DrumWall& d = setup_.drums.at(drum);
  d.omega_rad_s = omega_rad_s;
  d.spin_up_start_s = start_s;
  d.spin_up_duration_s = duration_s;
}

const PairLaw& ForceKernel::law(const PairList& pairs, std::size_t p) const {
  const std::uint32_t i = pairs.i[p], j = pairs.j[p];
  const std::size_t n = discs_.size();
  return j < n ? table_.disc(discs_.species[i], discs_.species[j]) : table_.wall(discs_.species[i], j - n);
}

PairLoopInputs ForceKernel::loop_inputs(ConstStateView s, const PairList& pairs, double t_s) const {
  return {{s.x().data(), s.y().data(), s.vx().data(), s.vy().data(), s.spin().data(), discs_.radius_m.data()},
          discs_.inv_mass.data(),
          discs_.inv_inertia.data(),
          discs_.species.data(),
          pairs.i.data(),
          pairs.j.data(),
          table_.laws(),
          table_.columns(),
          table_.species(),
          discs_.size(),
          {setup_.flat_walls.data(), setup_.flat_walls.size(), setup_.drums.data()},
          setup_.contact.impact_speed_floor_m_s,
          t_s,
          capabilities_.contact_arm};
}

void ForceKernel::initialise_rates(RatesView out, std::size_t lo, std::size_t hi) const {
  double* const ax = out.ax().data();
  double* const ay = out.ay().data();
  double* const alpha = out.alpha().data();
  for (std::size_t i = lo; i < hi; ++i) {
    ax[i] = setup_.gravity_x_m_s2;
    ay[i] = setup_.gravity_y_m_s2;
    alpha[i] = 0.0;
  }
}

void ForceKernel::evaluate(ConstStateView s, const PairList& pairs, const ContactHistory& h, double t_s, RatesView out,
                           PairShares* shares) const {
  const PairLoopInputs in = loop_inputs(s, pairs, t_s);
  const EvaluatePass pass{s.zeta().data(), h.k_t.data(), h.touching.data(), out.slip().data()};
  const int threads = shares ? shares->threads() : 1;
  with_capabilities(capabilities_, [&]<bool F, bool D, bool C, bool A>() {
    bool shared = threads > 1;
    if (shared) {
#pragma omp parallel num_threads(threads)
      {
        if (omp_get_num_threads() != threads) {
          shared = false;  // every thread sees the same count: all skip, no barrier is left waiting
        } else {
          const auto t = static_cast<std::size_t>(omp_get_thread_num());
          initialise_rates(out, shares->disc_begin(t), shares->disc_begin(t + 1));
          shared_pair_pass(t, *shares, out, [&](std::size_t p0, std::size_t p1, const ForceOut& o) {
            EvaluatePass mine = pass;
            pair_loop<F, D, C, false, A>(in, p0, p1, mine, o);
          });
        }
      }
    }
    if (!shared) {
      initialise_rates(out, 0, discs_.size());
      EvaluatePass mine = pass;
      pair_loop<F, D, C, false, A>(in, 0, pairs.size(), mine, ForceOut::whole(out));
    }
  });
}

double ForceKernel::evaluate_watching_overlap(ConstStateView s, const PairList& pairs, const ContactHistory& h,
                                              double t_s, RatesView out, PairShares* shares) const {
  return evaluate_pass<true>(s, pairs, h, t_s, out, shares);  // the only instantiation
}

// evaluate() with the watching pass: the same pass but for the overlap measure (evaluate() keeps
// its own body, so that its code is exactly what it was).
template <bool Watch>
double ForceKernel::evaluate_pass(ConstStateView s, const PairList& pairs, const ContactHistory& h, double t_s,
                                  RatesView out, PairShares* shares) const {
  const PairLoopInputs in = loop_inputs(s, pairs, t_s);
  using Pass = std::conditional_t<Watch, WatchingEvaluatePass, EvaluatePass>;
  const EvaluatePass plain{s.zeta().data(), h.k_t.data(), h.touching.data(), out.slip().data()};
  const Pass pass = [&]() -> Pass {
    if constexpr (Watch)
      return WatchingEvaluatePass{plain};
    else
      return plain;
  }();
  const int threads = shares ? shares->threads() : 1;
  double worst = 0.0;
  with_capabilities(capabilities_, [&]<bool F, bool D, bool C, bool A>() {
    bool shared = threads > 1;
    if (shared) {
#pragma omp parallel num_threads(threads)
      {
        if (omp_get_num_threads() != threads) {
          shared = false;  // every thread sees the same count: all skip, no barrier is left waiting
        } else {
          const auto t = static_cast<std::size_t>(omp_get_thread_num());
          initialise_rates(out, shares->disc_begin(t), shares->disc_begin(t + 1));
          shared_pair_pass(t, *shares, out, [&](std::size_t p0, std::size_t p1, const ForceOut& o) {
            Pass mine = pass;
            pair_loop<F, D, C, false, A>(in, p0, p1, mine, o);
            if constexpr (Watch) {
#pragma omp critical(drumdem_evaluate_worst)
              worst = std::max(worst, mine.worst);
            }
          });
        }
      }
    }
    if (!shared) {
      initialise_rates(out, 0, discs_.size());
      Pass mine = pass;
      pair_loop<F, D, C, false, A>(in, 0, pairs.size(), mine, ForceOut::whole(out));
      if constexpr (Watch) worst = mine.worst;
    }
  });
  return worst;
}

}  // namespace drumdem
