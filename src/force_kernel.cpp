#include "src/force_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <omp.h>

#include "src/contact_law.hpp"
#include "src/error.hpp"

namespace drumdem {
namespace {

// Where two bodies touch and how they move there (PHYSICS.md §1 sign conventions):
// n points from the partner to disc i, the tangent is t = z x n = (-n_y, n_x),
// vn = d(xi)/dt (> 0 approaching), vs = slip of the contact points along t.
struct Geometry {
  double xi, nx, ny, vn, vs;
  double wall_speed;  // R * Omega of a moving drum wall at the contact (0 otherwise)
};

// Each geometry function returns whether the pair touches (xi > 0). With EarlyOut (the hot loop)
// it stops as soon as the pair is known to be apart; without, it fills g for a gap too (xi < 0).

// Disc–disc. Lever arm of each disc = its undeformed radius (the reference cases' convention).
template <bool EarlyOut>
[[gnu::always_inline]] inline bool disc_geometry(ConstStateView s, const DiscProperties& d, std::uint32_t i, std::uint32_t j,
                          Geometry& g) {
  const double dx = s.x()[i] - s.x()[j], dy = s.y()[i] - s.y()[j];
  const double rs = d.radius_m[i] + d.radius_m[j];
  const double d2 = dx * dx + dy * dy;
  if (EarlyOut && !(d2 < rs * rs)) return false;
  const double dist = std::sqrt(d2);
  const double inv = dist > 0 ? 1.0 / dist : 0.0;
  g.nx = dist > 0 ? dx * inv : 1.0;  // coincident centres: any normal will do
  g.ny = dy * inv;
  g.xi = rs - dist;
  const double dvx = s.vx()[i] - s.vx()[j], dvy = s.vy()[i] - s.vy()[j];
  g.vn = -(dvx * g.nx + dvy * g.ny);
  g.vs = -dvx * g.ny + dvy * g.nx - (d.radius_m[i] * s.spin()[i] + d.radius_m[j] * s.spin()[j]);
  g.wall_speed = 0;
  return g.xi > 0;
}

template <bool EarlyOut>
[[gnu::always_inline]] inline bool flat_wall_geometry(ConstStateView s, const DiscProperties& d, std::uint32_t i,
                               const FlatWall& w, Geometry& g) {
  const double r = d.radius_m[i];
  g.xi = r - ((s.x()[i] - w.x_m) * w.nx + (s.y()[i] - w.y_m) * w.ny);
  if (EarlyOut && !(g.xi > 0)) return false;
  g.nx = w.nx;
  g.ny = w.ny;
  g.vn = -(s.vx()[i] * g.nx + s.vy()[i] * g.ny);
  g.vs = -s.vx()[i] * g.ny + s.vy()[i] * g.nx - r * s.spin()[i];
  g.wall_speed = 0;
  return g.xi > 0;
}

// Concave drum wall: the wall point at the contact moves with velocity -R Omega t.
template <bool EarlyOut>
[[gnu::always_inline]] inline bool drum_geometry(ConstStateView s, const DiscProperties& d, std::uint32_t i,
                          const DrumWall& w, double t_s, Geometry& g) {
  const double r = d.radius_m[i];
  const double rx = s.x()[i] - w.cx_m, ry = s.y()[i] - w.cy_m;
  const double rho2 = rx * rx + ry * ry;
  const double inner = w.radius_m - r;
  if (EarlyOut && !(rho2 > inner * inner)) return false;
  const double rho = std::sqrt(rho2);
  g.nx = rho > 0 ? -rx / rho : 0.0;
  g.ny = rho > 0 ? -ry / rho : 1.0;
  g.xi = r + rho - w.radius_m;
  g.vn = -(s.vx()[i] * g.nx + s.vy()[i] * g.ny);
  g.wall_speed = w.radius_m * w.omega_at(t_s);
  g.vs = -s.vx()[i] * g.ny + s.vy()[i] * g.nx - r * s.spin()[i] + g.wall_speed;
  return g.xi > 0;
}

template <bool EarlyOut = true>
[[gnu::always_inline]] inline bool geometry(ConstStateView s, const DiscProperties& d, const KernelSetup& k, std::uint32_t i,
                     std::uint32_t j, double t_s, Geometry& g) {
  const std::size_t n = d.size();
  if (j < n) return disc_geometry<EarlyOut>(s, d, i, j, g);
  const std::size_t w = j - n;
  if (w < k.flat_walls.size()) return flat_wall_geometry<EarlyOut>(s, d, i, k.flat_walls[w], g);
  return drum_geometry<EarlyOut>(s, d, i, k.drums[w - k.flat_walls.size()], t_s, g);
}

}  // namespace

ForceKernel::ForceKernel(KernelSetup setup, const std::vector<std::uint32_t>& species_of_disc)
    : setup_(std::move(setup)) {
  for (std::size_t m = 0; m < setup_.materials.size(); ++m)
    validate(setup_.materials[m], "materials[" + std::to_string(m) + "].");
  for (std::size_t s = 0; s < setup_.species.size(); ++s)
    validate(setup_.species[s], setup_.materials.size(), "species[" + std::to_string(s) + "].");
  validate(setup_.contact, "contact.");
  if (!(setup_.thickness_m > 0)) reject("thickness_m", setup_.thickness_m, "must be > 0 [m]");
  table_ = PairTable(setup_.materials, setup_.species, setup_.thickness_m, setup_.contact,
                     setup_.flat_walls, setup_.drums);
  const std::size_t n = species_of_disc.size();
  discs_.species = species_of_disc;
  for (auto* v : {&discs_.radius_m, &discs_.mass_kg, &discs_.inertia_kg_m2, &discs_.inv_mass,
                  &discs_.inv_inertia})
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
  friction_ = setup_.contact.friction_mu > 0;
  for (const Material& m : setup_.materials) damping_ = damping_ || m.dissipation_a_s > 0;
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
  return j < n ? table_.disc(discs_.species[i], discs_.species[j])
               : table_.wall(discs_.species[i], j - n);
}

double ForceKernel::wall_speed(std::size_t w, double t_s) const {
  if (w < setup_.flat_walls.size()) return 0.0;
  const DrumWall& d = setup_.drums[w - setup_.flat_walls.size()];
  return d.radius_m * d.omega_at(t_s);
}

void ForceKernel::evaluate(ConstStateView s, const PairList& pairs, const ContactHistory& h,
                           double t_s, RatesView out) const {
  with_capabilities([&]<bool F, bool D, bool C>() { evaluate_pairs<F, D, C, kPlainMode>(s, pairs, h, t_s, out, nullptr); });
}

template <bool Friction, bool Damping, bool Clamp, bool Commit>
void ForceKernel::pair_range(const PairLoop& in, std::size_t p0, std::size_t p1, double* __restrict fx_out,
                             double* __restrict fy_out, double* __restrict tq_out, FusedPass::Part* part,
                             Crossing cross) const {
  // Everything the loop reads into locals (registers): read through a struct or a lambda's
  // captures, every store into an output array would force the compiler to reload them, and the
  // running sums would make a store-to-load chain through memory on every contact.
  const double* __restrict x = in.x;
  const double* __restrict y = in.y;
  const double* __restrict vx = in.vx;
  const double* __restrict vy = in.vy;
  const double* __restrict w = in.w;
  const double* __restrict radius = in.radius;
  const double* __restrict inv_m = in.inv_m;
  const double* __restrict inv_i = in.inv_i;
  const std::uint32_t* __restrict species = in.species;
  const std::uint32_t* __restrict pi = in.pi;
  const std::uint32_t* __restrict pj = in.pj;
  double* __restrict slip = in.slip;
  double* __restrict zeta_of = in.zeta;
  double* __restrict k_t_of = in.k_t;
  double* __restrict inv_k_t_of = in.inv_k_t;
  std::uint8_t* __restrict touching = in.touching;
  double* __restrict impact_speed = in.impact_speed;
  const double* __restrict slip_before = in.slip_before;
  const PairLaw* __restrict laws = in.laws;
  const std::size_t n = in.n, columns = in.law_columns;
  const double mu = in.mu, v_floor = in.v_floor;
  const double predict_gain = in.zeta_predict_gain, zeta_gain = in.zeta_gain, t_s = in.t_s;
  // disc j's share goes to the output when this call owns j, else to the crossing buffers
  const std::size_t own_lo = cross.lo, own_span = cross.hi - cross.lo;
  double* const cx = cross.fx ? cross.fx : fx_out;
  double* const cy = cross.fx ? cross.fy : fy_out;
  double* const ct = cross.fx ? cross.tq : tq_out;
  // The spring the force sees: the state's, or in the fused pass the integrator's prediction
  // zeta + zeta_predict_gain * slip_before (so that no separate pass over zeta is needed).
  auto spring = [=](std::size_t p) {
    if constexpr (Commit) return zeta_of[p] + predict_gain * slip_before[p];
    return zeta_of[p];
  };
  // the fused pass's running results, written to *part at the end
  // (few live values: the overlap check keeps only the worst fraction, and the contacts are
  // counted after the loop; a failure is located afterwards, off the hot path)
  double damping_power = 0, wall_power = 0, friction = 0, worst = 0;
  for (std::size_t p = p0; p < p1; ++p) {
    const std::uint32_t i = pi[p], j = pj[p];
    Geometry g;
    const PairLaw* L;
    bool touches;
    if (j < n) {  // disc–disc, the hot path, written out on raw arrays (as disc_geometry)
      const double dx = x[i] - x[j], dy = y[i] - y[j], rs = radius[i] + radius[j];
      const double d2 = dx * dx + dy * dy;
      touches = d2 < rs * rs;
      if (touches) {
        const double dist = std::sqrt(d2), inv = dist > 0 ? 1.0 / dist : 0.0;
        g.nx = dist > 0 ? dx * inv : 1.0;
        g.ny = dy * inv;
        g.xi = rs - dist;
        const double dvx = vx[i] - vx[j], dvy = vy[i] - vy[j];
        g.vn = -(dvx * g.nx + dvy * g.ny);
        g.vs = -dvx * g.ny + dvy * g.nx - (radius[i] * w[i] + radius[j] * w[j]);
        g.wall_speed = 0;
        L = laws + species[i] * columns + species[j];
      }
    } else {
      touches = geometry(*in.s, discs_, setup_, i, j, t_s, g);
      L = &table_.wall(species[i], j - n);
    }
    if (!touches) {  // apart: no slip; in the fused pass the history is cleared
      slip[p] = 0.0;
      if constexpr (Commit) {
        // A pair not touching has zeta = k_t = 0 already (the commit keeps it so): writing only
        // on separation leaves the lines of long-apart pairs clean, which saves memory traffic.
        if (touching[p]) {
          zeta_of[p] = 0.0;
          k_t_of[p] = 0.0;
          inv_k_t_of[p] = 0.0;
          touching[p] = 0;
        }
      }
      continue;
    }
    const double sqrt_xi = std::sqrt(g.xi);
    double fn = sqrt_xi * (L->k_n * g.xi + (Damping ? L->eta_n : 0.0) * g.vn);  // contact::normal_force
    if constexpr (Clamp) fn = std::max(fn, 0.0);  // force criterion: no attraction (Schwager & Pöschel 2008)
    double ft = 0.0;
    if constexpr (Friction) {
      // A contact not yet committed gets the k_t its onset will fix (PHYSICS.md §5).
      const double k_t = touching[p] ? k_t_of[p]
                                     : contact::tangential_stiffness(L->kt_factor, std::max(g.vn, v_floor));
      ft = contact::tangential_force(k_t, spring(p), mu, fn);
      slip[p] = g.vs;
    } else {
      slip[p] = 0.0;
    }
    if constexpr (Commit) {
      // The integrator's zeta correction, then the commit rules of commit_pair, on this pair's
      // values while they are in registers (the same rules as commit_pair).
      const double fraction = g.xi * L->inv_r_min;  // xi / min(r_i, r_j): no division in the loop
      worst = std::max(worst, fraction);
      if (!touching[p]) {  // onset: fix k_t from the impact normal speed (PHYSICS.md §5)
        touching[p] = 1;
        impact_speed[p] = std::max(g.vn, v_floor);
        k_t_of[p] = Friction ? contact::tangential_stiffness(L->kt_factor, impact_speed[p]) : 0.0;
        inv_k_t_of[p] = ContactHistory::inverse_stiffness(k_t_of[p]);
      }
      damping_power += (fn - L->k_n * g.xi * sqrt_xi) * g.vn;
      if constexpr (Friction) {
        const double zf = spring(p) + zeta_gain * (g.vs - slip_before[p]);
        const double k = k_t_of[p], bound = mu * std::max(fn, 0.0) * inv_k_t_of[p];  // cap / k_t, 0 if k_t = 0
        const double zc = std::min(std::max(zf, -bound), bound);  // branch-free, as tangential_force
        friction += 0.5 * k * (zf * zf - zc * zc);
        zeta_of[p] = zc;
        if (j >= n) wall_power += k * zc * g.wall_speed;  // -F_t R Omega, F_t = -k_t zeta
      } else {
        zeta_of[p] = 0.0;
      }
    }
    const double fx = fn * g.nx - ft * g.ny, fy = fn * g.ny + ft * g.nx;
    fx_out[i] += fx * inv_m[i];
    fy_out[i] += fy * inv_m[i];
    tq_out[i] -= radius[i] * ft * inv_i[i];
    if (j < n) {
      const bool own = j - own_lo < own_span;  // unsigned: j in [lo, hi)
      double* const tx = own ? fx_out : cx;
      double* const ty = own ? fy_out : cy;
      double* const tt = own ? tq_out : ct;
      tx[j] -= fx * inv_m[j];
      ty[j] -= fy * inv_m[j];
      tt[j] -= radius[j] * ft * inv_i[j];
    }
  }
  if constexpr (Commit) {
    part->sums.damping_power_W += damping_power;
    part->sums.wall_power_W += wall_power;
    part->sums.friction_J += friction;
    part->worst = std::max(part->worst, worst);
    std::size_t contacts = 0;
    for (std::size_t p = p0; p < p1; ++p) contacts += touching[p];
    part->contacts += contacts;
  }
}

ForceKernel::PairLoop ForceKernel::make_loop(const ConstStateView& s, const PairList& pairs, const ContactHistory& h,
                                             double t_s, RatesView out, FusedPass* fused) const {
  const bool commit = fused != nullptr;
  PairLoop loop;
  loop.s = &s;
  loop.x = s.x().data();
  loop.y = s.y().data();
  loop.vx = s.vx().data();
  loop.vy = s.vy().data();
  loop.w = s.spin().data();
  loop.radius = discs_.radius_m.data();
  loop.inv_m = discs_.inv_mass.data();
  loop.inv_i = discs_.inv_inertia.data();
  loop.species = discs_.species.data();
  loop.pi = pairs.i.data();
  loop.pj = pairs.j.data();
  loop.slip = out.slip().data();
  // The history is written only in the fused commit pass (through the same pointers).
  loop.zeta = commit ? fused->zeta : const_cast<double*>(s.zeta().data());
  loop.k_t = commit ? fused->k_t : const_cast<double*>(h.k_t.data());
  loop.inv_k_t = commit ? fused->inv_k_t : nullptr;
  loop.touching = commit ? fused->touching : const_cast<std::uint8_t*>(h.touching.data());
  loop.impact_speed = commit ? fused->impact_speed : nullptr;
  loop.slip_before = commit ? fused->slip_before : nullptr;
  loop.zeta_predict_gain = commit ? fused->zeta_predict_gain : 0.0;
  loop.zeta_gain = commit ? fused->zeta_gain : 0.0;
  loop.laws = table_.laws();
  loop.law_columns = table_.columns();
  loop.n = discs_.size();
  loop.mu = setup_.contact.friction_mu;
  loop.v_floor = setup_.contact.impact_speed_floor_m_s;
  loop.t_s = t_s;
  return loop;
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

template <bool Friction, bool Damping, bool Clamp, int Mode>
void ForceKernel::evaluate_pairs(ConstStateView s, const PairList& pairs, const ContactHistory& h,
                                 double t_s, RatesView out, FusedPass* fused) const {
  constexpr bool Commit = Mode == kCommitMode;
  const std::size_t n = discs_.size(), np = pairs.size();
  double* const ax = out.ax().data();
  double* const ay = out.ay().data();
  double* const alpha = out.alpha().data();
  initialise_rates(out, 0, n);
  const PairLoop loop = make_loop(s, pairs, h, t_s, out, Commit ? fused : nullptr);
  auto pair_range = [&](std::size_t p0, std::size_t p1, double* fx, double* fy, double* tq, FusedPass::Part* part) {
    this->pair_range<Friction, Damping, Clamp, Commit>(loop, p0, p1, fx, fy, tq, part, Crossing{0, n});
  };
  const int threads = np >= kParallelPairs ? omp_get_max_threads() : 1;
  // the vector keeps its capacity between calls: no allocation in the step once sized
  if (Commit) fused->parts->assign(static_cast<std::size_t>(std::max(threads, 1)), FusedPass::Part{});
  FusedPass::Part* parts = Commit ? fused->parts->data() : nullptr;
  if (threads <= 1) return pair_range(0, np, ax, ay, alpha, parts);
  // OpenMP: each thread takes a contiguous share of the pairs; thread 0 adds into the output,
  // the others into their own buffers (padded to 64-byte lines), summed in thread order after
  // a barrier. Results are deterministic for a given thread count (not across counts).
  const std::size_t stride = (n + 7) / 8 * 8;
  if (scratch_.size() < static_cast<std::size_t>(threads - 1) * 3 * stride)
    scratch_.assign(static_cast<std::size_t>(threads - 1) * 3 * stride, 0.0);
#pragma omp parallel num_threads(threads)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto tn = static_cast<std::size_t>(omp_get_num_threads());
    double* own = t == 0 ? nullptr : scratch_.data() + (t - 1) * 3 * stride;
    if (own) std::fill(own, own + 3 * stride, 0.0);
    pair_range(np * t / tn, np * (t + 1) / tn, own ? own : ax, own ? own + stride : ay, own ? own + 2 * stride : alpha,
               parts ? parts + t : nullptr);
#pragma omp barrier
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k + 1 < tn; ++k) {
        const double* b = scratch_.data() + k * 3 * stride;
        ax[i] += b[i];
        ay[i] += b[stride + i];
        alpha[i] += b[2 * stride + i];
      }
  }
}

