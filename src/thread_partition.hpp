#pragma once
// How one step is shared among OpenMP threads (docs/performance.md "Two threads"): thread t owns
// the discs [disc_begin[t], disc_begin[t+1]) and the pairs whose first disc it owns, a contiguous
// share of the (i, j)-sorted pair list balanced by pair count. Every disc pass (drift, kick, the
// force initialisation) and every pair-loop write to disc i stays in the owner's cache lines. A
// pair whose second disc j belongs to another thread (with the neighbour list's i < j: a later
// one, near the boundary) writes j's share into the pair thread's crossing buffer instead; after
// a barrier the owner of j adds the other threads' crossing buffers in thread order, so the sums
// are deterministic for a given thread count.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "src/contacts.hpp"

namespace drumdem {

struct ThreadPartition {
  int threads = 1;
  std::vector<std::size_t> disc_begin;  // threads + 1 entries, from 0 to the disc count
  std::vector<std::size_t> pair_begin;  // threads + 1 entries, from 0 to the pair count
  // crossing[t]: the distinct discs, ascending, that thread t's pairs reach outside its own discs
  std::vector<std::vector<std::uint32_t>> crossing;
};

// The partition of a pair list sorted by i (NeighbourList's order), shares balanced by pair
// count. It depends on the pair list alone, so that a run restored from a checkpoint shares its
// steps, and sums, exactly as the run that wrote it (weighting by the contacts of the moment
// would not; and in the drum the pair split balanced the contacts within 1 % anyway). A list not
// sorted by i is valid too: it goes to thread 0 whole. Throws std::invalid_argument for threads < 1.
ThreadPartition partition_pairs(const PairList& pairs, std::size_t discs, int threads);

}  // namespace drumdem
