// Initial placements of discs (packing.hpp): random sequential addition, and rows.
#include "src/packing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include "src/error.hpp"

namespace drumdem {
namespace {

// Tries per disc before the fill is declared impossible. Far above what a fill below the RSA
// jamming limit needs (the last discs of a 0.5 fill take a few hundred), and cheap: a try is one
// 3x3-cell overlap test.
constexpr std::size_t max_attempts_per_disc = 20000;
// RSA jamming fraction of equal discs (Hinrichsen, Feder & Jøssang 1986), quoted in messages.
constexpr double rsa_jamming_fraction = 0.547;
// Densest packing of equal discs, pi / (2 sqrt 3): a request above it is refused without trying.
constexpr double hexagonal_fraction = std::numbers::pi / (2.0 * std::numbers::sqrt3);

// Portable random numbers from the raw words of mt19937_64 (see the header).
class Random {
 public:
  explicit Random(std::uint64_t seed) : g_(seed) {}
  // Uniform on [0, 1): the top 53 bits of one word.
  double uniform() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0, without modulo bias (rejection of the incomplete last block).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit =
        std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
    std::uint64_t r;
    do r = g_();
    while (r >= limit);
    return r % n;
  }

 private:
  std::mt19937_64 g_;
};

// Fisher–Yates from the back, with Random::below: portable across standard libraries.
template <class T>
void shuffle(std::vector<T>& v, Random& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.below(i)]);
}

// Where the centre of a disc of radius r with clearance g may go: a box, or a circle above a height.
struct Region {
  bool circle = false;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;         // box
  double cx = 0, cy = 0, radius = 0, y_min = 0;  // circle
  std::string name;                              // for messages

  double area_m2() const {
    if (!circle) return (x1 - x0) * (y1 - y0);
    return circular_segment_area_m2(radius, std::clamp(cy + radius - y_min, 0.0, 2 * radius));  // above y_min
  }
  // Bounding rectangle of the admissible centres; false when there are none.
  bool centre_bounds(double r, double gap, double& lx, double& ly, double& hx, double& hy) const {
    const double m = r + gap;
    if (!circle) {
      lx = x0 + m, hx = x1 - m, ly = y0 + m, hy = y1 - m;
      return lx <= hx && ly <= hy;
    }
    const double reach = radius - m;
    ly = std::max(cy - reach, y_min + m);
    hy = cy + reach;
    if (!(reach >= 0) || ly > hy) return false;
    // the chord at the lowest admissible height is the widest unless that height is below the centre
    const double half = ly > cy ? std::sqrt(std::max(0.0, reach * reach - (ly - cy) * (ly - cy))) : reach;
    lx = cx - half, hx = cx + half;
    return true;
  }
  bool admits(double x, double y, double r, double gap) const {
    if (!circle) return true;  // centre_bounds is exact for a box
    const double dx = x - cx, dy = y - cy, reach = radius - r - gap;
    return dx * dx + dy * dy <= reach * reach && y >= y_min + r + gap;
  }
};

std::string describe(const Region& region, const std::vector<Species>& species,
                     const std::vector<std::size_t>& counts) {
  std::ostringstream os;
  os.precision(12);
  os << region.name;
  if (!region.circle)
    os << " region [x0, x1] x [y0, y1] = [" << region.x0 << ", " << region.x1 << "] x [" << region.y0 << ", "
       << region.y1 << "] m";
  else
    os << " region centre (" << region.cx << ", " << region.cy << ") m, radius " << region.radius
       << " m, above y_min = " << region.y_min << " m";
  os << ", counts = {";
  for (std::size_t s = 0; s < counts.size(); ++s) os << (s ? ", " : "") << counts[s];
  os << "} of radii {";
  for (std::size_t s = 0; s < species.size(); ++s) os << (s ? ", " : "") << species[s].radius_m;
  os << "} m";
  return os.str();
}