ForceKernel::FusedPass ForceKernel::fused_pass(MutableStateView s, ContactHistory& h, const double* slip_before,
                                              double zeta_predict_gain, double zeta_gain) const {
  return {s.zeta().data(), h.k_t.data(),  h.inv_k_t.data(), h.impact_speed_m_s.data(), h.touching.data(),
          slip_before,     zeta_predict_gain, zeta_gain,    &fused_parts_};
}

void ForceKernel::prepare_shares(const ThreadPartition& part) const {
  const auto tn = static_cast<std::size_t>(part.threads);
  const std::size_t stride = share_stride();
  fused_parts_.assign(tn, FusedPass::Part{});
  // all zero between steps: each owner re-zeroes the entries it has added
  if (cross_.size() != tn * 3 * stride) cross_.assign(tn * 3 * stride, 0.0);
}

void ForceKernel::evaluate_and_commit_share(int thread, const ThreadPartition& part, MutableStateView s,
                                            const PairList& pairs, ContactHistory& h, double t_s, RatesView out,
                                            const double* slip_before, double zeta_predict_gain,
                                            double zeta_gain) const {
  const auto t = static_cast<std::size_t>(thread);
  const std::size_t lo = part.disc_begin[t], hi = part.disc_begin[t + 1], stride = share_stride();
  FusedPass fused = fused_pass(s, h, slip_before, zeta_predict_gain, zeta_gain);
  const ConstStateView cs = s;
  const PairLoop loop = make_loop(cs, pairs, h, t_s, out, &fused);
  initialise_rates(out, lo, hi);
  double* const ax = out.ax().data();
  double* const ay = out.ay().data();
  double* const alpha = out.alpha().data();
  double* const mine = cross_.data() + t * 3 * stride;
  const Crossing cross{lo, hi, mine, mine + stride, mine + 2 * stride};
  const std::size_t p0 = part.pair_begin[t], p1 = part.pair_begin[t + 1];
  FusedPass::Part* slot = &fused_parts_[t];
  with_capabilities([&]<bool F, bool D, bool C>() { pair_range<F, D, C, true>(loop, p0, p1, ax, ay, alpha, slot, cross); });
#pragma omp barrier
  // The other threads' shares of this thread's discs, in thread order (deterministic sums).
  for (std::size_t u = 0; u < static_cast<std::size_t>(part.threads); ++u) {
    if (u == t) continue;
    const auto& c = part.crossing[u];
    double* const b = cross_.data() + u * 3 * stride;
    for (auto it = std::lower_bound(c.begin(), c.end(), static_cast<std::uint32_t>(lo)); it != c.end() && *it < hi;
         ++it) {
      ax[*it] += b[*it];
      ay[*it] += b[stride + *it];
      alpha[*it] += b[2 * stride + *it];
      b[*it] = b[stride + *it] = b[2 * stride + *it] = 0.0;
    }
  }
}


