#!/usr/bin/env python3
"""How often mean ± 2 s.e. of a short correlated window covers the true mean, with summary.json's
estimator (src/drum/block_average.cpp: the larger of block averaging's error and the naive one
widened by sqrt((1 + phi)/(1 - phi)), phi = (n r + 1)/(n - 3) in [0, 0.95]), on simulated
stationary AR(1) windows (docs/verification.md, "Error bars of time averages").

    python3 scripts/window_coverage.py [--samples 21] [--windows 3000] [--seed 1]

Prints, per phi, the fraction of windows whose mean lies within two of its errors of 0, and its
binomial error.
"""
import argparse
import math
import random


def estimate(x):
    """The window's mean and its standard error, as block_average() computes them."""
    n, m = len(x), sum(x) / len(x)
    levels, y = [], list(x)
    while len(y) >= 2:  # Flyvbjerg & Petersen's levels: (blocks, naive error, its error)
        k = len(y)
        s = math.sqrt(sum((v - m) ** 2 for v in y) / k / (k - 1))
        levels.append((k, s, s / math.sqrt(2 * (k - 1))))
        y = [0.5 * (y[2 * i] + y[2 * i + 1]) for i in range(k // 2)]
    considered = 1
    while considered < len(levels) and levels[considered][0] >= 4:
        considered += 1
    chosen = considered - 1
    for b in range(considered):
        if not any(levels[c][1] - levels[c][2] > levels[b][1] + levels[b][2] for c in range(b + 1, considered)):
            chosen = b
            break
    c0 = sum((v - m) ** 2 for v in x)
    r = sum((x[i] - m) * (x[i + 1] - m) for i in range(n - 1)) / c0
    phi = (n * r + 1) / (n - 3) if n >= 8 else r
    lag1 = min(max(phi, 0.0), 0.95)
    return m, max(levels[chosen][1], levels[0][1] * math.sqrt((1 + lag1) / (1 - lag1)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--samples", type=int, default=21)
    ap.add_argument("--windows", type=int, default=3000)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    print(f"| φ | coverage of mean ± 2 s.e. ({args.samples} samples, {args.windows} windows) |")
    print("| --- | --- |")
    for phi in (0.0, 0.4, 0.6, 0.7, 0.8):
        hits = 0
        for _ in range(args.windows):
            v, x = rng.gauss(0, 1 / math.sqrt(1 - phi * phi)), []  # a stationary start
            for _ in range(args.samples):
                v = phi * v + rng.gauss(0, 1)
                x.append(v)
            m, se = estimate(x)
            hits += abs(m) <= 2 * se
        p = hits / args.windows
        print(f"| {phi:g} | {p:.3f} ± {math.sqrt(p * (1 - p) / args.windows):.3f} |")


if __name__ == "__main__":
    main()
