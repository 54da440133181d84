#include "integrators/velocity_verlet.hpp"

#include "integrators/factories.hpp"

namespace drumdem {

std::unique_ptr<Integrator> make_velocity_verlet() { return std::make_unique<VelocityVerlet>(); }

IntegratorInfo VelocityVerlet::info() const {
  return {"verlet", 2, false,
          "velocity Verlet, translation and spin; dashpot at the predicted velocity, spring trapezoidal"};
}

void VelocityVerlet::prime(System& sys) {
  const Layout l = sys.state().layout();
  rates_[0].resize(l);
  rates_[1].resize(l);
  current_ = 0;
  sys.evaluate(sys.state().view(), sys.time(), rates_[0].view());
  ++stats_.force_evaluations;
  primed_ = true;
  epoch_ = sys.epoch();
  primed_for_ = &sys;
}

StepReport VelocityVerlet::advance(System& sys, double dt) {
  if (!primed_ || epoch_ != sys.epoch() || primed_for_ != &sys) prime(sys);
  const auto s = sys.state().view();
  const RatesView a = rates_[current_].view(), b = rates_[1 - current_].view();
  const std::size_t n = s.layout.discs, p = s.layout.pairs;
  const auto x = s.x(), y = s.y(), vx = s.vx(), vy = s.vy(), w = s.spin(), zeta = s.zeta();
  const auto ax = a.ax(), ay = a.ay(), al = a.alpha(), sl = a.slip();
  const double half_dt2 = 0.5 * dt * dt;
  for (std::size_t i = 0; i < n; ++i) {
    x[i] += dt * vx[i] + half_dt2 * ax[i];
    y[i] += dt * vy[i] + half_dt2 * ay[i];
    vx[i] += dt * ax[i];  // predicted v* = v_n + dt a_n
    vy[i] += dt * ay[i];
    w[i] += dt * al[i];
  }
  for (std::size_t q = 0; q < p; ++q) zeta[q] += dt * sl[q];
  const double t1 = sys.time() + dt;
  sys.evaluate(s, t1, b);
  ++stats_.force_evaluations;
  const double half_dt = 0.5 * dt;
  const auto bx = b.ax(), by = b.ay(), bl = b.alpha(), bs = b.slip();
  for (std::size_t i = 0; i < n; ++i) {  // v_{n+1} = v* + dt/2 (a_{n+1} - a_n)
    vx[i] += half_dt * (bx[i] - ax[i]);
    vy[i] += half_dt * (by[i] - ay[i]);
    w[i] += half_dt * (bl[i] - al[i]);
  }
  for (std::size_t q = 0; q < p; ++q) zeta[q] += half_dt * (bs[q] - sl[q]);
  current_ = 1 - current_;
  sys.commit(t1);
  ++stats_.steps;
  return {t1, 1};
}

}  // namespace drumdem
