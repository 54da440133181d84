#!/usr/bin/env python3
"""The 2-D collision tables of docs/verification.md, regenerated from `drumdem collide --json`.

Usage: python3 verification/collision_tables.py [path/to/drumdem]   (default build/src/cli/drumdem)

Runs every case of tests/data/public_cases_2d.json (independent solver) and
tests/data/reference_cases_2d.json (drumdem's own 2-D reference) with velocity Verlet at t_c/200,
once with the default onset mid-step (--flight-steps 2.5) and at the onset phases 0, 0.25, 0.75,
and prints Markdown: the kernel's errors against the 2-D reference, the reference against the
published values, and the worst error over the onset phase, each beside issue #10's tolerance.
"""
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DRUMDEM = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "src", "cli", "drumdem")
FILES = ["tests/data/public_cases_2d.json", "tests/data/reference_cases_2d.json"]
TOL = {"t_c": 5e-4, "xi_max": 5e-4, "e_n": 3e-4, "e_t": 2e-3, "v": 1e-3, "omega": 1e-3}


def collide(path, flight):
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        subprocess.run([DRUMDEM, "collide", "--cases", os.path.join(ROOT, path), "--flight-steps", str(flight),
                        "--json", out.name], check=True, stdout=subprocess.DEVNULL)
        with open(out.name) as f:
            return json.load(f)


def errors(case, values, against):
    """Errors of `values` against `against` in the classes of issue #10 (None where not defined)."""
    v = case["inputs"]["impact_speed"]
    w = v / case["inputs"]["r_i"]
    e = {}
    for k in ("t_c", "xi_max"):
        e[k] = abs(values[k] / against[k] - 1) if k in against else None
    for k in ("e_n", "e_t"):
        e[k] = abs(values[k] - against[k]) if k in against and k in values else None
    vel = [abs(values[k] - against[k]) / v for k in ("v_i_final_x", "v_i_final_y", "v_j_final_x", "v_j_final_y")
           if k in against]
    spin = [abs(values[k] - against[k]) / w for k in ("omega_i_final", "omega_j_final") if k in against]
    e["v"] = max(vel) if vel else None
    e["omega"] = max(spin) if spin else None
    return e


def fmt(x, tol=None):
    if x is None:
        return "-"
    s = "%.1e" % x
    return "**%s**" % s if tol is not None and x > tol else s


def main():
    cases = {}
    for path in FILES:
        with open(os.path.join(ROOT, path)) as f:
            for c in json.load(f)["cases"]:
                cases[c["id"]] = (path, c)
    runs = {flight: {} for flight in (2.5, 0, 0.25, 0.75)}
    for flight in runs:
        for path in FILES:
            runs[flight].update(collide(path, flight))
    keys = ["t_c", "xi_max", "e_n", "e_t", "v", "omega"]
    header = "| case | law | " + " | ".join(keys) + " |\n|---|---|" + "---|" * len(keys)
    print("Kernel (Verlet, t_c/200, onset mid-step) against the 2-D reference; tolerance row first; "
          "bold: beyond it.\n")
    print(header)
    print("| tolerance | | " + " | ".join(fmt(TOL[k]) for k in keys) + " |")
    for cid, (path, c) in cases.items():
        o = runs[2.5][cid]
        law = c["inputs"].get("tangential_law", "truncated")
        if law != "truncated":
            print("| %s | %s | %s |" % (cid, law, " | ".join(["(kernel: truncated law only, issue #13)"] + [""] * 5)))
            continue
        e = errors(c, o["measured"], o["reference"])
        print("| %s | %s | %s |" % (cid, law, " | ".join(fmt(e[k], TOL[k]) for k in keys)))
    print("\nThe 2-D reference against the published values (public: independent solver; R: drumdem's own).\n")
    print(header)
    for cid, (path, c) in cases.items():
        o = runs[2.5][cid]
        e = errors(c, o["reference"], c["outputs"])
        law = c["inputs"].get("tangential_law", "truncated")
        print("| %s | %s | %s |" % (cid, law, " | ".join(fmt(e[k]) for k in keys)))
    print("\nKernel against the 2-D reference, the worst over the onset phases 0, 0.25, 0.5, 0.75 of a step.\n")
    print(header)
    for cid, (path, c) in cases.items():
        law = c["inputs"].get("tangential_law", "truncated")
        if law != "truncated":
            continue
        worst = {}
        for flight in runs:
            e = errors(c, runs[flight][cid]["measured"], runs[flight][cid]["reference"])
            for k in keys:
                if e[k] is not None:
                    worst[k] = max(worst.get(k, 0), e[k])
        print("| %s | %s | %s |" % (cid, law, " | ".join(fmt(worst.get(k), TOL[k]) for k in keys)))
    print("\nThe turning normal: 2-D reference minus the fixed-normal (1-D) reference.\n")
    print("| case | turn of n [rad] | e_n 2-D | e_n fixed normal | difference | e_t difference |\n|---|---|---|---|---|---|")
    for cid, (path, c) in cases.items():
        o = runs[2.5][cid]
        r, f = o["reference"], o["fixed_normal_reference"]
        det = "%+.2e" % (r["e_t"] - f["e_t"]) if "e_t" in r and "e_t" in f else "-"
        print("| %s | %.4f | %.6f | %.6f | %+.2e | %s |" % (cid, r["line_of_centres_turn_rad"], r["e_n"], f["e_n"],
                                                       r["e_n"] - f["e_n"], det))
    angle_sweep()


def angle_sweep():
    """The turning normal against the angle for the study's material (issue #10's statement)."""
    base = {"partner": "disc", "E_i": 1e7, "nu_i": 0.3, "thickness": 0.001, "C_tn": 3.21, "rho_i": 1000,
            "rho_j": 1000, "r_i": 0.001, "r_j": 0.001, "restitution": 0.9, "restitution_speed": 1.0,
            "impact_speed": 1.0, "mu": 0.5}
    cases = []
    for end in ("overlap", "force"):
        for a in (15, 30, 45, 60, 75, 85):
            cases.append({"id": "%s-%d" % (end, a), "inputs": dict(base, impact_angle_deg=float(a), end_criterion=end)})
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump({"cases": cases}, f)
    try:
        res = collide(f.name, 2.5)
    finally:
        os.unlink(f.name)
    print("\nTwo small discs of the study's material (A for e = 0.9 head-on at 1 m/s, mu = 0.5), 1 m/s: "
          "2-D reference against the fixed-normal reference, and the kernel's e_n error at t_c/200.\n")
    print("| end criterion | angle [deg] | turn of n [rad] | e_n 2-D | e_n 2-D - fixed normal | e_t 2-D - fixed normal "
          "| kernel e_n - 2-D |\n|---|---|---|---|---|---|---|")
    for c in cases:
        o = res[c["id"]]
        r, f = o["reference"], o["fixed_normal_reference"]
        end, a = c["id"].split("-")
        print("| %s | %s | %.4f | %.6f | %+.2e | %+.2e | %+.1e |" % (end, a, r["line_of_centres_turn_rad"], r["e_n"],
                                                               r["e_n"] - f["e_n"], r["e_t"] - f["e_t"],
                                                               o["measured"]["e_n"] - r["e_n"]))


if __name__ == "__main__":
    main()
