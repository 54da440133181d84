#!/usr/bin/env python3
"""ctest SweepTableScript.PairedDifferences: scripts/sweep_table.py --paired on a made-up report of
three settings x two fills, whose differences and pooled error are worked out by hand below."""
import json
import os
import subprocess
import sys
import tempfile

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "sweep_table.py")

# chi and h_b, h_s [m] per (variant, seed)
RUNS = {("default", 1): (0.20, 0.020, 0.016), ("default", 2): (0.21, 0.021, 0.016),
        ("A", 1): (0.25, 0.022, 0.015), ("A", 2): (0.24, 0.022, 0.016),
        ("B", 1): (0.19, 0.020, 0.016), ("B", 2): (0.22, 0.021, 0.016)}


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
        out = subprocess.run([sys.executable, SCRIPT, os.path.join(d, "sweep.json"), "--paired", "variant=default"],
                             capture_output=True, text=True, check=True).stdout
    # A: differences +0.05, +0.03 (mean +0.04); B: -0.01, +0.01 (mean 0); deviations all 0.01, so the
    # pooled s = sqrt(4 x 0.01^2 / 2) = 0.01414 and a two-fill mean's error s/sqrt(2) = 0.010.
    # h_b: A +2, +1 mm (mean +1.5), B 0, 0: s = sqrt(2 x 0.5^2 / 2) = 0.5, error 0.35 mm.
    expected = ["| variant = A | 2 | +0.050, +0.030 | +0.040 ± 0.010 | +4.0 | +1.50 ± 0.35 |",
                "| variant = B | 2 | -0.010, +0.010 | +0.000 ± 0.010 | +0.0 | +0.00 ± 0.35 |",
                "(2 degrees of freedom): s = 0.0141 in χ, 0.500 mm in h_b"]
    missing = [e for e in expected if e not in out]
    if missing:
        sys.exit("sweep_table.py --paired printed\n" + out + "\nwithout\n" + "\n".join(missing))
    if "variant = default |" in out:
        sys.exit("the baseline row is in its own table:\n" + out)
    print("sweep_table.py --paired: the differences and their pooled error as worked out by hand")


if __name__ == "__main__":
    main()
