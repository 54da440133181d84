#pragma once
// From a validated Scene to what the run needs: the kernel set-up (materials with A resolved),
// the disc counts of the fill, the initial overlap-free mixed placement, and the time step.
#include <cstddef>
#include <vector>

#include "src/force_kernel.hpp"
#include "src/drum/scene.hpp"

namespace drumdem::drum {

// Wall angular velocity [rad/s], counter-clockwise positive (the study turns clockwise: docs/scenes.md [drum]).
double drum_omega_rad_s(const Scene& s);
double drum_radius_m(const Scene& s);

// Materials with A solved from the restitution where given (src/calibration.hpp: two equal
// discs of the smallest species using that material, head-on at restitution_speed_m_s).
KernelSetup kernel_setup(const Scene& s);

// Disc counts per species: fill area (circular segment of height fraction * D) times the
// packing fraction, shared by volume fraction (the study: equal volumes); disc_counts
// rounds fill_disc_count to the nearest integer.
std::vector<std::size_t> disc_counts(const Scene& s);
double fill_disc_count(const Scene& s, std::size_t species);
double fill_area_m2(const Scene& s);

// Overlap-free, randomly mixed placement in rows from the top of the drum down, the drum at
// rest (discs_in_rows_in_circle, src/packing.hpp; where the rows fall a few discs short, those
// go into the holes between them, add_discs_in_holes); the discs then fall and settle under
// gravity. Throws InputError when the fill cannot fit.
std::vector<Disc> initial_placement(const Scene& s, const std::vector<std::size_t>& counts);

// Smallest contact duration over all pairs (disc–disc and disc–wall) at the scene's impact speed,
// and the step that follows from the scene (explicit dt_s, or fraction_of_tc of that t_c).
double smallest_contact_time_s(const Scene& s, const KernelSetup& k);
double time_step_s(const Scene& s, const KernelSetup& k);

}  // namespace drumdem::drum
