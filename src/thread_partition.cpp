#include "src/thread_partition.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include <omp.h>

namespace drumdem {

ThreadPartition partition_pairs(const PairList& pairs, std::size_t discs, int threads) {
  if (threads < 1) throw std::invalid_argument("partition_pairs: threads must be >= 1");
  ThreadPartition part;
  part.threads = threads;
  const auto tn = static_cast<std::size_t>(threads);
  const std::size_t np = pairs.size();
  part.disc_begin.assign(tn + 1, discs);
  part.pair_begin.assign(tn + 1, np);
  part.disc_begin[0] = part.pair_begin[0] = 0;
  // A list not sorted by i (not from a NeighbourList) goes to thread 0 whole: always correct.
  const bool sorted = std::is_sorted(pairs.i.begin(), pairs.i.end());
  for (std::size_t t = 1; t < tn && sorted; ++t) {
    // The first disc of the share that starts near pair np * t / tn; a disc's pairs stay together.
    std::size_t d = np == 0 ? discs * t / tn : pairs.i[np * t / tn];
    d = std::clamp(d, part.disc_begin[t - 1], discs);
    part.disc_begin[t] = d;
    // pairs of thread t start at the first pair with i >= d (the list is sorted by i)
    part.pair_begin[t] = static_cast<std::size_t>(
        std::lower_bound(pairs.i.begin(), pairs.i.end(), static_cast<std::uint32_t>(d)) - pairs.i.begin());
    part.pair_begin[t] = std::max(part.pair_begin[t], part.pair_begin[t - 1]);
  }
  part.crossing.assign(tn, {});
  for (std::size_t t = 0; t < tn; ++t) {
    auto& c = part.crossing[t];
    const std::size_t lo = part.disc_begin[t], hi = part.disc_begin[t + 1];
    for (std::size_t p = part.pair_begin[t]; p < part.pair_begin[t + 1]; ++p)
      if ((pairs.j[p] < lo || pairs.j[p] >= hi) && pairs.j[p] < discs) c.push_back(pairs.j[p]);
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
  return part;
}

int pair_pass_threads(std::size_t pairs) { return pairs >= kParallelPairs ? omp_get_max_threads() : 1; }

void PairShares::set(ThreadPartition part, std::size_t discs) {
  part_ = std::move(part);
  stride_ = (discs + 7) / 8 * 8;
  const std::size_t size = static_cast<std::size_t>(part_.threads) * 3 * stride_;
  if (buffers_.size() != size) buffers_.assign(size, 0.0);  // else all zero already
}

void PairShares::gather(std::size_t t, double* ax, double* ay, double* alpha) {
  const std::size_t lo = part_.disc_begin[t], hi = part_.disc_begin[t + 1];
  for (std::size_t u = 0; u < static_cast<std::size_t>(part_.threads); ++u) {
    if (u == t) continue;
    const auto& c = part_.crossing[u];
    double* const b = crossing(u);
    for (auto it = std::lower_bound(c.begin(), c.end(), static_cast<std::uint32_t>(lo)); it != c.end() && *it < hi;
         ++it) {
      ax[*it] += b[*it];
      ay[*it] += b[stride_ + *it];
      alpha[*it] += b[2 * stride_ + *it];
      b[*it] = b[stride_ + *it] = b[2 * stride_ + *it] = 0.0;
    }
  }
}

}  // namespace drumdem
