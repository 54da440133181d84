#pragma once
// What a writer sees of one moment of a drum run: read-only views, SI units. Writers never
// reach back into the System (DESIGN.md: observers read Discs between steps, never write).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace drumdem::output {

struct SpeciesStyle {
  std::string name;
  std::string colour;  // "#rrggbb"
};

struct Frame {
  double t_s = 0;
  double rotations = 0;  // drum turns since spin-up began
  double drum_cx_m = 0, drum_cy_m = 0, drum_radius_m = 0.1;
  double drum_angle_rad = 0;  // wall angle since start (for a marker on the wall)
  std::span<const double> x_m, y_m, vx_m_s, vy_m_s, spin_rad_s, radius_m;
  std::span<const std::uint32_t> species;
  std::vector<SpeciesStyle> styles;  // indexed by species
};

}  // namespace drumdem::output
