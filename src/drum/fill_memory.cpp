// The memory check of a fill (fill_memory.hpp).
#include "src/drum/fill_memory.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "src/drum/drum_setup.hpp"
#include "src/drum/scene_text.hpp"
#include "src/error.hpp"

namespace drumdem::drum {

using scene_text::number_text;

std::optional<double> available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key, unit;
  double value = 0;
  while (in >> key >> value) {
    std::getline(in, unit);
    if (key == "MemAvailable:") return value * 1024.0;  // the kernel gives kB
  }
  return std::nullopt;
}

void check_fill_memory(const Scene& s) {
  double discs = 0;
  for (std::size_t i = 0; i < s.species.size(); ++i) discs += fill_disc_count(s, i);
  const std::optional<double> available = available_memory_bytes();
  const double limit = available.value_or(kDefaultMemoryLimitBytes);
  const double needed = discs * kBytesPerDisc;
  constexpr double max_discs = 2147483648.0;  // 2^31
  if (std::isfinite(discs) && discs <= max_discs && needed <= limit) return;
  char figures[160];
  std::snprintf(figures, sizeof figures, "%.3g discs, about %.3g GB at %.0f bytes per disc", discs, needed / 1e9,
                kBytesPerDisc);
  std::string radii;
  for (std::size_t i = 0; i < s.species.size(); ++i)
    radii += std::string(", ") + "species[" + std::to_string(i) + "].radius_m = " + number_text(s.species[i].radius_m);
  char have[120];
  if (available)
    std::snprintf(have, sizeof have, "the %.3g GB of memory available on this machine", limit / 1e9);
  else
    std::snprintf(have, sizeof have, "%.3g GB (this machine's available memory is unknown)", limit / 1e9);
  // Blame the key furthest from its default on a log scale: a huge drum or a tiny disc.
  const Scene defaults;
  std::string key = "drum.diameter_m";
  double value = s.drum.diameter_m, worst = std::abs(std::log10(s.drum.diameter_m / defaults.drum.diameter_m));
  for (std::size_t i = 0; i < s.species.size(); ++i) {
    const double d = std::abs(std::log10(s.species[i].radius_m / defaults.species[1].radius_m));
    if (d > worst) key = "species[" + std::to_string(i) + "].radius_m", value = s.species[i].radius_m, worst = d;
  }
  std::string others = "drum.diameter_m = " + number_text(s.drum.diameter_m) + radii;
  reject(key, number_text(value),
         std::string("the fill (with ") + others + ", fill.height_fraction = " + number_text(s.fill.height_fraction) +
             ", fill.packing_fraction = " + number_text(s.fill.packing_fraction) + ") needs " + figures +
             "; allowed: a fill within " + have +
             " and at most 2^31 discs: a smaller drum.diameter_m or "
             "fill.height_fraction, or larger radii");
}

}  // namespace drumdem::drum
