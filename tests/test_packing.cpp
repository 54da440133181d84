// The drum's initial rows (src/packing.hpp discs_in_rows_in_circle) and the holes that take the
// rows' last few discs where the rows fall short (add_discs_in_holes, through the drum's
// initial_placement): the phase diagram's rb/rs = 2 scene with fill.seed 3 (5,569 discs; the rows
// hold 5,566) fills overlap-free, and a fill that the rows hold (fill.seed 2) is placed as the rows
// place it, disc for disc.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "src/drum/drum_setup.hpp"
#include "src/drum/scene_io.hpp"
#include "src/packing.hpp"

namespace drumdem::drum {
namespace {

Scene rb_over_rs_2(int seed) {
  return load_scene("",
                    {"species[0].radius_m=0.0015", "species[1].radius_m=0.00075", "fill.seed=" + std::to_string(seed)});
}

std::vector<Species> species_of(const Scene& s) {
  std::vector<Species> v;
  for (const SpeciesSpec& sp : s.species) v.push_back(Species{sp.name, sp.radius_m, sp.density_kg_m3, 0});
  return v;
}

// Every disc inside the circle with the rows' gap, no two closer than their radii and the gap.
void expect_overlap_free(const std::vector<Disc>& d, const std::vector<Species>& sp, double radius_m) {
  const double gap = 0.02 * std::max(sp[0].radius_m, sp[1].radius_m), big_r = radius_m - gap;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double r = sp[d[i].species].radius_m;
    ASSERT_LE(std::hypot(d[i].x_m, d[i].y_m), big_r - r + 1e-12) << "disc " << i << " outside the circle";
    for (std::size_t j = i + 1; j < d.size(); ++j) {
      const double reach = r + sp[d[j].species].radius_m;
      ASSERT_GE(std::hypot(d[i].x_m - d[j].x_m, d[i].y_m - d[j].y_m), reach) << "discs " << i << " and " << j;
    }
  }
}

TEST(Packing, RowsThatFallShortByAFewDiscsFillTheHolesBetweenThem) {
  const Scene s = rb_over_rs_2(3);
  const std::vector<std::size_t> counts = disc_counts(s);
  const std::vector<Species> sp = species_of(s);
  const std::vector<Disc> rows = discs_in_rows_in_circle(sp, counts, drum_radius_m(s), s.fill.seed);
  ASSERT_EQ(counts[0] + counts[1], 5569u);
  ASSERT_EQ(rows.size(), 5566u);  // the case that made the fill fail
  const std::vector<Disc> all = initial_placement(s, counts);
  ASSERT_EQ(all.size(), 5569u);
  for (std::size_t k = 0; k < 2; ++k) {
    std::size_t n = 0;
    for (const Disc& d : all) n += d.species == k;
    EXPECT_EQ(n, counts[k]) << "species " << k;
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {  // the rows' discs where the rows put them
    EXPECT_EQ(all[i].x_m, rows[i].x_m);
    EXPECT_EQ(all[i].y_m, rows[i].y_m);
  }
  expect_overlap_free(all, sp, drum_radius_m(s));
}

TEST(Packing, AFillTheRowsHoldIsPlacedAsTheRowsPlaceIt) {
  const Scene s = rb_over_rs_2(2);
  const std::vector<std::size_t> counts = disc_counts(s);
  const std::vector<Disc> rows = discs_in_rows_in_circle(species_of(s), counts, drum_radius_m(s), s.fill.seed);
  const std::vector<Disc> all = initial_placement(s, counts);
  ASSERT_EQ(rows.size(), counts[0] + counts[1]);
  ASSERT_EQ(all.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(all[i].x_m, rows[i].x_m);
    EXPECT_EQ(all[i].y_m, rows[i].y_m);
    EXPECT_EQ(all[i].species, rows[i].species);
  }
}

}  // namespace
}  // namespace drumdem::drum
