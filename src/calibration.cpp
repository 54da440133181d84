// The restitution-to-damping calibration (calibration.hpp), by a Taylor-series method.
//
// In dimensionless time tau the Kuwabara–Kono normal problem x'' = -x^{1/2}(x + b x') is not
// smooth at x = 0 (the force grows like tau^{1/2} at contact start). With u = x^{1/2} and the
// Sundman-type rescaling d tau = u ds it becomes polynomial, hence analytic through the start and
// the end of the contact:
//     du/ds = p/2,    dp/ds = -u^2 (u^2 + b p),    dtau/ds = u,     u(0) = 0, p(0) = 1, tau(0) = 0,
// where p = x' = dx/dtau. The overlap criterion ends the contact at u = 0 (u crosses 0 with
// du/ds = p/2 < 0), the force criterion at u^2 + b p = 0 (F_n = 0, Schwager & Pöschel 2008).
// Each step expands (u, p, tau) in a Taylor series of order kOrder about the step's start (the
// coefficients follow from the ODE by the recurrences below), chooses the step from the last two
// coefficients (Jorba & Zou 2005, Exp. Math. 14, 99: h = min_j (eps/|c_j|)^{1/j}), and locates
// the events on the step's polynomial by sampling and bisection.
#include "src/calibration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace drumdem::calibration {
namespace {

constexpr int kOrder = 30;             // Taylor order of a step
constexpr double kTruncation = 1e-18;  // target size of the first omitted term (u, p are O(1))
constexpr double kLongestStep = 1.0;   // in s; keeps Horner's sums well conditioned
constexpr int kMaxSteps = 200000;      // a contact that has not ended by then never will
constexpr int kSamples = 16;           // points per step at which the end event is looked for

struct Point {
  double u = 0, p = 0, tau = 0;
};

// The Taylor polynomials of (u, p, tau) about one point of the trajectory.
class TaylorStep {
 public:
  TaylorStep(const Point& start, double b) {
    u_[0] = start.u;
    p_[0] = start.p;
    tau_[0] = start.tau;
    std::array<double, kOrder + 1> w{};   // u^2
    std::array<double, kOrder + 1> w2{};  // u^4
    std::array<double, kOrder + 1> wp{};  // u^2 p
    for (int k = 0; k < kOrder; ++k) {
      // Cauchy products: coefficient k of u^2, u^4 and u^2 p, from coefficients 0..k
      double s = 0;
      for (int i = 0; i <= k; ++i) s += u_[i] * u_[k - i];
      w[k] = s;
      double s2 = 0, sp = 0;
      for (int i = 0; i <= k; ++i) {
        s2 += w[i] * w[k - i];
        sp += w[i] * p_[k - i];
      }
      w2[k] = s2;
      wp[k] = sp;
      // (k+1) c_{k+1} = [rate]_k
      u_[k + 1] = p_[k] / (2.0 * (k + 1));
      p_[k + 1] = -(w2[k] + b * wp[k]) / (k + 1);
      tau_[k + 1] = u_[k] / (k + 1);
    }
  }

  double step() const {
    double h = kLongestStep;
    for (int j = kOrder - 1; j <= kOrder; ++j) {
      const double size = std::max({std::abs(u_[j]), std::abs(p_[j]), std::abs(tau_[j])});
      if (size > 0) h = std::min(h, std::pow(kTruncation / size, 1.0 / j));
    }
    return h;
  }

  Point at(double sigma) const { return {horner(u_, sigma), horner(p_, sigma), horner(tau_, sigma)}; }

 private:
  static double horner(const std::array<double, kOrder + 1>& c, double sigma) {
    double v = c[kOrder];
    for (int k = kOrder - 1; k >= 0; --k) v = v * sigma + c[k];
    return v;
  }
  std::array<double, kOrder + 1> u_{}, p_{}, tau_{};
};

// The sigma in [lo, hi] where g turns from > 0 to <= 0 (g(lo) > 0 >= g(hi)), to the last bit.
template <class G>
double crossing(const G& g, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (g(mid) > 0 ? lo : hi) = mid;
  }
  return hi;
}

[[noreturn]] void invalid(const char* what, double value, const char* allowed) {
  std::ostringstream os;
  os.precision(17);
  os << "calibration: " << what << " = " << value << ": " << allowed;
  throw std::invalid_argument(os.str());
}

}  // namespace

