#include "src/output/snapshot_png.hpp"

#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "src/output/atomic_output.hpp"
#include "src/output/frame_check.hpp"

namespace drumdem::output {
namespace {

struct Rgb {
  double r, g, b;
};

const Rgb kBackground{1.0, 1.0, 1.0};
const Rgb kInterior{0.97, 0.97, 0.95};
const Rgb kWall{0.25, 0.25, 0.25};
const Rgb kMarker{0.84, 0.15, 0.16};
const Rgb kText{0.1, 0.1, 0.1};

Rgb parse_colour(const std::string& hex) {
  const bool ok = hex.size() == 7 && hex[0] == '#' &&
                  std::all_of(hex.begin() + 1, hex.end(), [](unsigned char c) { return std::isxdigit(c) != 0; });
  if (!ok) throw std::invalid_argument("species colour \"" + hex + "\" is not of the form #rrggbb");
  const auto channel = [&](int k) { return std::stoi(hex.substr(1 + 2 * k, 2), nullptr, 16) / 255.0; };
  return {channel(0), channel(1), channel(2)};
}

void set_colour(cairo_t* cr, Rgb c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }
Rgb darker(Rgb c) { return {0.6 * c.r, 0.6 * c.g, 0.6 * c.b}; }

double wall_width_px(const SnapshotLayout& L) { return std::max(2.0, 0.01 * L.width_px); }
double caption_line_px(const SnapshotLayout& L) { return 1.6 * L.font_px; }

using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

void draw_drum_interior(cairo_t* cr, const SnapshotLayout& L, double radius_m) {
  set_colour(cr, kInterior);
  cairo_arc(cr, L.centre_x_px, L.centre_y_px, radius_m * L.scale_px_per_m, 0, 2 * std::numbers::pi);
  cairo_fill(cr);
}

void draw_discs(cairo_t* cr, const SnapshotLayout& L, const Frame& f, const std::vector<Rgb>& colours) {
  for (std::size_t i = 0; i < f.x_m.size(); ++i) {
    const double r_px = f.radius_m[i] * L.scale_px_per_m;
    const Rgb c = colours[f.species[i]];
    cairo_new_sub_path(cr);
    cairo_arc(cr, L.to_x_px(f.x_m[i]), L.to_y_px(f.y_m[i]), r_px, 0, 2 * std::numbers::pi);
    set_colour(cr, c);
    cairo_fill_preserve(cr);
    set_colour(cr, darker(c));
    cairo_set_line_width(cr, std::min(1.0, 0.2 * r_px));
    cairo_stroke(cr);
  }
}

// The wall as a ring whose inner edge is the contact surface r = R.
void draw_wall(cairo_t* cr, const SnapshotLayout& L, double radius_m) {
  const double w = wall_width_px(L);
  set_colour(cr, kWall);
  cairo_set_line_width(cr, w);
  cairo_new_sub_path(cr);
  cairo_arc(cr, L.centre_x_px, L.centre_y_px, radius_m * L.scale_px_per_m + 0.5 * w, 0, 2 * std::numbers::pi);
  cairo_stroke(cr);
}

// A triangle just outside the wall, its tip on the wall at the drum angle.
void draw_angle_marker(cairo_t* cr, const SnapshotLayout& L, double radius_m, double angle_rad) {
  const double w = wall_width_px(L);
  const double tip = radius_m * L.scale_px_per_m + w, length = 2.6 * w, half_base = 1.2 * w;
  const double ux = std::cos(angle_rad), uy = -std::sin(angle_rad);  // radial, image y down
  const double px = -uy, py = ux;                                    // tangential
  const double bx = L.centre_x_px + (tip + length) * ux, by = L.centre_y_px + (tip + length) * uy;
  cairo_move_to(cr, L.centre_x_px + tip * ux, L.centre_y_px + tip * uy);
  cairo_line_to(cr, bx + half_base * px, by + half_base * py);
  cairo_line_to(cr, bx - half_base * px, by - half_base * py);
  cairo_close_path(cr);
  set_colour(cr, kMarker);
  cairo_fill(cr);
}

std::vector<std::size_t> count_per_species(const Frame& f) {
  std::vector<std::size_t> counts(f.styles.size(), 0);
  for (const std::uint32_t s : f.species) ++counts[s];
  return counts;
}

void draw_caption(cairo_t* cr, const SnapshotLayout& L, const Frame& f, const std::vector<Rgb>& colours) {
  const double line = caption_line_px(L);
  const double x0 = 0.04 * L.width_px;
  double y = L.height_px - 0.6 * line - line;  // baseline of the first of two lines
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, L.font_px);

