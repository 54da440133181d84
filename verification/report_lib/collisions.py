"""Binary collisions through `drumdem collide --json` (docs/verification.md "Binary collisions"):
the kernel (velocity Verlet at t_c/200, onset mid-step) against the 2-D reference, the reference
against the published values, the turning normal against the fixed-normal (1-D) reference, and the
turning normal against the impact angle for the study's material (issue #10's statement)."""
import json
import os
import tempfile

from .tools import ROOT

CASE_FILES = ["tests/data/public_cases_2d.json", "tests/data/reference_cases_2d.json"]
# Issue #10's tolerances at t_c/200 (tests/collision_tolerances.hpp): velocities relative to the
# impact speed, spins to v/r_i.
TOLERANCES = {"t_c": 5e-4, "xi_max": 5e-4, "e_n": 3e-4, "e_t": 2e-3, "v": 1e-3, "omega": 1e-3}


def errors(inputs, values, against):
    """Errors of `values` against `against` in the classes of issue #10 (None where not defined)."""
    v = inputs["impact_speed"]
    w = v / inputs["r_i"]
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


def _cases():
    cases = {}
    for path in CASE_FILES:
        with open(os.path.join(ROOT, path)) as f:
            for c in json.load(f)["cases"]:
                cases[c["id"]] = (path, c)
    return cases


def _turning_normal_outcome(o):
    r, f = o["reference"], o["fixed_normal_reference"]
    return {"turn_rad": r["line_of_centres_turn_rad"], "e_n_2d": r["e_n"], "e_n_fixed_normal": f["e_n"],
            "e_n_difference": r["e_n"] - f["e_n"],
            "e_t_difference": r["e_t"] - f["e_t"] if "e_t" in r and "e_t" in f else None}


def collisions(tools):
    runs = {}
    for path in CASE_FILES:
        runs.update(tools.drumdem_json("collide", "--cases", os.path.join(ROOT, path)))
    kernel, published, fixed = {}, {}, {}
    for cid, (path, c) in _cases().items():
        o = runs[cid]
        kernel[cid] = {"file": path, "tangential_law": o["tangential_law"],
                       "errors": errors(c["inputs"], o["measured"], o["reference"]),
                       "energy_residual_relative": o["energy"]["residual_relative"]}
        published[cid] = errors(c["inputs"], o["reference"], c["outputs"])
        fixed[cid] = _turning_normal_outcome(o)
    return {"tolerances": TOLERANCES, "integrator": "verlet", "steps_per_tc": 200, "onset": "mid-step",
            "kernel_vs_reference": kernel, "reference_vs_published": published, "fixed_normal": fixed,
            "turning_normal_angles": angle_sweep(tools)}


def angle_sweep(tools):
    """Two small discs of the study's material (A for e = 0.9 head-on at 1 m/s, mu = 0.5) at 1 m/s."""
    base = {"partner": "disc", "E_i": 1e7, "nu_i": 0.3, "thickness": 0.001, "C_tn": 3.21, "rho_i": 1000,
            "rho_j": 1000, "r_i": 0.001, "r_j": 0.001, "restitution": 0.9, "restitution_speed": 1.0,
            "impact_speed": 1.0, "mu": 0.5}
    cases = [{"id": f"{end}-{a}", "inputs": dict(base, impact_angle_deg=float(a), end_criterion=end)}
             for end in ("overlap", "force") for a in (15, 30, 45, 60, 75, 85)]
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump({"cases": cases}, f)
    try:
        res = tools.drumdem_json("collide", "--cases", f.name)
    finally:
        os.unlink(f.name)
    rows = []
    for c in cases:
        o = res[c["id"]]
        row = {"end_criterion": c["inputs"]["end_criterion"], "angle_deg": c["inputs"]["impact_angle_deg"]}
        row.update(_turning_normal_outcome(o))
        row["kernel_e_n_minus_2d"] = o["measured"]["e_n"] - o["reference"]["e_n"]
        rows.append(row)
    return rows
