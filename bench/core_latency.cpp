// The round trip of one cache line between two threads, the price of every barrier and of every
// line that changes owner in the shared Verlet step (docs/performance.md "Two threads"). On a
// virtual machine it depends on where the host places the vCPUs at the moment.
//   build/bench/core_latency            # median of 5 runs of 10^6 round trips
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

namespace {

double round_trip_ns(int trips) {
  alignas(64) static std::atomic<int> flag{0};
  flag.store(0);
  std::thread other([&] {
    for (int k = 0; k < trips; ++k) {
      while (flag.load(std::memory_order_acquire) != 1) {
      }
      flag.store(0, std::memory_order_release);
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < trips; ++k) {
    flag.store(1, std::memory_order_release);
    while (flag.load(std::memory_order_acquire) != 0) {
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  other.join();
  return 1e9 * s / trips;
}

}  // namespace

int main() {
  std::vector<double> runs;
  for (int r = 0; r < 5; ++r) runs.push_back(round_trip_ns(1000000));
  std::sort(runs.begin(), runs.end());
  std::printf("cache-line round trip between two threads: %.0f ns (median of 5; min %.0f, max %.0f)\n", runs[2],
              runs.front(), runs.back());
}
