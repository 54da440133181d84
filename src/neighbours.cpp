#include "src/neighbours.hpp"

#include "src/disc_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include <omp.h>

#include "src/error.hpp"
#include "src/system.hpp"

namespace drumdem {
namespace {

// A grid much finer than the discs are many would cost more to clear than to search: a disc that
// flew far from the rest would otherwise stretch the bounding box into millions of empty cells.
// Beyond this many cells per disc the cells are made larger (still correct, only less selective).
constexpr double max_cells_per_disc = 4.0;
constexpr double min_cell_budget = 64.0;

}  // namespace

NeighbourList::NeighbourList(double skin_m, ReorderPolicy reorder) : skin_m_(skin_m), reorder_(reorder) {
  if (!(skin_m > 0) || !std::isfinite(skin_m))
    reject("neighbour.skin_m", skin_m, "must be > 0 and finite [m]: the Verlet skin around each disc");
}

PairList NeighbourList::build(ConstStateView s, const DiscProperties& d, const KernelSetup& k) {
  PairList out;
  build_into(s, d, k, out);
  return out;
}

void NeighbourList::build_into(ConstStateView s, const DiscProperties& d, const KernelSetup& k, PairList& out) {
  const std::size_t n = s.layout.discs;
  if (d.size() != n)
    throw std::invalid_argument("NeighbourList::build: " + std::to_string(d.size()) +
                                " disc properties for a state of " + std::to_string(n) + " discs");
  const std::size_t walls = k.flat_walls.size() + k.drums.size();
  if (n + walls > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("NeighbourList::build: too many discs and walls for 32-bit pair indices");
  const auto x = s.x(), y = s.y();
  // Room for the last build's count and some growth, so a fresh list is allocated once.
  out.clear();
  out.i.reserve(last_pairs_ + last_pairs_ / 8 + 16);
  out.j.reserve(last_pairs_ + last_pairs_ / 8 + 16);
  ++builds_;
  at_build_->x_m.assign(x.begin(), x.end());
  at_build_->y_m.assign(y.begin(), y.end());
  if (n == 0) return;

  // Bounding box of the centres: no fixed domain, so discs that leave a wall are still found.
  double x_lo = x[0], x_hi = x[0], y_lo = y[0], y_hi = y[0], r_max = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      std::ostringstream os;
      os << "neighbour build: disc " << i << " has a non-finite position (" << x[i] << ", " << y[i] << ")";
      throw InstabilityError(os.str());
    }
    x_lo = std::min(x_lo, x[i]);
    x_hi = std::max(x_hi, x[i]);
    y_lo = std::min(y_lo, y[i]);
    y_hi = std::max(y_hi, y[i]);
    r_max = std::max(r_max, d.radius_m[i]);
  }
  // A cell at least as wide as the longest reach r_i + r_j + skin, so every candidate of a disc
  // is in its own cell or one of the 8 around it (Allen & Tildesley 1987 §5.3.2).
  double cell = 2 * r_max + skin_m_;
  const double ex = x_hi - x_lo, ey = y_hi - y_lo;
  const double budget = std::max(min_cell_budget, max_cells_per_disc * static_cast<double>(n));
  auto cells_along = [](double extent, double c) { return std::floor(extent / c) + 1; };
  while (cells_along(ex, cell) * cells_along(ey, cell) > budget) cell *= 1.25;
  cell_m_ = cell;
  cells_x_ = static_cast<std::size_t>(cells_along(ex, cell));
  cells_y_ = static_cast<std::size_t>(cells_along(ey, cell));
  const std::size_t cells = cells_x_ * cells_y_;
  const double inv_cell = 1.0 / cell;

