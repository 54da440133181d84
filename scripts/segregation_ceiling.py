#!/usr/bin/env python3
"""How far from the wall a bed's discs can be, and so how large chi can get in it.

For the discs of a run's checkpoint.bin (scripts/checkpoint_frame.py), h_i = R - |r_i - c| (the
distance of a disc's centre from the wall, as src/drum/observables.cpp measures h_p):

* the bed's mean h, weighted by disc area: sum(a_i h_i) / sum(a_i), with a_i = pi r_i^2. For a
  mixture of equal volumes this is (h_b + h_s) / 2 whatever the segregation, since each species'
  h_p is its discs' mean and all discs of a species have one area; it is fixed by how thick and
  how dense the bed is, not by who sits where;
* the perfectly segregated bed on the same sites: the discs' area sorted by h, the species s given
  the share of area nearest the wall (its own area share, a disc on the boundary split), b the
  rest; h_b and h_s are the area-weighted mean h over each share, and chi_max their chi (for equal
  radii, the D-type system, this is exactly the best relabelling of the discs on their sites; for
  unequal radii it keeps the mixed bed's area profile, which sorting the discs would change, so it
  is an estimate there, not a strict bound). chi_min is the same with b nearest the wall
  (complete reverse segregation).

--profile MM prints the bed's radial profile in bins of MM from the wall: the disc area whose
centres fall in a bin over the bin's area (a crystal's layers show as alternating full and empty
bins, a value over 1 included, since a disc's area is booked at its centre) and b's share of it.

Given the study's h_b, h_s (--study HB,HS in mm), its bed mean (h_b + h_s) / 2, which assumes the
study's mixture is of equal volumes too (printed only when this bed's is), is set beside this bed's, and its h_b beside the ceiling h_b of this bed.

    python3 scripts/segregation_ceiling.py RUN/checkpoint.bin [--study 31.89,11.24] [--profile 2]
"""
import argparse
import math
import statistics as st

from checkpoint_frame import distances_from_wall, read
from sweep_table import chi


def share_means(order, area, h, outer_area):
    """Area-weighted mean h of the first `outer_area` of area along `order`, and of the rest."""
    sums, areas, left = [0.0, 0.0], [0.0, 0.0], outer_area
    for i in order:
        take = min(area[i], max(left, 0.0))
        left -= take
        sums[0] += take * h[i]
        areas[0] += take
        sums[1] += (area[i] - take) * h[i]
        areas[1] += area[i] - take
    return sums[0] / areas[0], sums[1] / areas[1]


def profile(h, area, species, radius, bin_m):
    """Rows (from, to [m], area fraction, b's share) of the bins out to the deepest disc."""
    n = int(max(h) / bin_m) + 1
    disc, b = [0.0] * n, [0.0] * n
    for z, a, s in zip(h, area, species):
        k = int(max(z, 0.0) / bin_m)
        disc[k] += a
        b[k] += a if s == 0 else 0.0
    rows = []
    for k in range(n):
        outer, inner = radius - k * bin_m, max(radius - (k + 1) * bin_m, 0.0)
        rows.append((k * bin_m, (k + 1) * bin_m, disc[k] / (math.pi * (outer**2 - inner**2)),
                     b[k] / disc[k] if disc[k] else float("nan")))
    return rows


def report(path, study, bin_m=None):
    f = read(path)
    radius = f["scene"]["drum"]["diameter_m"] / 2
    h = distances_from_wall(f)
    area = [math.pi * r * r for r in f["radius"]]
    by_species = [[i for i, s in enumerate(f["species"]) if s == k] for k in (0, 1)]
    if not all(by_species):
        raise SystemExit(f"{path}: needs discs of species 0 (b) and 1 (s)")
    h_b, h_s = (st.fmean(h[i] for i in idx) for idx in by_species)
    area_s = sum(area[i] for i in by_species[1])
    area_b = sum(area[i] for i in by_species[0])
    bed_mean = sum(a * z for a, z in zip(area, h)) / sum(area)
    nearest_wall = sorted(range(len(h)), key=lambda i: h[i])
    seg_s, seg_b = share_means(nearest_wall, area, h, area_s)
    rev_b, rev_s = share_means(nearest_wall, area, h, area_b)
    mm = 1e3
    print(f"{path}: {f['scene'].get('name', '?')}, t = {f['t_s']:.3f} s, {len(h)} discs "
          f"({len(by_species[0])} b + {len(by_species[1])} s), area shares b {area_b / (area_b + area_s):.3f}")
    print(f"  as it is:          h_b {h_b * mm:6.2f} mm, h_s {h_s * mm:6.2f} mm, chi {chi(h_b, h_s):+.3f}")
    print(f"  bed mean h (area-weighted) {bed_mean * mm:.2f} mm; the deepest disc {max(h) * mm:.2f} mm from the wall")
    print(f"  fully segregated:  h_b {seg_b * mm:6.2f} mm, h_s {seg_s * mm:6.2f} mm, chi_max {chi(seg_b, seg_s):+.3f}")
    print(f"  fully reversed:    h_b {rev_b * mm:6.2f} mm, h_s {rev_s * mm:6.2f} mm, chi_min {chi(rev_b, rev_s):+.3f}")
    if bin_m:
        print(f"  profile (distance from the wall [mm]: area fraction, b's share of the area):")
        for lo, hi, fraction, share in profile(h, area, f["species"], radius, bin_m):
            print(f"    {lo * mm:5.1f}-{hi * mm:5.1f}: {fraction:5.2f}  {share:4.2f}")
    if study:
        sb, ss = study
        equal_volumes = abs(area_b - area_s) < 0.01 * (area_b + area_s)  # counts are whole numbers
        mean_note = f"bed mean (h_b + h_s)/2 {(sb + ss) / 2:.2f} mm" if equal_volumes else "(not equal volumes)"
        print(f"  the study:         h_b {sb:6.2f} mm, h_s {ss:6.2f} mm, chi {chi(sb, ss):+.3f}; {mean_note}; "
              f"its h_b is {sb - seg_b * mm:+.2f} mm from this bed's ceiling")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("checkpoints", nargs="+", help="checkpoint.bin files of drum runs")
    p.add_argument("--study", help="the study's h_b,h_s in mm, e.g. 31.89,11.24")
    p.add_argument("--profile", type=float, metavar="MM", help="print the radial profile in bins of MM")
    a = p.parse_args()
    study = tuple(float(v) for v in a.study.split(",")) if a.study else None
    for path in a.checkpoints:
        report(path, study, a.profile * 1e-3 if a.profile else None)


if __name__ == "__main__":
    main()