double ForceKernel::max_overlap_fraction(ConstStateView s, const PairList& pairs, double t_s) const {
  double worst = 0;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    Geometry g;
    if (!geometry(s, discs_, setup_, pairs.i[p], pairs.j[p], t_s, g)) continue;
    worst = std::max(worst, g.xi * law(pairs, p).inv_r_min);  // xi / min(r_i, r_j), as every path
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

// Dissipation and wall work of one commit into the ledger (trapezoid rule between commits).
void ForceKernel::book(EnergyLedger& ledger, const CommitSums& sums, double t_s) const {
  ledger.friction_J += sums.friction_J;
  if (ledger.started) {
    const double dt = t_s - ledger.last_t_s;
    ledger.damping_J += 0.5 * dt * (ledger.damping_power_W + sums.damping_power_W);
    ledger.wall_work_J += 0.5 * dt * (ledger.wall_power_W + sums.wall_power_W);
  }
  ledger.damping_power_W = sums.damping_power_W;
  ledger.wall_power_W = sums.wall_power_W;
  ledger.last_t_s = t_s;
  ledger.started = true;
}

CommitReport ForceKernel::evaluate_and_commit(MutableStateView s, const PairList& pairs, ContactHistory& h,
                                              double t_s, RatesView out, const double* slip_before,
                                              double zeta_predict_gain, double zeta_gain, EnergyLedger& ledger) const {
  FusedPass fused = fused_pass(s, h, slip_before, zeta_predict_gain, zeta_gain);
  const ConstStateView cs = s;
  with_capabilities([&]<bool F, bool D, bool C>() { evaluate_pairs<F, D, C, kCommitMode>(cs, pairs, h, t_s, out, &fused); });
  return finish_shares(s, pairs, t_s, ledger);
}

CommitReport ForceKernel::finish_shares(ConstStateView s, const PairList& pairs, double t_s,
                                        EnergyLedger& ledger) const {
  CommitReport report;
  CommitSums sums;
  for (const FusedPass::Part& part : fused_parts_) {  // thread order: deterministic for a thread count
    report.max_overlap_fraction = std::max(report.max_overlap_fraction, part.worst);
    report.contacts += part.contacts;
    sums.damping_power_W += part.sums.damping_power_W;
    sums.wall_power_W += part.sums.wall_power_W;
    sums.friction_J += part.sums.friction_J;
  }
  if (report.max_overlap_fraction > setup_.contact.max_overlap_fraction) {
    // the first pair beyond the limit, in pair order (the rare path: the run stops here)
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      Geometry g;
      if (!geometry(s, discs_, setup_, pairs.i[p], pairs.j[p], t_s, g)) continue;
      const double fraction = g.xi * law(pairs, p).inv_r_min;
      if (fraction > setup_.contact.max_overlap_fraction) overlap_failure(p, pairs, fraction, t_s);
    }
  }
  book(ledger, sums, t_s);
  return report;
}

