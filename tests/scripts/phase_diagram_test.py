#!/usr/bin/env python3
"""ctest PhaseDiagramScript.CrossingAndFillSpread: scripts/phase_diagram.py --tables-only --brief on a
made-up sweep of two cells (rb/rs = 1.5 at rhob/rhos = 1 and 2) with two and three fills, whose
crossing, its error and the pooled spread over fills are worked out by hand below; and --seeds."""
import json
import os
import subprocess
import sys
import tempfile

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "phase_diagram.py")
RUNS = {(1000.0, 1): 0.10, (1000.0, 2): 0.12, (2000.0, 1): -0.10, (2000.0, 2): -0.08, (2000.0, 3): -0.12}


def main():
    with tempfile.TemporaryDirectory() as d:
        points = []
        for k, ((rho_b, seed), chi) in enumerate(sorted(RUNS.items())):
            folder = f"points/{k}"
            os.makedirs(os.path.join(d, folder))
            with open(os.path.join(d, folder, "summary.json"), "w") as f:
                json.dump({"chi": {"mean": chi, "standard_error": 0.003}, "rotations": 100, "discs": 100,
                           "chi_baseline_mixed_fill": 0.0}, f)
            with open(os.path.join(d, folder, "scene.toml"), "w") as f:
                f.write(f"[[species]]\nradius_m = 0.0015\ndensity_kg_m3 = {rho_b}\n"
                        "[[species]]\nradius_m = 0.001\ndensity_kg_m3 = 1000.0\n")
            points.append({"folder": folder, "status": "finished", "values": {"fill.seed": seed}})
        with open(os.path.join(d, "sweep.json"), "w") as f:
            json.dump({"name": "made-up", "points": points}, f)

        def tables(*more):
            return subprocess.run([sys.executable, SCRIPT, d, "--single-seed-sd", "0.024", "--tables-only", "--brief",
                                   *more], capture_output=True, text=True, check=True).stdout
        out, seed1 = tables(), tables("--seeds", "1")
    # means 0.11 and -0.10; errors max(sd, 0.024)/sqrt(n): 0.024/sqrt(2) = 0.01697, 0.024/sqrt(3) = 0.01386;
    # x0 = 1 + 0.11/0.21 = 1.524, its error 1/0.21^2 sqrt(0.10^2 0.01697^2 + 0.11^2 0.01386^2) = 0.052,
    # with one shared offset 1/0.21^2 (0.10 0.01697 + 0.11 0.01386) = 0.073.
    # Spread: variances 0.0002 (1 dof) and 0.0004 (2 dof): pooled sqrt(0.001/3) = 0.018.
    expected = ["| 1.5 | 1.524 ± 0.052 | ± 0.073 | 1 and 2 |", "| 1.5 | 1 | 2 | 0.100, 0.120 | 0.014 |",
                "| 1.5 | 2 | 3 | -0.100, -0.080, -0.120 | 0.020 |",
                "pooled over 2 cells (3 degrees of freedom): 0.018, against the 0.024 assumed"]
    missing = [e for e in expected if e not in out]
    if missing:
        sys.exit("phase_diagram.py printed\n" + out + "\nwithout\n" + "\n".join(missing))
    # seed 1 alone (0.10, -0.10): one fill a cell, its error the run's and the assumed spread in
    # quadrature, hypot(0.003, 0.024) = 0.0242: x0 = 1.5, error 25 sqrt(2) 0.1 0.0242 = 0.086, shared
    # 25 (0.1 + 0.1) 0.0242 = 0.121; no spread table
    if "| 1.5 | 1.500 ± 0.086 | ± 0.12 | 1 and 2 |" not in seed1 or "sd over fills" in seed1:
        sys.exit("phase_diagram.py --seeds 1 printed\n" + seed1)
    print("phase_diagram.py: the crossing, its error and the fills' spread as worked out by hand")


if __name__ == "__main__":
    main()
