#pragma once
// High-accuracy 2-D reference solution of one binary collision: disc i against a disc, a flat wall
// or the concave (possibly turning) drum wall, with the line of centres free to turn, both spins,
// and the Coulomb-capped tangential history spring with its stick/slip events (docs/model.md
// "Tangential force"). Independent of the force kernel and the integrators: the relative motion is
// solved in polar form with GSL rk8pd at tight tolerance (docs/verification.md "The 2-D reference").
// The 1-D solver of reference_solver.hpp is its fixed-normal special case.
#include <string>

#include "src/model.hpp"                    // EndCriterion, LeverArm
#include "verification/collision_case.hpp"  // Partner, TangentialLaw

namespace drumdem::verification {

// Dimensional inputs (SI). The state is that at first touch: partner j at the origin at rest (a
// disc may spin), disc i touching it with n = +y from the partner to disc i; for the concave wall
// disc i's centre lies at (0, -(R - r_i)) from the drum centre.
struct Reference2dInputs {
  Partner partner = Partner::disc;
  double mass_i_kg = 0, inertia_i_kg_m2 = 0, radius_i_m = 0;
  double mass_j_kg = 0, inertia_j_kg_m2 = 0, radius_j_m = 0;  // disc partner only
  double drum_radius_m = 0;                                   // concave wall
  double drum_omega_rad_s = 0;                                // concave wall, counter-clockwise positive (constant)
  double k_n = 0;                                             // Hertz stiffness [N/m^1.5]
  double eta_n = 0;                                           // damping coefficient [N s/m^1.5]
  EndCriterion end = EndCriterion::overlap;
  double mu = 0;
  double k_t = 0;  // [N/m], fixed for the contact (from the impact normal speed)
  TangentialLaw law = TangentialLaw::truncated;
  // The lever arm of the tangential force of a disc partner (src/model.hpp): the radii, or the
  // distances to the contact point r_k - xi r_k/(r_i + r_j); a wall keeps r_i.
  LeverArm lever_arm = LeverArm::radius;
  double v_i_x_m_s = 0, v_i_y_m_s = 0;  // velocity of disc i at touch; v_i_y < 0 (approaching)
  double omega_i_rad_s = 0, omega_j_rad_s = 0;
  // Drop the turning of the normal (no centripetal or Coriolis terms): the 1-D problem, for
  // comparisons with reference_solver.hpp and to show what the turning does.
  bool fixed_normal = false;
  double rel_tol = 1e-13;  // rk8pd eps_rel = eps_abs on the dimensionless system
};

struct Reference2dResult {
  double t_c_s = 0, xi_max_m = 0, t_xi_max_s = 0, xi_end_m = 0;
  double e_n = 0;                          // -V_n(end) / V_n(start), along the line of centres at each moment
  double e_t = 0;                          // -v_s(end) / v_s(start) (0 when v_s(start) = 0)
  double v_s0_m_s = 0, v_s_final_m_s = 0;  // slip of the contact points along t = z x n (kernel sign)
  double v_i_final_x_m_s = 0, v_i_final_y_m_s = 0, omega_i_final_rad_s = 0;
  double v_j_final_x_m_s = 0, v_j_final_y_m_s = 0, omega_j_final_rad_s = 0;  // disc partner
  double turn_rad = 0;  // rotation of n over the contact (counter-clockwise positive)
  // Energy budget over the contact (relative motion and spins; the centre of mass is constant):
  double initial_kinetic_J = 0;         // relative translation + both spins, at touch
  double damping_J = 0;                 // normal dashpot (or the released spring under the force criterion)
  double friction_J = 0;                // tangential slip (truncated spring or capped force)
  double wall_work_J = 0;               // done by the turning drum wall on the disc
  double energy_residual_relative = 0;  // (E_end + dissipated - wall work - E_0) / initial_kinetic
  int stick_slip_events = 0;            // tangential mode changes
};

// Throws std::invalid_argument naming the field for a bad input.
Reference2dResult solve_reference_collision_2d(const Reference2dInputs& in);

}  // namespace drumdem::verification
