#pragma once
// The model's restitution-to-damping calibration: the Kuwabara–Kono dissipative constant A [s]
// that makes two bodies meeting head-on at speed v rebound with a given normal restitution e
// (docs/model.md "Normal force", "Two end-of-contact criteria").
//
// The normal problem in dimensionless form (Ramírez, Pöschel, Brilliantov & Schwager 1999,
// PRE 60 4465): x'' = -x^{3/2} - b x^{1/2} x', x(0) = 0, x'(0) = 1, with the overlap in units of
// L = (m_eff v^2/k_n)^{2/5}, time in units of T = L/v and b = (3/2) A / T. The contact ends when
// x returns to 0 (overlap criterion) or when the force x^{1/2}(x + b x') returns to 0 (force
// criterion, Schwager & Pöschel 2008, PRE 78 051304); e = -x'(end).
//
// Solved here by a Taylor-series method in a regularising variable (see calibration.cpp), without
// any library; verification/reference_solver.cpp solves the same problem independently (GSL
// rk8pd in three phases) and a test holds the two together.
#include "src/model.hpp"  // EndCriterion

namespace drumdem::calibration {

// One dimensionless head-on collision.
struct NormalCollision {
  double restitution = 0;  // -x'(end)
  double duration = 0;     // contact duration in units of T (elastic: 3.2180654597, docs/model.md)
  double max_overlap = 0;  // in units of L (elastic: (5/4)^{2/5})
  double end_overlap = 0;  // x at the end: 0 for the overlap criterion, > 0 for the force criterion
};

// Throws std::invalid_argument for b < 0 or non-finite; std::runtime_error if the contact does not
// end (b beyond any restitution the calibration offers).
NormalCollision normal_collision(double b, EndCriterion end);

// The largest b damping_for_restitution searches; restitutions below e(kMaxDamping) are refused.
inline constexpr double kMaxDamping = 20.0;

// The b in [0, kMaxDamping] with normal_collision(b, end).restitution == e, by regula falsi to the
// last bit. Throws std::invalid_argument if e is not in (0, 1] or needs b > kMaxDamping.
double damping_for_restitution(double e, EndCriterion end);

// A [s] = b T / (3/2) with T = (m_eff/k_n)^{2/5} v^{-1/5}: the dissipative constant for which a
// head-on collision at v_m_s of effective mass m_eff_kg and stiffness k_n [N/m^1.5] rebounds with
// restitution e. Throws std::invalid_argument naming the argument for non-positive inputs.
double dissipation_for_restitution_s(double m_eff_kg, double k_n, double v_m_s, double e, EndCriterion end);

}  // namespace drumdem::calibration
