#pragma once
// The momentum budget of many collisions (docs/verification.md "Momentum"): a wall-less,
// gravity-free cloud of discs of the study's material with friction, drawn together so that
// they collide many times. Pairwise forces keep the linear momentum to round-off. The angular
// momentum (orbital + spin) is not kept: with the lever arm at the undeformed radius the pair
// force's torque about any point is -xi F_t per contact (docs/model.md "Tangential force"), so
// dL/dt = -sum over contacts of xi F_t, which the run integrates beside L. With the lever arm to the
// contact point (contact.lever_arm = "contact_point") the arms sum to the distance of the centres,
// nothing is left unbalanced, and L is kept to round-off like P.
#include <cstddef>
#include <cstdint>
#include <string>

#include "src/model.hpp"  // LeverArm

namespace drumdem::verification {

struct CloudOptions {
  std::size_t discs = 300;
  std::uint64_t seed = 11;
  double area_fraction = 0.45;        // of the disc that holds the cloud at the start
  double thermal_speed_m_s = 1.0;     // isotropic random velocities of this speed ...
  double converging_rate_per_s = 40;  // ... plus an inward -rate * r, so that the cloud collapses
  double steps_per_tc = 50;           // Verlet step, in elastic contact times of two small discs at 1 m/s
  double duration_tc = 150;           // run length in the same contact times
  std::string integrator = "verlet";
  LeverArm lever_arm = LeverArm::radius;
};

struct CloudResult {
  std::size_t discs = 0;
  std::uint64_t steps = 0;
  double dt_s = 0, t_end_s = 0;
  double contact_steps = 0;        // sum over steps of the touching pairs
  double collisions_estimate = 0;  // contact_steps / (t_c / dt): about how many contacts were made
  // Linear momentum
  double momentum_scale_Ns = 0;  // sum of m |v| at the start
  double linear_change_Ns = 0;   // |P_end - P_start|
  double linear_bound_Ns = 0;    // (4 steps + 2 discs) eps * momentum_scale, the round-off bound
  // Angular momentum about the origin (the cloud's centre at the start)
  double angular_scale_Js = 0;   // sum of m |x x v| + I |omega| at the start
  double angular_change_Js = 0;  // L_end - L_start
  // the unbalanced torque per contact is -u F_t, u = xi with the radius arm and 0 with the contact-point arm
  double torque_integral_Js = 0;         // -integral of sum u F_t dt (trapezoid over the steps): the prediction
  double torque_bound_Js = 0;            // integral of sum u |F_t| dt: the upper bound of |L_end - L_start| ...
  double angular_rounding_scale_Js = 0;  // sum m|x||v| + I|omega| at the start: the scale of L's roundings
  double angular_round_off_Js = 0;       // ... beside (8 steps + 4 discs) eps * the rounding scale, the round-off bound
  double max_overlap_fraction = 0;
};

CloudResult run_momentum_cloud(const CloudOptions& options);

}  // namespace drumdem::verification