[[noreturn]] void cannot_fit(const Region& region, const std::vector<Species>& species,
                             const std::vector<std::size_t>& counts, double fraction, double gap,
                             const std::string& detail) {
  std::ostringstream os;
  os.precision(4);
  os << describe(region, species, counts) << ": the fill cannot fit: it asks for an area fraction of " << fraction
     << " (each disc widened by min_gap_m/2 = " << 0.5 * gap << " m); random sequential addition jams near "
     << rsa_jamming_fraction << " for equal discs (Hinrichsen, Feder & Jossang 1986), so keep the fill below "
     << "about 0.5, with a larger region or fewer discs (" << detail << ")";
  throw InputError(os.str());
}

std::vector<Disc> place(const Region& region, const std::vector<Species>& species,
                        const std::vector<std::size_t>& counts, std::uint64_t seed, double gap) {
  if (species.size() != counts.size())
    reject(region.name + ".counts", counts.size(),
           "one count per species (" + std::to_string(species.size()) + " species given)");
  for (std::size_t s = 0; s < species.size(); ++s)
    if (!(species[s].radius_m > 0) || !std::isfinite(species[s].radius_m))
      reject(region.name + ".species[" + std::to_string(s) + "].radius_m", species[s].radius_m, "must be > 0 [m]");
  if (!(gap >= 0) || !std::isfinite(gap)) reject(region.name + ".min_gap_m", gap, "must be >= 0 [m]");

  // One label per disc, shuffled (Fisher–Yates) so that disc indices mix the species.
  std::vector<std::size_t> label;
  double r_max = 0, disc_area = 0;
  for (std::size_t s = 0; s < species.size(); ++s) {
    label.insert(label.end(), counts[s], s);
    if (counts[s] > 0) r_max = std::max(r_max, species[s].radius_m);
    const double r = species[s].radius_m + 0.5 * gap;
    disc_area += static_cast<double>(counts[s]) * std::numbers::pi * r * r;
  }
  const std::size_t n = label.size();
  std::vector<Disc> out;
  if (n == 0) return out;
  Random rng(seed);
  shuffle(label, rng);

  const double fraction = disc_area / region.area_m2();
  if (fraction > hexagonal_fraction)
    cannot_fit(region, species, counts, fraction, gap, "more than even a hexagonal packing holds");

  // Largest discs first: a big disc finds a hole less easily once the small ones are down, and
  // the positions of each species are still uniform. The output keeps the shuffled label order.
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return species[label[a]].radius_m > species[label[b]].radius_m;
  });

  // Cell grid for the overlap tests, over the region's bounding box, cell >= the longest reach.
  double bx0, by0, bx1, by1;
  if (!region.centre_bounds(0, 0, bx0, by0, bx1, by1))
    cannot_fit(region, species, counts, fraction, gap, "empty region");
  double cell = 2 * r_max + gap;
  const double budget = std::max(64.0, 4.0 * static_cast<double>(n));  // never a grid far larger than the fill
  auto along = [](double extent, double c) { return std::floor(extent / c) + 1; };
  while (along(bx1 - bx0, cell) * along(by1 - by0, cell) > budget) cell *= 1.25;
  const auto nx = static_cast<std::size_t>(along(bx1 - bx0, cell)),
             ny = static_cast<std::size_t>(along(by1 - by0, cell));
  auto cell_of = [&](double x, double y, std::size_t& gx, std::size_t& gy) {
    gx = std::min(nx - 1, static_cast<std::size_t>(std::max(0.0, (x - bx0) / cell)));
    gy = std::min(ny - 1, static_cast<std::size_t>(std::max(0.0, (y - by0) / cell)));
  };
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> head(nx * ny, none), next(n, none);  // linked cell list of placed slots
  out.assign(n, Disc{0, 0});

  for (std::size_t placed = 0; placed < n; ++placed) {
    const std::size_t slot = order[placed];
    const double r = species[label[slot]].radius_m;
    double lx, ly, hx, hy;
    if (!region.centre_bounds(r, gap, lx, ly, hx, hy)) {
      std::ostringstream os;
      os << "the region has no room for one disc of radius " << r << " m";
      cannot_fit(region, species, counts, fraction, gap, os.str());
    }
    bool ok = false;
    double x = 0, y = 0;
    for (std::size_t attempt = 0; attempt < max_attempts_per_disc && !ok; ++attempt) {
      x = rng.uniform(lx, hx);
      y = rng.uniform(ly, hy);
      if (!region.admits(x, y, r, gap)) continue;
      std::size_t gx, gy;
      cell_of(x, y, gx, gy);
      ok = true;
      for (std::size_t cy = gy > 0 ? gy - 1 : 0; ok && cy <= std::min(gy + 1, ny - 1); ++cy)
        for (std::size_t cx = gx > 0 ? gx - 1 : 0; ok && cx <= std::min(gx + 1, nx - 1); ++cx)
          for (std::size_t q = head[cy * nx + cx]; q != none; q = next[q]) {
            const double dx = x - out[q].x_m, dy = y - out[q].y_m;
            const double reach = r + species[out[q].species].radius_m + gap;
            if (dx * dx + dy * dy < reach * reach) {
              ok = false;
              break;
            }
          }
    }
    if (!ok) {
      std::ostringstream os;
      os << "placed " << placed << " of " << n << " discs; one of radius " << r << " m found no room in "
         << max_attempts_per_disc << " tries";
      cannot_fit(region, species, counts, fraction, gap, os.str());
    }
    out[slot].x_m = x;
    out[slot].y_m = y;
    out[slot].species = label[slot];
    std::size_t gx, gy;
    cell_of(x, y, gx, gy);
    next[slot] = head[gy * nx + gx];
    head[gy * nx + gx] = slot;
  }
  return out;
}

}  // namespace

