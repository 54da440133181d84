#pragma once
// The consistency a writer relies on before it reads a Frame: every per-disc view has the same
// length and every species index has a style. Throws std::invalid_argument naming what is wrong.
#include <cstddef>

#include "src/output/frame.hpp"

namespace drumdem::output {

// Checks positions, radii and species (enough to draw); returns the number of discs.
std::size_t check_frame_geometry(const Frame& f);
// Also checks velocities and spins (everything a data file records); returns the number of discs.
std::size_t check_frame_complete(const Frame& f);

}  // namespace drumdem::output
