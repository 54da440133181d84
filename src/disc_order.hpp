#pragma once
// Discs renumbered along a space-filling curve (Morton / Z-order, Morton 1966), so that discs
// near in space are near in memory: the pair loop then finds both partners' data in cache, and a
// static split of the discs among threads keeps each thread's contacts mostly its own.
#include <cstdint>
#include <vector>

#include "src/state.hpp"

namespace drumdem {

// The permutation order[k] = old index of the disc that becomes disc k, sorting by the Morton
// code of the disc's cell (cell size cell_m over the bounding box; ties keep index order).
std::vector<std::uint32_t> morton_order(ConstStateView s, double cell_m);

}  // namespace drumdem
