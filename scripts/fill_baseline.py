#!/usr/bin/env python3
"""How far a settled fill's chi (the run's `chi_baseline_mixed_fill`, docs/model.md) is from 0 by
chance, and how much of it a run keeps.

Frames: for each VTK frame (the first frame of a run with output.vtk = true is the settled fill,
before the drum turns) its chi, h_b, h_s and the spread of chi over random relabellings of its
discs (the species labels shuffled over the settled centres, the counts kept): the chi that a fill
with no segregation at all shows by the luck of which disc went where. Species 0 is b, 1 is s, as
in src/drum/observables.cpp.

--runs: for finished run folders (summary.json), each run's baseline against its final chi, and
their correlation over the runs (Pearson's r): a run that remembers its fill gives r > 0.

    python3 scripts/fill_baseline.py RUN1/vtk/frame_000000.vtu ... [--shuffles 2000]
    python3 scripts/fill_baseline.py --runs POINT1 POINT2 ...
"""
import argparse
import json
import math
import random
import statistics as st
from pathlib import Path

from sweep_table import chi
from vtk_frame import arrays


def frame_report(path, shuffles, seed):
    a = arrays(path)
    cx, cy = a["drum_centre_m"][0], a["drum_centre_m"][1]
    radius = a["drum_radius_m"][0]
    centre, species = a["centre"], [int(s) for s in a["species"]]
    z = [radius - math.hypot(centre[3 * i] - cx, centre[3 * i + 1] - cy) for i in range(len(species))]
    n_b = sum(1 for s in species if s == 0)
    if n_b == 0 or n_b == len(species):
        raise SystemExit(f"{path}: needs discs of species 0 and 1")
    total = sum(z)

    def chi_of(labels):
        sum_b = sum(zi for zi, s in zip(z, labels) if s == 0)
        return chi(sum_b / n_b, (total - sum_b) / (len(z) - n_b))

    rng, labels, shuffled = random.Random(seed), list(species), []
    for _ in range(shuffles):
        rng.shuffle(labels)
        shuffled.append(chi_of(labels))
    c = chi_of(species)
    sd = st.stdev(shuffled)
    sum_b = sum(zi for zi, s in zip(z, species) if s == 0)
    # The wall keeps a big disc's centre r_b - r_s further off than a small one's: in a perfectly
    # mixed bed only the discs on the wall (centre within 5 % of its radius of contact) feel it.
    radii = a["radius"]
    r_b = next(r for r, s in zip(radii, species) if s == 0)
    r_s = next(r for r, s in zip(radii, species) if s == 1)
    on_wall = sum(1 for zi, r in zip(z, radii) if zi < 1.05 * r)
    exclusion = on_wall / len(z) * (r_b - r_s) / (total / len(z))
    print(f"{path}: rotations {a['rotations'][0]:g}, {n_b} + {len(z) - n_b} discs; chi {c:+.4f} "
          f"(h_b {1e3 * sum_b / n_b:.2f} mm, h_s {1e3 * (total - sum_b) / (len(z) - n_b):.2f} mm); "
          f"over {shuffles} relabellings: mean {st.mean(shuffled):+.4f}, sd {sd:.4f}; "
          f"this frame at {c / sd:+.2f} sd; {on_wall} discs on the wall ({on_wall / len(z):.1%}): "
          f"the wall's exclusion alone gives a mixed bed chi of about {exclusion:+.4f}")


def runs_report(folders):
    rows = []
    for f in folders:
        s = json.loads((Path(f) / "summary.json").read_text())
        rows.append((s["chi_baseline_mixed_fill"], s["chi"]["mean"], s["rotations"], f))
    print("| baseline χ (settled fill) | χ at the end | rotations | run |")
    print("| --- | --- | --- | --- |")
    for b, c, r, f in rows:
        print(f"| {b:+.4f} | {c:.4f} | {r:g} | {f} |")
    base, final = [r[0] for r in rows], [r[1] for r in rows]
    if len(rows) >= 3:
        r = st.correlation(base, final)
        slope = r * st.stdev(final) / st.stdev(base)
        print(f"\nbaselines: mean {st.mean(base):+.4f}, sd {st.stdev(base):.4f}, standard error "
              f"{st.stdev(base) / math.sqrt(len(base)):.4f}; final chi sd {st.stdev(final):.4f}; "
              f"correlation r = {r:.2f} over {len(rows)} runs, slope d(chi)/d(baseline) = {slope:.2f}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("frames", nargs="*", help="VTK frames (.vtu)")
    ap.add_argument("--shuffles", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=1, help="of the relabellings")
    ap.add_argument("--runs", nargs="+", default=[], help="finished run folders with a summary.json")
    args = ap.parse_args()
    if not args.frames and not args.runs:
        ap.error("give VTK frames, --runs folders, or both")
    for f in args.frames:
        frame_report(f, args.shuffles, args.seed)
    if args.runs:
        runs_report(args.runs)


if __name__ == "__main__":
    main()