  // Counting sort of the discs by cell; filling in increasing i keeps each cell sorted by index.
  cell_of_disc_.resize(n);
  sorted_.resize(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto cx = std::min(cells_x_ - 1, static_cast<std::size_t>((x[i] - x_lo) * inv_cell));
    const auto cy = std::min(cells_y_ - 1, static_cast<std::size_t>((y[i] - y_lo) * inv_cell));
    const auto c = static_cast<std::uint32_t>(cy * cells_x_ + cx);
    cell_of_disc_[i] = c;
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  for (std::size_t i = 0; i < n; ++i) sorted_[cell_start_[cell_of_disc_[i]]++] = static_cast<std::uint32_t>(i);
  for (std::size_t c = cells; c > 0; --c) cell_start_[c] = cell_start_[c - 1];  // ends back to starts
  cell_start_[0] = 0;

  const double* const radius = d.radius_m.data();
  // The pairs of discs [i0, i1) into `list`, with `partners` as scratch.
  auto pairs_of = [&](std::uint32_t i0, std::uint32_t i1, PairList& list, std::vector<std::uint32_t>& partners) {
    for (std::uint32_t i = i0; i < i1; ++i) {
      const double xi = x[i], yi = y[i], ri = radius[i];
      const std::size_t cx = cell_of_disc_[i] % cells_x_, cy = cell_of_disc_[i] / cells_x_;
      // Full 3x3 stencil with j > i (not the half stencil): each disc's partners then come out
      // together, so the list is sorted by i without a global sort.
      // Branch-free test of each candidate (j > i and within reach are coin flips, and mispredicted
      // branches were most of the build's time): every candidate is written, the count advances
      // only for a partner.
      const std::size_t gy0 = cy > 0 ? cy - 1 : 0, gy1 = std::min(cy + 1, cells_y_ - 1);
      const std::size_t gx0 = cx > 0 ? cx - 1 : 0, gx1 = std::min(cx + 1, cells_x_ - 1);
      std::size_t candidates = 0;
      for (std::size_t gy = gy0; gy <= gy1; ++gy)
        candidates += cell_start_[gy * cells_x_ + gx1 + 1] - cell_start_[gy * cells_x_ + gx0];
      if (partners.size() < candidates) partners.resize(2 * candidates);
      std::uint32_t* const partner = partners.data();
      std::size_t m = 0;
      for (std::size_t gy = gy0; gy <= gy1; ++gy) {
        // the cells gx0..gx1 of a row are consecutive in the counting sort: one run of discs
        for (std::uint32_t q = cell_start_[gy * cells_x_ + gx0]; q < cell_start_[gy * cells_x_ + gx1 + 1]; ++q) {
          const std::uint32_t j = sorted_[q];
          const double dx = xi - x[j], dy = yi - y[j];
          const double reach = ri + radius[j] + skin_m_;
          partner[m] = j;
          m += static_cast<std::size_t>((j > i) & (dx * dx + dy * dy < reach * reach));
        }
      }
      std::sort(partner, partner + m);  // a handful of entries
      for (std::size_t k = 0; k < m; ++k) list.add(i, partner[k]);
      // Walls, flat first then drums: their partner indices n + wall are above every disc's.
      for (std::size_t wall = 0; wall < k.flat_walls.size(); ++wall) {
        const FlatWall& f = k.flat_walls[wall];
        const double distance = (xi - f.x_m) * f.nx + (yi - f.y_m) * f.ny;
        if (distance < ri + skin_m_) list.add(i, static_cast<std::uint32_t>(n + wall));
      }
      for (std::size_t drum = 0; drum < k.drums.size(); ++drum) {
        const DrumWall& dr = k.drums[drum];
        // R - |x - c| < r_i + skin, without a square root: |x - c|^2 > (R - r_i - skin)^2
        const double rx = xi - dr.cx_m, ry = yi - dr.cy_m, inner = dr.radius_m - ri - skin_m_;
        if (inner <= 0 || rx * rx + ry * ry > inner * inner)
          list.add(i, static_cast<std::uint32_t>(n + k.flat_walls.size() + drum));
      }
    }
  };
  const auto n32 = static_cast<std::uint32_t>(n);
  const int threads = n >= kParallelBuildDiscs ? omp_get_max_threads() : 1;
  if (threads <= 1) {
    pairs_of(0, n32, out, partners_);
  } else {
    // Large scenes: each thread lists the pairs of a contiguous share of the discs; the shares
    // concatenated in order are the same list, sorted by i.
    pieces_.resize(static_cast<std::size_t>(threads));
    scratch_partners_.resize(static_cast<std::size_t>(threads));
#pragma omp parallel for schedule(static, 1) num_threads(threads)
    for (int t = 0; t < threads; ++t) {
      PairList& piece = pieces_[static_cast<std::size_t>(t)];
      piece.clear();
      pairs_of(static_cast<std::uint32_t>(n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads)),
               static_cast<std::uint32_t>(n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(threads)),
               piece, scratch_partners_[static_cast<std::size_t>(t)]);
    }
    for (const PairList& piece : pieces_) {
      out.i.insert(out.i.end(), piece.i.begin(), piece.i.end());
      out.j.insert(out.j.end(), piece.j.begin(), piece.j.end());
    }
  }
  last_pairs_ = out.size();
}