NormalCollision normal_collision(double b, EndCriterion end) {
  if (!(b >= 0) || !std::isfinite(b)) invalid("b", b, "must be a finite number >= 0");
  // Without damping the force vanishes only with the overlap: both criteria end at x = 0.
  const bool force_end = end == EndCriterion::force && b > 0;
  auto ended = [&](const Point& q) { return force_end ? q.u * q.u + b * q.p : q.u; };  // > 0 while in contact

  NormalCollision out;
  Point at{0.0, 1.0, 0.0};
  bool compressing = true;
  for (int n = 0; n < kMaxSteps; ++n) {
    const TaylorStep poly(at, b);
    double h = poly.step();
    // The force criterion's end lies at u ~ (b |p|)^{1/2}, a narrow window for small b: on the way
    // out u may fall by at most half of itself per step, so no step jumps over the window.
    if (force_end && !compressing) h = std::min(h, at.u / std::abs(at.p));
    const Point next = poly.at(h);
    double lo = 0;                     // events of this step lie after lo
    if (compressing && next.p <= 0) {  // maximum compression: x' = 0
      lo = crossing([&](double s) { return poly.at(s).p; }, 0.0, h);
      out.max_overlap = std::pow(poly.at(lo).u, 2);
      compressing = false;
    }
    // The end is the first sign change of ended(), looked for at kSamples points of the step.
    for (int i = 1; !compressing && i <= kSamples; ++i) {
      const double hi = lo + (h - lo) * i / kSamples;
      if (ended(poly.at(hi)) > 0) {
        lo = hi;
        continue;
      }
      const Point e = poly.at(crossing([&](double s) { return ended(poly.at(s)); }, lo, hi));
      out.restitution = -e.p;
      out.duration = e.tau;
      out.end_overlap = force_end ? e.u * e.u : 0.0;
      return out;
    }
    at = next;
  }
  std::ostringstream os;
  os.precision(17);
  os << "calibration: the contact with b = " << b << " has not ended after " << kMaxSteps << " Taylor steps";
  throw std::runtime_error(os.str());
}

double damping_for_restitution(double e, EndCriterion end) {
  if (!(e > 0 && e <= 1)) invalid("restitution", e, "must lie in (0, 1]");
  if (e == 1) return 0;
  auto restitution = [&](double b) { return normal_collision(b, end).restitution; };
  // e(b) falls monotonically from e(0) = 1; bracket from the first-order series e ~ 1 - C1 b,
  // C1 = (4/5)^{2/5} B(3/5, 3/2) = 1.1534488581 (Ramírez et al. 1999, "gamma_1").
  constexpr double kC1 = 1.1534488581;
  double hi = std::min(kMaxDamping, 1.5 * (1 - e) / kC1);
  while (restitution(hi) > e) {
    if (hi >= kMaxDamping)
      invalid("restitution", e, "is not reachable with dimensionless damping b <= 20 (calibration::kMaxDamping)");
    hi = std::min(kMaxDamping, 2 * hi);
  }
  // Illinois regula falsi (Dowell & Jarratt 1971, BIT 11, 168) on [lo, hi], e(lo) > e > e(hi).
  double lo = 0, f_lo = 1 - e, f_hi = restitution(hi) - e;
  int kept = 0;  // which end stayed in the last iteration: -1 lo, +1 hi
  for (int i = 0; i < 200; ++i) {
    double b = (f_lo * hi - f_hi * lo) / (f_lo - f_hi);
    if (!(b > lo && b < hi)) b = 0.5 * (lo + hi);
    const double f = restitution(b) - e;
    if (std::abs(f) <= 2e-16 || hi - lo <= 4e-16 * b) return b;
    if (f < 0) {
      hi = b, f_hi = f;
      if (kept == -1) f_lo *= 0.5;
      kept = -1;
    } else {
      lo = b, f_lo = f;
      if (kept == +1) f_hi *= 0.5;
      kept = +1;
    }
  }
  return 0.5 * (lo + hi);
}

double dissipation_for_restitution_s(double m_eff_kg, double k_n, double v_m_s, double e, EndCriterion end) {
  if (!(m_eff_kg > 0) || !std::isfinite(m_eff_kg)) invalid("m_eff_kg", m_eff_kg, "must be a finite number > 0");
  if (!(k_n > 0) || !std::isfinite(k_n)) invalid("k_n", k_n, "must be a finite number > 0");
  if (!(v_m_s > 0) || !std::isfinite(v_m_s)) invalid("v_m_s", v_m_s, "must be a finite number > 0");
  // b = (3/2) A / T, T = (m_eff/k_n)^{2/5} v^{-1/5}  (docs/model.md "Normal force"; eta_n = 3/2 A k_n)
  const double a_per_b = 1.0 / (1.5 * std::pow(k_n / m_eff_kg, 0.4) * std::pow(v_m_s, 0.2));
  return damping_for_restitution(e, end) * a_per_b;
}

}  // namespace drumdem::calibration
