#pragma once
// Constructors of the integrators the registry offers (one file each, behind Integrator).
#include <memory>

#include "integrators/integrator.hpp"

namespace drumdem {

std::unique_ptr<Integrator> make_velocity_verlet();
// Gear predictor–corrector for x'' = f, with `values` = 5 or 6 Nordsieck values (integrators/gear.hpp).
std::unique_ptr<Integrator> make_gear(int values);
// SUNDIALS ARKODE ERKStep: adaptive (rtol/atol) or, with options.fixed_step, one step of dt.
std::unique_ptr<Integrator> make_arkode_erk(const IntegratorOptions& options);
// Boost.Odeint: a symplectic RKN stepper (fixed step) and a controlled adaptive Runge–Kutta stepper.
std::unique_ptr<Integrator> make_odeint_rkn();
std::unique_ptr<Integrator> make_odeint_adaptive(const IntegratorOptions& options);

}  // namespace drumdem
