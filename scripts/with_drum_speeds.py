#!/usr/bin/env python3
"""The distribution of |v - Omega x (r - c)| / (|Omega| R) over the discs of one VTK frame of a drum
run (output.vtk = true): each disc's velocity against the wall's rigid rotation at its place, as a
fraction of the wall speed. The threshold of `with_drum` (src/drum/observables.hpp,
with_drum_speed_fraction) was read from it (docs/scenes.md "Discs moving with the drum").

The frame holds no angular velocity: give the rate after the spin-up (a frame inside the spin-up
would be judged against the wrong wall speed).

    python3 scripts/with_drum_speeds.py FRAME.vtu --rpm 150 [--counter-clockwise] [--threshold 0.005]
"""
import argparse
import math

from vtk_frame import arrays


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("frame")
    ap.add_argument("--rpm", type=float, required=True, help="drum.rotation_rpm (after the spin-up)")
    ap.add_argument("--counter-clockwise", action="store_true", help="drum.clockwise = false")
    ap.add_argument("--threshold", type=float, default=0.005, help="with_drum_speed_fraction (default 0.005)")
    args = ap.parse_args()
    a = arrays(args.frame)
    cx, cy = a["drum_centre_m"][0], a["drum_centre_m"][1]
    radius = a["drum_radius_m"][0]
    omega = 2 * math.pi * args.rpm / 60 * (1 if args.counter_clockwise else -1)
    centre, velocity = a["centre"], a["velocity"]
    n = len(centre) // 3
    rel = []
    for i in range(n):
        rx, ry = centre[3 * i] - cx, centre[3 * i + 1] - cy
        vx, vy = velocity[3 * i], velocity[3 * i + 1]
        rel.append(math.hypot(vx + omega * ry, vy - omega * rx) / (abs(omega) * radius))
    rel.sort()
    below = sum(x < args.threshold for x in rel)
    print(f"{args.frame}: {n} discs, rotations {a['rotations'][0]:.2f}, {args.rpm:g} rpm; "
          f"below {args.threshold:g}: {below} ({below / n:.1%})")
    print("quantiles: " + ", ".join(f"{q:.0%} {rel[min(n - 1, int(q * n))]:.2e}" for q in
                                   (0.01, 0.05, 0.1, 0.25, 0.5, 0.75, 0.9, 0.95, 0.99)))
    edges = [0] + [10 ** (k / 4) for k in range(-20, 1)]  # quarter decades from 1e-5 to 1
    for lo, hi in zip(edges, edges[1:] + [math.inf]):
        count = sum(lo <= x < hi for x in rel)
        print(f"  [{lo:.2e}, {hi:.2e}): {count:5d} {'#' * round(60 * count / n)}")


if __name__ == "__main__":
    main()
