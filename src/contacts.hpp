#pragma once
// The candidate pairs of a scene, the per-pair history that is not integrated (zeta is in the
// State; k_t and the contact flag are here) and the energy a commit books.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace drumdem {

// Pair p couples disc i[p] with partner j[p]; j >= number of discs means wall (j - discs).
struct PairList {
  std::vector<std::uint32_t> i, j;
  std::size_t size() const { return i.size(); }
  void add(std::uint32_t a, std::uint32_t b) {
    i.push_back(a);
    j.push_back(b);
  }
  void clear() {
    i.clear();
    j.clear();
  }
};

struct ContactHistory {
  std::vector<double> k_t;               // tangential stiffness fixed at onset [N/m]; 0 while apart
  std::vector<double> inv_k_t;           // 1 / k_t (0 with k_t): derived, so that the commit needs no division
  std::vector<double> impact_speed_m_s;  // normal speed at onset (floored), for reports
  std::vector<std::uint8_t> touching;    // 1 while the pair is a committed contact
  void resize(std::size_t pairs) {
    k_t.assign(pairs, 0.0);
    inv_k_t.assign(pairs, 0.0);
    impact_speed_m_s.assign(pairs, 0.0);
    touching.assign(pairs, 0);
  }
  std::size_t size() const { return k_t.size(); }
  // inv_k_t from k_t (after k_t was set from elsewhere, e.g. a checkpoint).
  void derive() {
    inv_k_t.resize(k_t.size());
    for (std::size_t p = 0; p < k_t.size(); ++p) inv_k_t[p] = inverse_stiffness(k_t[p]);
  }
  static double inverse_stiffness(double k) { return k > 0 ? 1.0 / k : 0.0; }
};

// What one commit adds up over its pairs (or over a thread's share of them).
struct CommitSums {
  double damping_power_W = 0;  // (F_n - k_n xi^1.5) V_n over the contacts
  double wall_power_W = 0;     // power of the moving walls on the discs
  // the power -F_t v_s the tangential forces of the committed springs take from the motion, and the
  // energy F_t^2 / (2 k_t) those springs store (pair::commit_contact)
  double tangential_power_W = 0, tangential_elastic_J = 0;
  double worst_fraction = 0;  // largest xi / min(r_i, r_j)
  std::size_t contacts = 0;   // touching pairs after the commit
  void add(const CommitSums& o) {
    damping_power_W += o.damping_power_W;
    wall_power_W += o.wall_power_W;
    tangential_power_W += o.tangential_power_W;
    tangential_elastic_J += o.tangential_elastic_J;
    worst_fraction = worst_fraction > o.worst_fraction ? worst_fraction : o.worst_fraction;
    contacts += o.contacts;
  }
};

// Energy that leaves or enters through dissipation and moving walls, accumulated at commits.
struct EnergyLedger {
  double damping_J = 0;    // dissipated in the normal dashpot (and the lost spring energy of a force-criterion release)
  double friction_J = 0;   // dissipated by the tangential forces (Coulomb sliding)
  double wall_work_J = 0;  // work done on the discs by moving walls
  // at the last commit, for the trapezoid rule: the powers, and the tangential springs' stored energy
  double damping_power_W = 0, wall_power_W = 0, last_t_s = 0;
  double tangential_power_W = 0, tangential_elastic_J = 0;
  bool started = false;
  // Books a commit at t_s: the powers by the trapezoid rule since the last commit, and as friction
  // the work the tangential forces took from the motion (trapezoid rule) less the growth of their
  // springs' stored energy (docs/model.md "Energy and momentum budgets"). Both are second order in
  // the step for a second-order integrator; the energy a Cundall–Strack truncation removes, booked as
  // it happens, over-books by 1/2 k_t (v_s dt)^2 per sliding step (first order).
  void book(const CommitSums& sums, double t_s) {
    if (started) {
      const double dt = t_s - last_t_s;
      damping_J += 0.5 * dt * (damping_power_W + sums.damping_power_W);
      wall_work_J += 0.5 * dt * (wall_power_W + sums.wall_power_W);
      friction_J += 0.5 * dt * (tangential_power_W + sums.tangential_power_W) -
                    (sums.tangential_elastic_J - tangential_elastic_J);
    }
    damping_power_W = sums.damping_power_W;
    wall_power_W = sums.wall_power_W;
    tangential_power_W = sums.tangential_power_W;
    tangential_elastic_J = sums.tangential_elastic_J;
    last_t_s = t_s;
    started = true;
  }
};

}  // namespace drumdem
