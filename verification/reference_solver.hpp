#pragma once
// High-accuracy reference solution of one Kuwabara–Kono binary collision (normal ODE plus the
// Coulomb-capped tangential history spring), independent of the DEM force kernel and integrators.
// Method (docs/verification.md "The 1-D reference"): GSL gsl_odeiv2 rk8pd at tight tolerance on the dimensionless
// system, sqrt(xi) as independent variable near xi = 0, events (max overlap, F_n = 0, stick<->slip) located by
// bisection.
#include <string>

#include "src/model.hpp"  // EndCriterion, TangentialLaw

namespace drumdem::verification {

using drumdem::EndCriterion;   // overlap | force, shared with the kernel
using drumdem::TangentialLaw;  // truncated | untruncated, shared with the kernel

// Dimensional inputs of the relative-motion problem (SI units).
struct ReferenceInputs {
  double m_eff_kg = 0;  // effective mass of the normal problem
  double k_n = 0;       // Hertz stiffness [N/m^1.5]
  double eta_n = 0;     // damping coefficient [N s/m^1.5], eta_n = 1.5 A k_n
  double v_n0_m_s = 0;  // normal impact speed > 0
  EndCriterion end = EndCriterion::overlap;
  // Tangential part (skipped when mu == 0 or v_s0 == 0 and k_t == 0):
  // F_t = -k_t zeta in stick, |F_t| <= mu max(F_n, 0); dv_s/dt = tangential_inverse_mass * F_t,
  // dzeta/dt = v_s.  For a disc on a wall tangential_inverse_mass = 1/m + r^2/I = 3/m.
  double k_t = 0;  // [N/m], fixed for the contact
  double mu = 0;
  double v_s0_m_s = 0;  // slip velocity of the contact point at impact
  double tangential_inverse_mass_per_kg = 0;
  // truncated: zeta is truncated to the cap while sliding (Cundall & Strack 1979); untruncated (the
  // study's literal reading): dzeta/dt = v_s throughout the contact, only the force is capped.
  TangentialLaw law = TangentialLaw::truncated;
  double rel_tol = 1e-13;  // rk8pd eps_rel = eps_abs on the dimensionless system
};

struct ReferenceResult {
  double t_c_s = 0;                  // contact duration (end criterion as requested)
  double xi_max_m = 0;               // maximum overlap
  double t_xi_max_s = 0;             // time of maximum overlap
  double e_n = 0;                    // -V_n(end)/v_n0
  double xi_end_m = 0;               // overlap at the end (0 for the overlap criterion)
  double v_s_final_m_s = 0;          // slip velocity after the contact
  double tangential_impulse_Ns = 0;  // integral of F_t over the contact
  double elastic_duration_s = 0;     // analytic Hertz t_c for the same m_eff, k_n, v (docs/verification.md)
};

// Throws std::invalid_argument naming the field for non-positive masses, stiffness or speed.
ReferenceResult solve_reference_collision(const ReferenceInputs& in);

// Dimensionless damping b = (eta_n/k_n) (k_n/m_eff)^(2/5) v^(1/5)  (docs/verification.md "Closed forms").
double dimensionless_damping(double m_eff_kg, double k_n, double eta_n, double v_n0_m_s);

// Small-dissipation series for e_n (docs/verification.md "Closed forms"), truncated after the b^4 term.
double restitution_series(double b, EndCriterion end);

// Dissipative constant A [s] such that the reference e_n equals target_e at impact speed v
// (GSL root bracketing, Brent). Throws std::invalid_argument if target_e is not in (0, 1].
double solve_dissipation_for_restitution(double m_eff_kg, double k_n, double v_n0_m_s, double target_e,
                                         EndCriterion end);

}  // namespace drumdem::verification
