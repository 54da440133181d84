#pragma once
// A picture of one moment of a drum run: the discs to scale, each a filled circle in its species
// colour, the drum wall, a triangle outside the wall pointing at the material point of the wall
// that started at angle 0 (+x, counter-clockwise positive, so it turns with the drum), and a
// caption with t, rotations, the disc count per species and a legend. Physical +y is up.
#include <string>

#include "src/output/frame.hpp"

namespace drumdem::output {

// Where the snapshot puts things, so callers (and tests) can map metres to pixels.
struct SnapshotLayout {
  int width_px = 0, height_px = 0;
  double scale_px_per_m = 0;                // the same in x and y: discs stay round
  double centre_x_px = 0, centre_y_px = 0;  // the drum centre in the image
  double drum_cx_m = 0, drum_cy_m = 0;
  double font_px = 0;

  double to_x_px(double x_m) const { return centre_x_px + scale_px_per_m * (x_m - drum_cx_m); }
  double to_y_px(double y_m) const { return centre_y_px - scale_px_per_m * (y_m - drum_cy_m); }
};

// The layout write_snapshot_png uses for this frame and width (>= 200 px).
SnapshotLayout snapshot_layout(const Frame& f, int width_px = 900);

// Draws the frame into a PNG at `path`, written to a temporary file and renamed (atomic).
// Throws std::invalid_argument for an inconsistent Frame or a colour that is not "#rrggbb",
// std::runtime_error if cairo cannot write the file.
void write_snapshot_png(const std::string& path, const Frame& f, int width_px = 900);

}  // namespace drumdem::output