[[gnu::always_inline]] inline void ForceKernel::commit_pair(std::size_t p, const PairList& pairs, double fraction, double xi_dot,
                              double force_n, double elastic_n, double t_s, MutableStateView s,
                              ContactHistory& h, CommitReport& report, CommitSums& sums) const {
  const std::size_t n = discs_.size();
  const std::uint32_t j = pairs.j[p];
  report.max_overlap_fraction = std::max(report.max_overlap_fraction, fraction);
  if (fraction > setup_.contact.max_overlap_fraction) overlap_failure(p, pairs, fraction, t_s);
  if (!h.touching[p]) {  // onset: fix k_t from the impact normal speed (PHYSICS.md §5)
    h.touching[p] = 1;
    h.impact_speed_m_s[p] = std::max(xi_dot, setup_.contact.impact_speed_floor_m_s);
    h.k_t[p] = friction_ ? contact::tangential_stiffness(law(pairs, p).kt_factor, h.impact_speed_m_s[p]) : 0.0;
    h.inv_k_t[p] = ContactHistory::inverse_stiffness(h.k_t[p]);
  }
  ++report.contacts;
  // dissipated power = (F_n - k_n xi^1.5) V_n: the dashpot, or the released spring when clamped
  sums.damping_power_W += (force_n - elastic_n) * xi_dot;
  auto zeta = s.zeta();
  if (friction_) {
    const double z = contact::truncate_spring(h.k_t[p], zeta[p], setup_.contact.friction_mu, force_n);
    sums.friction_J += 0.5 * h.k_t[p] * (zeta[p] * zeta[p] - z * z);
    zeta[p] = z;
    if (j >= n) sums.wall_power_W += h.k_t[p] * z * wall_speed(j - n, t_s);  // -F_t R Omega, F_t = -k_t zeta
  } else {
    zeta[p] = 0;
  }
}

