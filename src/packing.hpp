#pragma once
// Overlap-free initial placements of discs, deterministic for a seed on every platform:
// std::mt19937_64's output sequence is fixed by the standard, and uniforms and shuffles are
// derived here from its raw 64-bit words (the standard distributions and std::shuffle are
// implementation-defined). Discs start at rest; Disc::species indexes `species`. The species of
// the discs are shuffled, so disc indices carry no trace of the species order.
//
// Two placements, because they serve different fills:
//  - random sequential addition (RSA), for test and benchmark scenes that must start uniformly
//    random (a granular gas): each disc is tried at uniformly random centres until it overlaps no
//    placed disc. RSA of equal discs jams at an area fraction of about 0.547 (Hinrichsen, Feder &
//    Jøssang 1986, J. Stat. Phys. 44, 793), so fills well below that are placed quickly; denser
//    ones are refused with an InputError after a bounded number of attempts. Every disc keeps at
//    least min_gap_m of clearance from every other disc and from the region's boundary, so a scene
//    starts without contacts even against walls placed on that boundary.
//  - rows, for the drum's fill (docs/scenes.md [fill]: area fraction 0.8, far above RSA's jamming
//    limit): the discs, in shuffled order, side by side in rows from the top of a circle down,
//    from where they fall and settle under gravity.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "src/model.hpp"

namespace drumdem {

// counts[s] discs of species[s] inside the box [x0, x1] x [y0, y1].
std::vector<Disc> random_discs_in_box(const std::vector<Species>& species, const std::vector<std::size_t>& counts,
                                      double x0_m, double y0_m, double x1_m, double y1_m, std::uint64_t seed,
                                      double min_gap_m);

// counts[s] discs of species[s] inside the circle of centre (cx, cy) and radius `radius_m`, each
// disc wholly above the height y_min_m (pass cy - radius or lower for the whole circle).
std::vector<Disc> random_discs_in_circle(const std::vector<Species>& species, const std::vector<std::size_t>& counts,
                                         double cx_m, double cy_m, double radius_m, double y_min_m, std::uint64_t seed,
                                         double min_gap_m);

// counts[s] discs of species[s] in rows inside the circle of radius `radius_m` about the origin,
// from its top down: rows 2 r_max + gap apart (gap = 0.02 r_max, also kept from the circle), each
// row filled left to right with that gap between neighbours, a smaller disc at a random height
// inside its row. Returns the discs that fit, in order: fewer than asked when the circle is full.
std::vector<Disc> discs_in_rows_in_circle(const std::vector<Species>& species, const std::vector<std::size_t>& counts,
                                          double radius_m, std::uint64_t seed);

// The discs of counts[] that `placed` lacks (those discs_in_rows_in_circle found no row for),
// added by random sequential addition into the holes between them inside the circle of radius
// `radius_m` about the origin, with the rows' gap (0.02 r_max) to every disc and to the circle;
// largest first, up to 2e6 tries a disc, from `seed`. Returns `placed` with those that found room
// appended: fewer than asked if some found none. A fill the rows hold is never passed here, so
// its placement stays as it was; one that the rows miss by a few discs (5,566 of 5,569 at rb/rs =
// 2, fill.seed 3) fits.
std::vector<Disc> add_discs_in_holes(std::vector<Disc> placed, const std::vector<Species>& species,
                                     const std::vector<std::size_t>& counts, double radius_m, std::uint64_t seed);

// Area of the circular segment of height h (0 <= h <= 2 r) of a circle of radius r.
double circular_segment_area_m2(double radius_m, double height_m);

}  // namespace drumdem
