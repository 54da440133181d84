#pragma once
// The contact law of one pair, written once, as small inline functions over the pair's constants
// (PairLaw) and state, in the order of the physics: geometry -> normal force -> tangential spring
// and Coulomb cap -> commit rules -> forces and torques. Every pass over the pairs calls these
// (src/pair_loop.hpp): the kernel's evaluate() and commit(), and velocity Verlet's fused step.
// Nothing here knows a step size. The formulas themselves are in src/contact_law.hpp.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "src/contact_law.hpp"
#include "src/contacts.hpp"
#include "src/model.hpp"
#include "src/pair_table.hpp"

namespace drumdem::pair {

// The per-disc arrays a pass reads: the state's positions, velocities and spins, and the radii.
struct DiscArrays {
  const double *x, *y, *vx, *vy, *spin, *radius;
};

// The walls of a scene, numbered as in KernelSetup: flat walls first, then drums.
struct Walls {
  const FlatWall* flat;
  std::size_t flat_count;
  const DrumWall* drums;
};

// Where two bodies touch and how they move there (docs/model.md "Normal force", "Tangential
// force"): n points from the partner to disc i, the tangent is t = z x n = (-n_y, n_x), vn = d(xi)/dt
// (> 0 approaching), vs the slip of the contact points along t.
struct Geometry {
  double xi_m, nx, ny, vn_m_s, vs_m_s;
  // Lever arms of the tangential force on disc i and on the partner disc (docs/model.md "Tangential
  // force"): the undeformed radii, or with LeverArm::contact_point the distances of the centres from
  // the contact point; they enter the slip and the torques and nowhere else.
  double arm_i_m, arm_j_m;
  double wall_speed_m_s;  // R Omega of a moving drum wall at the contact (0 otherwise)
};

// Each geometry function returns whether the pair touches. With EarlyOut (the passes) it stops as
// soon as the pair is known to be apart; without, it fills g for a gap too (xi < 0).

// Disc–disc. ContactArm: the lever arms to the contact point, r_i dist/(r_i + r_j) = r_i - xi r_i/(r_i + r_j)
// and likewise for j, so that they sum to dist and the pair's torques cancel the couple of its
// tangential forces about any point (docs/model.md "Tangential force").
template <bool EarlyOut, bool ContactArm = false>
[[gnu::always_inline]] inline bool disc_disc(const DiscArrays& d, std::uint32_t i, std::uint32_t j, Geometry& g) {
  const double dx = d.x[i] - d.x[j], dy = d.y[i] - d.y[j];
  const double rs = d.radius[i] + d.radius[j];
  const double d2 = dx * dx + dy * dy;
  if (EarlyOut && !(d2 < rs * rs)) return false;
  const double dist = std::sqrt(d2);
  const double inv = dist > 0 ? 1.0 / dist : 0.0;
  g.nx = dist > 0 ? dx * inv : 1.0;  // coincident centres: any normal will do
  g.ny = dy * inv;
  g.xi_m = rs - dist;
  if constexpr (ContactArm) {
    const double scale = dist / rs;
    g.arm_i_m = d.radius[i] * scale;
    g.arm_j_m = d.radius[j] * scale;
  } else {
    g.arm_i_m = d.radius[i];
    g.arm_j_m = d.radius[j];
  }
  const double dvx = d.vx[i] - d.vx[j], dvy = d.vy[i] - d.vy[j];
  g.vn_m_s = -(dvx * g.nx + dvy * g.ny);
  g.vs_m_s = -dvx * g.ny + dvy * g.nx - (g.arm_i_m * d.spin[i] + g.arm_j_m * d.spin[j]);
  g.wall_speed_m_s = 0;
  return EarlyOut || g.xi_m > 0;  // past the early out the centres are closer than r_i + r_j
}

template <bool EarlyOut>
[[gnu::always_inline]] inline bool disc_flat_wall(const DiscArrays& d, std::uint32_t i, const FlatWall& flat,
                                                  Geometry& g) {
  const double r = d.radius[i];
  g.xi_m = r - ((d.x[i] - flat.x_m) * flat.nx + (d.y[i] - flat.y_m) * flat.ny);
  if (EarlyOut && !(g.xi_m > 0)) return false;
  g.nx = flat.nx;
  g.ny = flat.ny;
  g.arm_i_m = r;
  g.arm_j_m = 0;
  g.vn_m_s = -(d.vx[i] * g.nx + d.vy[i] * g.ny);
  g.vs_m_s = -d.vx[i] * g.ny + d.vy[i] * g.nx - g.arm_i_m * d.spin[i];
  g.wall_speed_m_s = 0;
  return g.xi_m > 0;
}

// The concave drum wall: the wall point at the contact moves with velocity -R Omega t.
template <bool EarlyOut>
[[gnu::always_inline]] inline bool disc_drum(const DiscArrays& d, std::uint32_t i, const DrumWall& drum, double t_s,
                                             Geometry& g) {
  const double r = d.radius[i];
  const double rx = d.x[i] - drum.cx_m, ry = d.y[i] - drum.cy_m;
  const double rho2 = rx * rx + ry * ry;
  const double inner = drum.radius_m - r;
  if (EarlyOut && !(rho2 > inner * inner)) return false;
  const double rho = std::sqrt(rho2);
  g.nx = rho > 0 ? -rx / rho : 0.0;
  g.ny = rho > 0 ? -ry / rho : 1.0;
  g.xi_m = r + rho - drum.radius_m;
  g.arm_i_m = r;
  g.arm_j_m = 0;
  g.vn_m_s = -(d.vx[i] * g.nx + d.vy[i] * g.ny);
  g.wall_speed_m_s = drum.radius_m * drum.omega_at(t_s);
  g.vs_m_s = -d.vx[i] * g.ny + d.vy[i] * g.nx - g.arm_i_m * d.spin[i] + g.wall_speed_m_s;
  return g.xi_m > 0;
}

template <bool EarlyOut>
[[gnu::always_inline]] inline bool disc_wall(const DiscArrays& d, const Walls& walls, std::uint32_t i, std::size_t wall,
                                             double t_s, Geometry& g) {
  if (wall < walls.flat_count) return disc_flat_wall<EarlyOut>(d, i, walls.flat[wall], g);
  return disc_drum<EarlyOut>(d, i, walls.drums[wall - walls.flat_count], t_s, g);
}

// The normal force of a touching pair and the sqrt(xi) it took, kept for the elastic part.
struct NormalForce {
  double f_n_N;    // repulsive positive
  double sqrt_xi;  // [m^0.5]
};

// Kuwabara–Kono F_n (contact::normal_force); Damping = false drops the dashpot, Clamp = true is
// the force end criterion F_n >= 0 (Schwager & Pöschel 2008).
template <bool Damping, bool Clamp>
[[gnu::always_inline]] inline NormalForce normal_force(const PairLaw& law, const Geometry& g) {
  const double sqrt_xi = std::sqrt(g.xi_m);
  double f_n = contact::normal_force(law.k_n, Damping ? law.eta_n : 0.0, g.xi_m, sqrt_xi, g.vn_m_s);
  if constexpr (Clamp) f_n = std::max(f_n, 0.0);
  return {f_n, sqrt_xi};
}

// The normal speed that fixes k_t at a contact's onset, floored (docs/model.md "Tangential force").
[[gnu::always_inline]] inline double impact_speed(double vn_m_s, double v_floor_m_s) {
  return std::max(vn_m_s, v_floor_m_s);
}
// k_t of a contact: fixed at its onset; a contact not yet committed gets the k_t its onset will fix.
[[gnu::always_inline]] inline double contact_stiffness(bool committed, double k_t, const PairLaw& law, double vn_m_s,
                                                       double v_floor_m_s) {
  return committed ? k_t : contact::tangential_stiffness(law.kt_factor, impact_speed(vn_m_s, v_floor_m_s));
}

// Mutable views of the per-pair history: the spring zeta (of the state) and the ContactHistory.
struct HistoryArrays {
  double* zeta;
  double* k_t;
  double* inv_k_t;
  double* impact_speed_m_s;
  std::uint8_t* touching;
};

// The spring of a contact at its first accepted state, the end of a step of dt_s during which it
// began: the slip integrated over the part of the step in contact only, zeta = v_s tau. The time in
// contact is tau = xi / V_n (the overlap grows from 0 at the onset like V_n0 (t - t_0) + O((t - t_0)^{5/2}),
// the Kuwabara–Kono acceleration being O(xi^{1/2}) there), at most dt_s (V_n <= 0: a grazing onset).
// The error of tau is O(dt^{5/2}) and that of zeta O(dt^2): a contact starts with a second-order spring,
// where the trapezoid rule over the whole step, v_s dt/2, is off by v_s dt (1/2 - tau/dt), first order
// (docs/model.md "Time integration"; measured in tests/test_collisions_2d.cpp).
[[gnu::always_inline]] inline double onset_spring(const Geometry& g, double dt_s) {
  const double tau_s = g.xi_m < g.vn_m_s * dt_s ? g.xi_m / g.vn_m_s : dt_s;
  return g.vs_m_s * tau_s;
}

// The commit rules of a touching pair at an accepted state, whose spring the integrator has
// brought to zeta_m (docs/model.md "Tangential force", "Energy and momentum budgets"):
//  - at the onset the contact's k_t is fixed from the impact normal speed;
//  - the dissipated power (F_n - k_n xi^1.5) V_n is summed: the dashpot, or the spring released by
//    the force criterion's clamp;
//  - truncated law: the spring is truncated to the Coulomb cap (Cundall & Strack 1979);
//  - both laws: the power the tangential force of the committed spring takes from the motion,
//    -F_t v_s, and the energy that spring stores, F_t^2 / (2 k_t), are summed (the ledger books the
//    work less the growth of the stored energy as friction: second order, where booking the energy a
//    truncation removes is first order), and the moving wall's power -F_t R Omega. Truncated, the
//    committed force is -k_t zeta after the truncation; untruncated (the study's literal reading)
//    the spring is kept as it is and the force capped.
template <bool Friction, bool Damping, bool Untruncated>
[[gnu::always_inline]] inline void commit_contact(const PairLaw& law, const Geometry& g, const NormalForce& f,
                                                  bool wall, double zeta_m, double v_floor_m_s, const HistoryArrays& h,
                                                  std::size_t p, CommitSums& sums) {
  sums.worst_fraction = std::max(sums.worst_fraction, g.xi_m * law.inv_r_min);  // xi / min(r_i, r_j)
  if (!h.touching[p]) {
    h.touching[p] = 1;
    h.impact_speed_m_s[p] = impact_speed(g.vn_m_s, v_floor_m_s);
    h.k_t[p] = Friction ? contact::tangential_stiffness(law.kt_factor, h.impact_speed_m_s[p]) : 0.0;
    h.inv_k_t[p] = ContactHistory::inverse_stiffness(h.k_t[p]);
  }
  if constexpr (Damping)  // without a dashpot F_n is its elastic part (the clamp never acts): nothing dissipated
    sums.damping_power_W += (f.f_n_N - contact::normal_elastic_force(law.k_n, g.xi_m, f.sqrt_xi)) * g.vn_m_s;
  if constexpr (Friction && !Untruncated) {
    const double truncated = contact::truncate_spring(h.inv_k_t[p], zeta_m, law.mu, f.f_n_N);
    const double minus_f_t = h.k_t[p] * truncated;  // F_t = -k_t zeta, within the cap
    sums.tangential_power_W += minus_f_t * g.vs_m_s;
    sums.tangential_elastic_J += 0.5 * minus_f_t * truncated;
    h.zeta[p] = truncated;
    if (wall) sums.wall_power_W += minus_f_t * g.wall_speed_m_s;
  } else if constexpr (Friction) {
    const double f_t = contact::tangential_force(h.k_t[p], zeta_m, law.mu, f.f_n_N);
    sums.tangential_power_W -= f_t * g.vs_m_s;
    sums.tangential_elastic_J += 0.5 * f_t * f_t * h.inv_k_t[p];
    h.zeta[p] = zeta_m;
    if (wall) sums.wall_power_W -= f_t * g.wall_speed_m_s;
  } else {
    h.zeta[p] = 0.0;
  }
}

// A pair found apart at a commit: its history is cleared.
[[gnu::always_inline]] inline void clear_history(const HistoryArrays& h, std::size_t p) {
  h.zeta[p] = 0.0;
  h.k_t[p] = 0.0;
  h.inv_k_t[p] = 0.0;
  h.touching[p] = 0;
}

// The contact force on disc i (on the partner: minus it) and the torque -arm F_t on each disc.
struct PairForce {
  double fx_N, fy_N, torque_i_N_m, torque_j_N_m;
};
[[gnu::always_inline]] inline PairForce pair_force(const Geometry& g, double f_n, double f_t) {
  return {f_n * g.nx - f_t * g.ny, f_n * g.ny + f_t * g.nx, -(g.arm_i_m * f_t), -(g.arm_j_m * f_t)};
}

}  // namespace drumdem::pair
