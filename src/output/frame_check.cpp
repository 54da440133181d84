#include "src/output/frame_check.hpp"

#include <stdexcept>
#include <string>

namespace drumdem::output {
namespace {

void require_length(std::size_t actual, std::size_t n, const char* name) {
  if (actual != n)
    throw std::invalid_argument(std::string("Frame.") + name + " has " + std::to_string(actual) +
                                " entries, Frame.x_m has " + std::to_string(n));
}

}  // namespace

std::size_t check_frame_geometry(const Frame& f) {
  const std::size_t n = f.x_m.size();
  require_length(f.y_m.size(), n, "y_m");
  require_length(f.radius_m.size(), n, "radius_m");
  require_length(f.species.size(), n, "species");
  for (const std::uint32_t s : f.species)
    if (s >= f.styles.size())
      throw std::invalid_argument("Frame.species holds " + std::to_string(s) + " but Frame.styles has only " +
                                  std::to_string(f.styles.size()) + " entries");
  if (!(f.drum_radius_m > 0)) throw std::invalid_argument("Frame.drum_radius_m must be > 0");
  return n;
}

std::size_t check_frame_complete(const Frame& f) {
  const std::size_t n = check_frame_geometry(f);
  require_length(f.vx_m_s.size(), n, "vx_m_s");
  require_length(f.vy_m_s.size(), n, "vy_m_s");
  require_length(f.spin_rad_s.size(), n, "spin_rad_s");
  return n;
}

}  // namespace drumdem::output