double circular_segment_area_m2(double r, double h) {
  // r^2 acos(d/r) - d sqrt(r^2 - d^2), d = r - h the chord's distance from the centre
  const double d = r - h;
  return r * r * std::acos(d / r) - d * std::sqrt(std::max(0.0, r * r - d * d));
}

std::vector<Disc> random_discs_in_box(const std::vector<Species>& species, const std::vector<std::size_t>& counts,
                                      double x0_m, double y0_m, double x1_m, double y1_m, std::uint64_t seed,
                                      double min_gap_m) {
  if (!(x1_m > x0_m) || !std::isfinite(x1_m - x0_m))
    reject("random_discs_in_box.x1_m", x1_m, "must be finite and > x0_m");
  if (!(y1_m > y0_m) || !std::isfinite(y1_m - y0_m))
    reject("random_discs_in_box.y1_m", y1_m, "must be finite and > y0_m");
  Region region;
  region.name = "random_discs_in_box";
  region.x0 = x0_m, region.y0 = y0_m, region.x1 = x1_m, region.y1 = y1_m;
  return place(region, species, counts, seed, min_gap_m);
}

std::vector<Disc> random_discs_in_circle(const std::vector<Species>& species, const std::vector<std::size_t>& counts,
                                         double cx_m, double cy_m, double radius_m, double y_min_m, std::uint64_t seed,
                                         double min_gap_m) {
  if (!(radius_m > 0) || !std::isfinite(radius_m))
    reject("random_discs_in_circle.radius_m", radius_m, "must be > 0 [m]");
  if (!std::isfinite(cx_m) || !std::isfinite(cy_m))
    reject("random_discs_in_circle.cy_m", cy_m, "the centre must be finite");
  if (std::isnan(y_min_m)) reject("random_discs_in_circle.y_min_m", y_min_m, "must be a height [m] (or -inf)");
  Region region;
  region.name = "random_discs_in_circle";
  region.circle = true;
  region.cx = cx_m, region.cy = cy_m, region.radius = radius_m, region.y_min = y_min_m;
  return place(region, species, counts, seed, min_gap_m);
}

