#pragma once
// The memory a fill needs, checked before anything is allocated (docs/reliability.md "Huge fills"):
// the disc count follows from the scene alone (drum_setup.hpp fill_disc_count), so a fill of 10^8
// discs or a drum.diameter_m of 1e308 is refused as input instead of allocating until
// std::bad_alloc or a vector length error.
#include <optional>

#include "src/drum/scene.hpp"

namespace drumdem::drum {

// Bytes one disc of a run needs, all of it together, as an upper estimate from the data structures:
//   state x, y, theta, vx, vy, omega and the integrator's copies of it (up to 6 for Gear-6, RK4
//     stages, SUNDIALS vectors): 6 x 6 doubles = 288 B;
//   per-disc properties (radius, mass, inertia, their inverses, species) 44 B, forces and torques
//     with one copy per thread for two threads 48 B, the neighbour grid (cell, sorted slot, cell
//     start, position at the last build) 28 B;
//   candidate pairs, about 2.6 per disc at the 1 mm skin (docs/performance.md), each with its
//     partner indices and contact history (k_t, 1/k_t, impact speed, spring, flags) of about 64 B,
//     doubled for the per-thread pieces while the list is rebuilt: 2 x 2.6 x 64 = 333 B;
//   the placement, a frame for snapshots and VTK, the checkpoint's copy: about 120 B;
// about 860 B in all, rounded up to 1 KiB. Measured with `drumdem bench` (heap in use, Verlet):
// 407 B per disc on one thread, 518 B on two (docs/performance.md), so this is a safe bound.
inline constexpr double kBytesPerDisc = 1024.0;

// The memory this machine has for a new process: MemAvailable of /proc/meminfo, or nullopt where
// that cannot be read.
std::optional<double> available_memory_bytes();

// Where the machine's figure is unknown, fills are limited to this much (documented in
// docs/reliability.md): 64 GiB, 67 million discs.
inline constexpr double kDefaultMemoryLimitBytes = 64.0 * 1024 * 1024 * 1024;

// Refuses a fill whose disc count is not finite, exceeds 2^31 (the disc and pair indices are 32-bit)
// or needs more than the available memory (or the default limit), naming the keys that set the
// count (drum.diameter_m, fill.height_fraction, fill.packing_fraction, species[i].radius_m) and
// the figures.
void check_fill_memory(const Scene& s);

}  // namespace drumdem::drum
