#pragma once
// Frames for ParaView: one VTK XML UnstructuredGrid (.vtu) per frame and a .pvd collection that
// lists them with their times.
//
// A .vtu holds the discs as points (centre, z = 0) with one VTK_VERTEX cell each, and point data
//   radius   [m]    Float64          species  [-]   Int32 (index into Frame.styles)
//   velocity [m/s]  Float64 x 3      spin     [rad/s] Float64 (about +z, the drum axis)
// plus field data TimeValue [s] (ParaView's time key), rotations, drum_angle_rad, drum_radius_m,
// drum_centre_m (3). ASCII, numbers written in shortest round-trip form.
// In ParaView: open the .pvd, apply the "Glyph" filter (Sphere, Scale Array = radius, factor 2),
// or show points as "Point Gaussian" with "Scale By Array" = radius.
#include <string>
#include <vector>

#include "src/output/frame.hpp"

namespace drumdem::output {

// Writes the frame as a .vtu at `path` (atomic: temporary file + rename).
// Throws std::invalid_argument for an inconsistent Frame, std::runtime_error on I/O failure.
void write_vtu(const std::string& path, const Frame& f);

// "frame_000042.vtu": the name a run gives its n-th frame (zero-padded so they sort).
std::string vtu_frame_name(std::size_t index, const std::string& prefix = "frame_");

// The .pvd collection index. The file is written at construction (an empty, valid collection) and
// rewritten atomically after each add(), so it is valid at every moment of a run. A new PvdIndex
// on an existing path starts a new collection (it does not read the old one).
class PvdIndex {
 public:
  explicit PvdIndex(std::string path);
  // One more data set at time t_s; `vtu_relative_name` is relative to the .pvd's directory.
  void add(double t_s, const std::string& vtu_relative_name);
  std::size_t size() const { return entries_.size(); }
  const std::string& path() const { return path_; }

 private:
  struct Entry {
    double t_s;
    std::string file;
  };
  void rewrite() const;
  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace drumdem::output