CommitReport ForceKernel::commit(MutableStateView s, const PairList& pairs, ContactHistory& h,
                                 double t_s, EnergyLedger& ledger) const {
  check_discs(s, t_s);
  const bool clamp = setup_.contact.end == EndCriterion::force;
  CommitReport report;
  CommitSums sums;
  auto zeta = s.zeta();
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const std::uint32_t i = pairs.i[p], j = pairs.j[p];
    Geometry g;
    if (!geometry(s, discs_, setup_, i, j, t_s, g)) {  // apart: the history is cleared
      h.touching[p] = 0;
      h.k_t[p] = 0;
      h.inv_k_t[p] = 0;
      zeta[p] = 0;
      continue;
    }
    const PairLaw& L = law(pairs, p);
    double fn = contact::normal_force(L.k_n, L.eta_n, g.xi, g.vn);
    if (clamp) fn = std::max(fn, 0.0);
    commit_pair(p, pairs, g.xi * L.inv_r_min, g.vn, fn, L.k_n * g.xi * std::sqrt(g.xi), t_s, s, h, report, sums);
  }
  book(ledger, sums, t_s);
  return report;
}

PairKinematics ForceKernel::kinematics(ConstStateView s, const PairList& pairs, std::size_t p,
                                      double t_s) const {
  PairKinematics k;
  Geometry g;
  if (geometry<false>(s, discs_, setup_, pairs.i[p], pairs.j[p], t_s, g)) {
    const PairLaw& L = law(pairs, p);
    k.force_n = contact::normal_force(L.k_n, L.eta_n, g.xi, g.vn);
    if (setup_.contact.end == EndCriterion::force) k.force_n = std::max(k.force_n, 0.0);
  }
  k.xi_m = g.xi;
  k.xi_dot_m_s = g.vn;
  k.slip_m_s = g.vs;
  k.nx = g.nx;
  k.ny = g.ny;
  return k;
}

MechanicalEnergy ForceKernel::energy(ConstStateView s, const PairList& pairs,
                                     const ContactHistory& h) const {
  MechanicalEnergy e;
  for (std::size_t i = 0; i < discs_.size(); ++i) {
    const double vx = s.vx()[i], vy = s.vy()[i], w = s.spin()[i];
    e.kinetic_J += 0.5 * discs_.mass_kg[i] * (vx * vx + vy * vy) + 0.5 * discs_.inertia_kg_m2[i] * w * w;
    e.gravitational_J -= discs_.mass_kg[i] * (setup_.gravity_x_m_s2 * s.x()[i] + setup_.gravity_y_m_s2 * s.y()[i]);
  }
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    Geometry g;
    if (!geometry(s, discs_, setup_, pairs.i[p], pairs.j[p], 0.0, g)) continue;
    e.normal_elastic_J += contact::normal_elastic_energy(law(pairs, p).k_n, g.xi);
    if (h.touching[p]) e.tangential_elastic_J += 0.5 * h.k_t[p] * s.zeta()[p] * s.zeta()[p];
  }
  return e;
}

}  // namespace drumdem