  char text[160];
  std::snprintf(text, sizeof text, "t = %.4f s    rotations = %.3f    discs = %zu", f.t_s, f.rotations, f.x_m.size());
  set_colour(cr, kText);
  cairo_move_to(cr, x0, y);
  cairo_show_text(cr, text);

  y += line;
  double x = x0;
  const auto counts = count_per_species(f);
  for (std::size_t s = 0; s < f.styles.size(); ++s) {
    const double swatch = 0.45 * L.font_px;
    cairo_new_sub_path(cr);
    cairo_arc(cr, x + swatch, y - 0.35 * L.font_px, swatch, 0, 2 * std::numbers::pi);
    set_colour(cr, colours[s]);
    cairo_fill(cr);
    std::snprintf(text, sizeof text, "%s: %zu", f.styles[s].name.c_str(), counts[s]);
    set_colour(cr, kText);
    cairo_move_to(cr, x + 2.6 * swatch, y);
    cairo_show_text(cr, text);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, text, &ext);
    x += 2.6 * swatch + ext.x_advance + 1.5 * L.font_px;
  }
  // the marker's key, in its own colour, after the species
  set_colour(cr, kMarker);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, "triangle: drum angle");
}

}  // namespace

SnapshotLayout snapshot_layout(const Frame& f, int width_px) {
  if (width_px < 200) throw std::invalid_argument("snapshot width_px must be >= 200, got " + std::to_string(width_px));
  if (!(f.drum_radius_m > 0)) throw std::invalid_argument("Frame.drum_radius_m must be > 0");
  SnapshotLayout L;
  L.width_px = width_px;
  L.font_px = width_px / 50.0;
  const double margin = 0.045 * width_px;  // room for the wall and the angle marker
  const double drum_px = width_px - 2 * margin;
  L.scale_px_per_m = drum_px / (2 * f.drum_radius_m);
  L.centre_x_px = 0.5 * width_px;
  L.centre_y_px = margin + 0.5 * drum_px;
  L.drum_cx_m = f.drum_cx_m;
  L.drum_cy_m = f.drum_cy_m;
  L.height_px = static_cast<int>(std::ceil(2 * margin + drum_px + 2.6 * caption_line_px(L)));
  return L;
}

void write_snapshot_png(const std::string& path, const Frame& f, int width_px) {
  check_frame_geometry(f);
  std::vector<Rgb> colours;
  for (const auto& s : f.styles) colours.push_back(parse_colour(s.colour));
  const SnapshotLayout L = snapshot_layout(f, width_px);

  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, L.width_px, L.height_px), cairo_surface_destroy);
  Context cr(cairo_create(surface.get()), cairo_destroy);
  set_colour(cr.get(), kBackground);
  cairo_paint(cr.get());
  draw_drum_interior(cr.get(), L, f.drum_radius_m);
  draw_discs(cr.get(), L, f, colours);
  draw_wall(cr.get(), L, f.drum_radius_m);
  draw_angle_marker(cr.get(), L, f.drum_radius_m, f.drum_angle_rad);
  draw_caption(cr.get(), L, f, colours);
  if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cairo drawing failed: ") + cairo_status_to_string(cairo_status(cr.get())));

  AtomicTarget target(path);
  const cairo_status_t st = cairo_surface_write_to_png(surface.get(), target.temporary_path().c_str());
  if (st != CAIRO_STATUS_SUCCESS) fail_output(path, std::string("cairo: ") + cairo_status_to_string(st));  // exit 4
  target.commit();
}

}  // namespace drumdem::output