std::vector<Disc> discs_in_rows_in_circle(const std::vector<Species>& species, const std::vector<std::size_t>& counts,
                                          double radius_m, std::uint64_t seed) {
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < counts.size(); ++k) order.insert(order.end(), counts[k], k);
  Random rng(seed);
  shuffle(order, rng);
  double r_max = 0;
  for (const Species& sp : species) r_max = std::max(r_max, sp.radius_m);
  const double gap = 0.02 * r_max, row = 2 * r_max + gap, big_r = radius_m - gap;
  std::vector<Disc> discs;
  discs.reserve(order.size());
  std::size_t next = 0;
  for (double y = big_r - r_max; y > -big_r + r_max && next < order.size(); y -= row) {
    double cursor = -std::sqrt(std::max(0.0, big_r * big_r - y * y));
    while (next < order.size()) {
      const double r = species[order[next]].radius_m;
      const double x = cursor + r;
      // a smaller disc sits at a random height inside its row
      const double dy = (r_max - r) * (2.0 * rng.uniform() - 1.0);
      const double lim = big_r - r;
      if (x * x + (y + dy) * (y + dy) > lim * lim) {
        if (x > 0) break;  // past the right end of the chord: next row
        cursor += gap;     // left end still outside the circle: move right
        continue;
      }
      discs.push_back(Disc{x, y + dy, 0, 0, 0, order[next]});
      cursor = x + r + gap;
      ++next;
    }
  }
  return discs;
}

std::vector<Disc> add_discs_in_holes(std::vector<Disc> placed, const std::vector<Species>& species,
                                     const std::vector<std::size_t>& counts, double radius_m, std::uint64_t seed) {
  double r_max = 0;
  for (const Species& sp : species) r_max = std::max(r_max, sp.radius_m);
  const double gap = 0.02 * r_max, big_r = radius_m - gap;  // as the rows keep (discs_in_rows_in_circle)
  std::vector<std::size_t> missing;                         // species indices, largest first
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const auto have = static_cast<std::size_t>(
        std::count_if(placed.begin(), placed.end(), [k](const Disc& d) { return d.species == k; }));
    if (have < counts[k]) missing.insert(missing.end(), counts[k] - have, k);
  }
  std::stable_sort(missing.begin(), missing.end(),
                   [&](std::size_t a, std::size_t b) { return species[a].radius_m > species[b].radius_m; });
  // a cell list over the circle's square, cells one largest contact reach wide
  const double cell = 2 * r_max + gap;
  const auto n = static_cast<std::size_t>(std::ceil(2 * radius_m / cell)) + 1;
  std::vector<std::vector<std::size_t>> cells(n * n);
  auto index = [&](double v) {
    return std::min(n - 1, static_cast<std::size_t>(std::max(0.0, (v + radius_m) / cell)));
  };
  for (std::size_t q = 0; q < placed.size(); ++q) cells[index(placed[q].y_m) * n + index(placed[q].x_m)].push_back(q);
  Random rng(seed ^ 0x9e3779b97f4a7c15ULL);  // not the rows' stream
  constexpr std::size_t tries = 2'000'000;
  for (const std::size_t k : missing) {
    const double r = species[k].radius_m, lim = big_r - r;
    bool ok = false;
    double x = 0, y = 0;
    for (std::size_t t = 0; t < tries && !ok && lim > 0; ++t) {
      x = rng.uniform(-lim, lim);
      y = rng.uniform(-lim, lim);
      if (x * x + y * y > lim * lim) continue;
      ok = true;
      const std::size_t gx = index(x), gy = index(y);
      for (std::size_t cy = gy > 0 ? gy - 1 : 0; ok && cy <= std::min(gy + 1, n - 1); ++cy)
        for (std::size_t cx = gx > 0 ? gx - 1 : 0; ok && cx <= std::min(gx + 1, n - 1); ++cx)
          for (const std::size_t q : cells[cy * n + cx]) {
            const double dx = x - placed[q].x_m, dy = y - placed[q].y_m;
            const double reach = r + species[placed[q].species].radius_m + gap;
            if (dx * dx + dy * dy < reach * reach) {
              ok = false;
              break;
            }
          }
    }
    if (!ok) break;  // no hole for this one: the caller says how many fit
    placed.push_back(Disc{x, y, 0, 0, 0, k});
    cells[index(y) * n + index(x)].push_back(placed.size() - 1);
  }
  return placed;
}

}  // namespace drumdem
