#include "src/disc_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace drumdem {
namespace {

// Spreads the low 16 bits of v to the even bit positions (the usual "part by 1" bit trick).
std::uint32_t part_by_1(std::uint32_t v) {
  v &= 0x0000ffffu;
  v = (v | (v << 8)) & 0x00ff00ffu;
  v = (v | (v << 4)) & 0x0f0f0f0fu;
  v = (v | (v << 2)) & 0x33333333u;
  v = (v | (v << 1)) & 0x55555555u;
  return v;
}

}  // namespace

std::vector<std::uint32_t> morton_order(ConstStateView s, double cell_m) {
  const std::size_t n = s.layout.discs;
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  if (n == 0) return order;
  const auto [x0, x1] = std::minmax_element(s.x().begin(), s.x().end());
  const auto [y0, y1] = std::minmax_element(s.y().begin(), s.y().end());
  // 16 bits per axis: at most 65,536 cells along each side; coarser cells for a larger box
  const double extent = std::max(*x1 - *x0, *y1 - *y0);
  const double cell = std::max(cell_m, extent / 65535.0);
  std::vector<std::uint32_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto cx = static_cast<std::uint32_t>(std::clamp((s.x()[i] - *x0) / cell, 0.0, 65535.0));
    const auto cy = static_cast<std::uint32_t>(std::clamp((s.y()[i] - *y0) / cell, 0.0, 65535.0));
    key[i] = part_by_1(cx) | (part_by_1(cy) << 1);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  return order;
}

}  // namespace drumdem