bool NeighbourList::needs_rebuild(ConstStateView s) const {
  const std::size_t n = s.layout.discs;
  if (builds_ == 0 || at_build_->x_m.size() != n) return true;
  // Largest displacement > skin/2: the criterion that keeps the list complete (see the header).
  const double limit2 = 0.25 * skin_m_ * skin_m_;
  const double* __restrict x = s.x().data();
  const double* __restrict y = s.y().data();
  const double* __restrict x0 = at_build_->x_m.data();
  const double* __restrict y0 = at_build_->y_m.data();
  // One vectorised pass (no early exit): a NaN position makes the maximum NaN, which also asks
  // for a rebuild (and the build then reports the disc).
  double worst = 0.0, nan = 0.0;
#pragma omp simd reduction(max : worst) reduction(+ : nan)
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[i] - x0[i], dy = y[i] - y0[i], d2 = dx * dx + dy * dy;
    worst = std::max(worst, d2);
    nan += 0.0 * d2;
  }
  return !(worst <= limit2) || nan != 0.0;
}

void maintain_neighbours(System& sys, NeighbourList& nl) {
  // The System watches this list's positions at the last build (after a restore, or with another
  // list, it watched others: an integrator's note then measured from those is of no use), so that
  // the note of the largest displacement (Verlet measures it in its kick) can stand in for the pass
  // of needs_rebuild(): the same criterion, the same decision.
  NeighbourWatch& watch = sys.neighbour_watch();
  if (watch.at_build != nl.at_build_.p) {
    watch.at_build = nl.at_build_.p;
    watch.max_d2_m2.reset();
  }
  const bool rebuild = nl.builds_ > 0 && watch.max_d2_m2 ? nl.needs_rebuild_for(*watch.max_d2_m2)
                                                         : nl.needs_rebuild(std::as_const(sys).state().view());
  if (!rebuild) return;
  // Every policy.every_builds builds (from the first on), large scenes are renumbered along a
  // space-filling curve before the list is built (docs/performance.md).
  const NeighbourList::ReorderPolicy& policy = nl.reorder_policy();
  if (policy.every_builds > 0 && nl.builds() % policy.every_builds == 0 &&
      sys.state().layout().discs >= policy.min_discs) {
    const auto& r = sys.kernel().discs().radius_m;
    const double r_max = r.empty() ? 0.0 : *std::max_element(r.begin(), r.end());
    sys.reorder_discs(morton_order(std::as_const(sys).state().view(), 2 * r_max + nl.skin_m()));
  }
  const ConstStateView s = std::as_const(sys).state().view();
  sys.replace_pairs(nl.build(s, sys.kernel().discs(), sys.kernel().setup()));  // the build updates the shared positions
}

}  // namespace drumdem
