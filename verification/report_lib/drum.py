"""Checks that run drums or the gate (docs/verification.md "The drum's energy budget", "The gate",
"Stability in the drum", "The advisor"): each through the command the page names, read from its
machine-readable output (summary.json, ladder.tsv, --json)."""
import csv
import json
import math
import os

from .tools import ROOT

FIXED_STEP = ["verlet", "gear5", "gear6", "odeint-rkn", "arkode-fixed"]
SHIPPED_SCENES = ["s_type", "d_type", "s_plus_d", "s_minus_d", "s_type_literal", "small_test"]
# The stability ladders: scene file and the extra settings of its runs (docs/verification.md).
STABILITY_SCENES = {"small_test": [], "s_type": ["--set", "output.rotations=3"]}
ENERGY_SEEDS = [1, 2, 3]


def energy_ladder(tools):
    """scripts/drum_energy_ladder.sh on the small scene per seed: residual / wall work per step."""
    seeds = {}
    for seed in ENERGY_SEEDS:
        out = os.path.join(tools.runs, f"energy-ladder-seed{seed}")
        tools.script("drum_energy_ladder.sh", "scenes/small_test.toml", out, "--set", f"fill.seed={seed}")
        rows, previous = [], None
        for n in (25, 50, 100, 200):
            with open(os.path.join(out, f"tc{n}", "summary.json")) as f:
                s = json.load(f)
            rel = s["energy"]["residual_over_wall_work"]
            rows.append({"steps_per_tc": n, "dt_s": s["dt_s"], "wall_work_J": s["energy"]["wall_work_J"],
                         "residual_J": s["energy"]["residual_J"], "residual_over_wall_work": rel,
                         "order": None if previous is None else math.log2(abs(previous / rel))})
            previous = rel
        seeds[str(seed)] = rows
    return {"scene": "scenes/small_test.toml", "integrator": "verlet", "rotations": 1.25, "window_rotations": 1,
            "seeds": seeds}


def summarise_ladder(rows):
    """Per integrator and seed, the largest rung that passed below every failed one (the ladder goes
    up to its first failure, or down from a failed first rung to the first that passes), the
    smallest over the seeds, and the failures."""
    out = {}
    for integ in dict.fromkeys(r["integrator"] for r in rows):
        mine = [r for r in rows if r["integrator"] == integ]
        stable = {}
        for seed in dict.fromkeys(r["seed"] for r in mine):
            runs = [r for r in mine if r["seed"] == seed]
            worst = min((r["dt_over_tc"] for r in runs if r["result"] != "passed"), default=float("inf"))
            stable[seed] = max((r["dt_over_tc"] for r in runs if r["result"] == "passed" and r["dt_over_tc"] < worst),
                               default=None)
        failures = [r for r in mine if r["result"] != "passed"]
        values = list(stable.values())
        out[integ] = {"largest_stable_dt_over_tc": None if None in values else min(values),
                      "every_rung_passed": not failures, "top_rung": max(r["dt_over_tc"] for r in mine),
                      "per_seed": stable, "failures": failures}
    return out


def stability(tools, names):
    sections = {}
    for name in names:
        out = os.path.join(tools.runs, f"stability-{name}")
        tools.script("drum_stability_ladder.sh", f"scenes/{name}.toml", out, *STABILITY_SCENES[name])
        with open(os.path.join(out, "ladder.tsv")) as f:
            rows = list(csv.DictReader(f, delimiter="\t"))
        for r in rows:
            r["dt_over_tc"] = float(r["dt_over_tc"])
            r["t_s"] = float(r["t_s"]) if r["t_s"] else None
        sections[name] = {"scene": f"scenes/{name}.toml", "settings": " ".join(STABILITY_SCENES[name]),
                          "rungs": rows, "integrators": summarise_ladder(rows)}
    return sections


def gate_bounds(tools):
    """The bound the gate applies per fixed-step integrator, as its --json states it."""
    out = {}
    for integ in FIXED_STEP:
        g = tools.drumdem_json_any_exit("verify", "scenes/small_test.toml", "--set", f"integrator={integ}",
                                        "--quick")
        s = next(c for c in g["checks"] if c["kind"] == "stability")["numbers"]
        out[integ] = {k: s.get(k) for k in ("measured_stable_dt_over_tc", "measured_small_test_dt_over_tc",
                                             "measured_s_type_dt_over_tc", "safety_factor", "bound_dt_over_tc",
                                             "source")}
    return out


def gate_mismatches(stability):
    """Where the bounds written into verification/gate.cpp differ from what the ladders measured."""
    out = []
    for integ, g in stability["gate"].items():
        for name in STABILITY_SCENES:
            s = stability.get(name, {}).get("integrators", {}).get(integ)
            if s is not None and s["largest_stable_dt_over_tc"] != g[f"measured_{name}_dt_over_tc"]:
                out.append(f"{integ} on {name}: the ladder gives {s['largest_stable_dt_over_tc']}, "
                           f"verification/gate.cpp {g[f'measured_{name}_dt_over_tc']}")
    return out


def gate_scenes(tools):
    """`drumdem verify scenes/X.toml --quick --json` per shipped scene, its checks in short."""
    out = {}
    for name in SHIPPED_SCENES:
        g = tools.drumdem_json_any_exit("verify", f"scenes/{name}.toml", "--quick")
        checks = [{"name": c["name"], "kind": c["kind"], "value": c["value"], "tolerance": c["tolerance"],
                   "passed": c["passed"],
                   **({"worst_quantity": c["numbers"]["worst_quantity"]} if c["kind"] == "collision" else {})}
                  for c in g["checks"]]
        out[name] = {"scene": g["scene"], "integrator": g["integrator"], "dt_over_tc": g["dt_over_tc"],
                     "passed": g["passed"], "seconds": g["seconds"], "checks": checks,
                     "recommended_dt_over_tc": {k: {"dt_over_tc": v["dt_over_tc"],
                                                    "limited_by": v.get("limited_by"), "reason": v.get("reason")}
                                                for k, v in g["recommended_dt_over_tc"].items()}}
    return out


def advisor(tools):
    return tools.drumdem_json("advise", "scenes/small_test.toml", "--target-en-error", "1e-4")


def chi_convergence():
    """The committed chi ladder the page shows (results/converge_stype/verify.json, by chi_report.py)."""
    with open(os.path.join(ROOT, "results", "converge_stype", "verify.json")) as f:
        return {"converge_stype": json.load(f)}
