#!/usr/bin/env python3
"""ctest SweepTableScript.PairedDifferences: scripts/sweep_table.py --paired on a made-up report of
three settings x two fills, whose differences and pooled error are worked out by hand below."""
import json
import os
import subprocess
import sys
import tempfile

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "sweep_table.py")

# chi and h_b, h_s [m] per (variant, seed); C's seed 4 has no baseline run
RUNS = {("default", 1): (0.20, 0.020, 0.016), ("default", 2): (0.21, 0.021, 0.016), ("default", 3): (0.22, 0.022, 0.016),
        ("A", 1): (0.25, 0.022, 0.015), ("A", 2): (0.24, 0.022, 0.016),
        ("B", 1): (0.19, 0.020, 0.016), ("B", 2): (0.22, 0.021, 0.016), ("B", 3): (0.22, 0.022, 0.016),
        ("C", 1): (0.30, 0.020, 0.016), ("C", 4): (0.50, 0.020, 0.016)}

def main():
    with tempfile.TemporaryDirectory() as d:
        points = []
        for k, ((variant, seed), (chi, hb, hs)) in enumerate(sorted(RUNS.items())):
            folder = f"points/{k}-{variant}-{seed}"
            os.makedirs(os.path.join(d, folder))
            with open(os.path.join(d, folder, "summary.json"), "w") as f:
                json.dump({"species": ["big", "small"]}, f)
            points.append({"folder": folder, "status": "finished", "rotations": 100,
                           "values": {"fill.seed": seed, "variant": variant},
                           "chi": {"mean": chi, "standard_error": 0.002},
                           "h_m": {"big": {"mean": hb}, "small": {"mean": hs}}})
        with open(os.path.join(d, "sweep.json"), "w") as f:
            json.dump({"name": "made-up", "set": [], "points": points}, f)
        def paired(*more):
            return subprocess.run([sys.executable, SCRIPT, os.path.join(d, "sweep.json"), "--paired", "variant=default",
                                   *more], capture_output=True, text=True, check=True).stdout
        out = paired()
        one_fill = paired("--where", "fill.seed=1")  # one fill a row: nothing to pool, no error shown
    if "| variant = A | 1 | +0.050 | +0.050 | — |" not in one_fill or "no error can be pooled" not in one_fill:
        sys.exit("sweep_table.py --paired with one fill a row printed\n" + one_fill)
    # A: differences +0.05, +0.03 (mean +0.04, deviations 0.01); B: -0.01, +0.01, 0 (mean 0); C: +0.10
    # (seed 1 alone: n = 1, no degree of freedom). Pooled over 1 + 2 + 0 = 3 degrees of freedom:
    # s = sqrt(4 x 0.01^2 / 3) = 0.01155; A's error s/sqrt(2) = 0.0082, B's s/sqrt(3) = 0.0067, C's s.
    # h_b: A +2, +1 mm, the rest 0: s = sqrt(2 x 0.5^2 / 3) = 0.408, A's error 0.29; h_s: A -1, 0 mm, the same.
    expected = ["| variant = A | 2 | +0.050, +0.030 | +0.040 ± 0.008 | +4.9 | +1.50 ± 0.29 | -0.50 ± 0.29 |",
                "| variant = B | 3 | -0.010, +0.010, +0.000 | +0.000 ± 0.007 | +0.0 | +0.00 ± 0.24 | +0.00 ± 0.24 |",
                "| variant = C | 1 | +0.100 | +0.100 ± 0.012 | +8.7 | +0.00 ± 0.41 | +0.00 ± 0.41 |",
                "(3 degrees of freedom): s = 0.0115 in χ, 0.408 mm in h_b, 0.408 mm in h_s",
                "variant = C: fill.seed = 4 without a baseline run, left out"]
    missing = [e for e in expected if e not in out]
    if missing:
        sys.exit("sweep_table.py --paired printed\n" + out + "\nwithout\n" + "\n".join(missing))
    if "variant = default |" in out:
        sys.exit("the baseline row is in its own table:\n" + out)
    print("sweep_table.py --paired: the differences and their pooled error as worked out by hand")


if __name__ == "__main__":
    main()
