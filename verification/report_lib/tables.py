"""The tables of docs/verification.md, written from docs/verification.json alone (so that a check
can compare the committed page with what the committed JSON gives). One function per table,
named in GENERATORS by the page's marker."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import chi_report  # noqa: E402  (verification/chi_report.py: the chi table)

KEYS = ["t_c", "xi_max", "e_n", "e_t", "v", "omega"]


def e1(x, tol=None):
    if x is None:
        return "-"
    s = "%.1e" % x
    return "**%s**" % s if tol is not None and x > tol else s


def lines(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


def reference_self_checks(j):
    f = j["reference_2d"]
    walls = f["MovingNearlyFlatWallIsAWallAtRestSeenFromAMovingFrame"]
    wall = ", ".join("%.1e" % walls[f"difference_R{r}m"] for r in (10, 100, 1000))
    fr = f["FrictionlessElasticObliqueContactKeepsItsSpeeds"]
    en = f["EnergyBudgetCloses"]
    rows = [
        ["the 7 public 2-D cases (independent DOP853 solver in polar coordinates, rtol 1e-12)",
         "largest difference %.1e" % f["ReproducesThePublic2dCases"]["largest_difference"], "1e-9"],
        ["flat wall and head-on cases (the normal cannot turn): 2-D = 1-D",
         "≤ %.1e" % f["IsThe1dSolutionWhereTheNormalStaysFixed"]["largest_difference"], "1e-9"],
        ["every case, both tangential laws, with the turning switched off (`fixed_normal`): 2-D = 1-D",
         "≤ %.1e" % f["WithTheTurningSwitchedOffIsThe1dSolution"]["largest_difference"], "1e-9"],
        ["energy budget, %d runs (3 base cases: disc–disc, the turning drum wall, the drum wall at rest; "
         "2 criteria, 2 laws, 0–85°)" % en["runs"],
         "≤ %.1e of the initial kinetic energy" % en["largest_residual"], "1e-10"],
        ["a drum wall of radius R turning at Ω = U/R against a wall at rest hit at `(v_x − U, v_y)`",
         wall + " for R = 10, 100, 1000 m: falls like 1/R (the rotating frame's O(r_i/R) and O(Ω t_c) terms)",
         "< 10 (r_i/R + Ω t_c), and ×0.2 per decade"],
        ["frictionless elastic oblique contact",
         "`|e_n − 1|` = %.1e and the tangential speed kept to %.1e m/s while the normal turns by %.3f rad"
         % (fr["e_n_minus_1"], fr["tangential_speed_change_m_s"], fr["turn_rad"]), "1e-12"],
        ["its own generated cases R1–R7",
         "largest difference %.1e" % f["ReproducesItsGeneratedCases"]["largest_difference"], "1e-12"],
    ]
    return lines(["check", "result", "asserted"], rows)


def turning_normal_angles(j):
    rows = [[r["end_criterion"], "%g" % r["angle_deg"], "%.4f" % r["turn_rad"], "%.6f" % r["e_n_2d"],
             "%+.2e" % r["e_n_difference"], "%+.2e" % r["e_t_difference"], "%+.1e" % r["kernel_e_n_minus_2d"]]
            for r in j["collisions"]["turning_normal_angles"]]
    return lines(["end criterion", "angle [deg]", "turn of n [rad]", "e_n 2-D", "e_n 2-D − fixed normal",
                  "e_t 2-D − fixed normal", "kernel e_n − 2-D"], rows)


def kernel_2d(j):
    c = j["collisions"]
    tol = c["tolerances"]
    rows = [["tolerance", ""] + [e1(tol[k]) for k in KEYS] + [""]]
    for cid, r in c["kernel_vs_reference"].items():
        rows.append([cid, r["tangential_law"]] + [e1(r["errors"][k], tol[k]) for k in KEYS]
                    + ["%.1e" % r["energy_residual_relative"]])
    return lines(["case", "law"] + KEYS + ["energy residual"], rows)


def onset_phase(j):
    rows = [[cid, "%.2e" % r["e_t_error_tc200"], "%.2e" % r["e_t_error_tc400"], "%.2f" % r["order"]]
            for cid, r in j["kernel_2d"]["onset_phase"].items()]
    return lines(["case", "worst `e_t` error, `t_c/200`", "`t_c/400`", "observed order"], rows)


def fixed_normal(j):
    rows = [[cid, "%.4f" % r["turn_rad"], "%.6f" % r["e_n_2d"], "%.6f" % r["e_n_fixed_normal"],
             "%+.2e" % r["e_n_difference"], "-" if r["e_t_difference"] is None else "%+.2e" % r["e_t_difference"]]
            for cid, r in j["collisions"]["fixed_normal"].items()]
    return lines(["case", "turn of n [rad]", "e_n 2-D", "e_n fixed normal", "difference", "e_t difference"], rows)


def momentum(j):
    m = j["momentum"]
    c, lin, rad, cp = m["cloud"], m["linear"], m["angular_radius_arm"], m["angular_contact_point_arm"]
    rows = [
        ["the cloud", "%d discs, %d Verlet steps of %.3g s, ~%.0f contacts, largest overlap %.3f r"
         % (c["discs"], c["steps"], c["dt_s"], c["contacts"], c["max_overlap_fraction"]), ""],
        ["linear: `|ΔP|` / `Σ m|v|`", "%.1e N s = %.1e" % (lin["linear_change_Ns"], lin["linear_change_relative"]),
         "random walk %.1e (worst case %.1e)" % (lin["random_walk_bound_relative"], lin["worst_case_bound_relative"])],
        ["angular, radius arm: `ΔL` / `Σ (m|x × v| + I|ω|)`",
         "%.4e J s = %.2e" % (rad["angular_change_Js"], rad["angular_change_relative"]),
         "`|ΔL|` ≤ `∫ Σ ξ|F_t| dt` = %.2e J s (%.1e per contact)"
         % (rad["torque_bound_Js"], rad["torque_bound_per_contact_Js"])],
        ["angular, radius arm: `−∫ Σ ξ F_t dt`", "%.4e J s, %.1e of the bound from `ΔL`"
         % (rad["torque_integral_Js"], abs(rad["angular_change_Js"] - rad["torque_integral_Js"])
            / rad["torque_bound_Js"]), "within 2.5e-4 of the bound of `ΔL`"],
        ["angular, contact-point arm: `ΔL` / `Σ (m|x||v| + I|ω|)`",
         "%.1e J s = %.1e (%.1e of `Σ (m|x × v| + I|ω|)`)"
         % (cp["angular_change_Js"], cp["angular_change_over_rounding_scale"], cp["angular_change_relative"]),
         "worst case %.1e (random-walk estimate %.1e, printed only)"
         % (cp["worst_case_bound_relative"], cp["random_walk_estimate_relative"])],
    ]
    return lines(["figure", "measured", "asserted"], rows)


def drum_energy(j):
    e = j["drum_energy"]
    seeds = list(e["seeds"])
    rows = []
    for k, n in enumerate(r["steps_per_tc"] for r in e["seeds"][seeds[0]]):
        label = "t_c/%d" % n + (" (the shipped step)" if n == 100 else "")
        row = [label]
        for s in seeds:
            r = e["seeds"][s][k]
            v = "%.3e" % r["residual_over_wall_work"]
            row += ["**%s**" % v if n == 100 else v, "" if r["order"] is None else "%.2f" % r["order"]]
        rows.append(row)
    return lines(["dt"] + [h for s in seeds for h in ("seed %s" % s, "order")], rows)


def _ratio(check):
    return "%.2g / %.2g" % (check["value"], check["tolerance"])


def gate_scenes(j):
    rows = []
    for name, g in j["gate"].items():
        col = [c for c in g["checks"] if c["kind"] == "collision"]
        worst = max(col, key=lambda c: c["value"])
        stab = next(c for c in g["checks"] if c["kind"] == "stability")
        mom = [c for c in g["checks"] if c["kind"] == "momentum"]
        rec = ", ".join("%s %s" % (k, g["recommended_dt_over_tc"][k]["dt_over_tc"]) for k in ("verlet", "gear5", "gear6"))
        rows.append([f"`{name}`", g["integrator"], "%g" % g["dt_over_tc"],
                     "%d of %d" % (sum(c["passed"] for c in col), len(col)),
                     "%.2f (%s; %s)" % (worst["value"], worst["worst_quantity"], worst["name"]), _ratio(stab),
                     _ratio(mom[0]), _ratio(mom[1]), rec, "%.2f" % g["seconds"],
                     "passed" if g["passed"] else "**failed**"])
    return lines(["scene", "integrator", "dt/t_c", "collisions passed", "worst collision, error/tolerance",
                  "stability dt/t_c(1 m/s) / bound", "momentum linear / bound", "angular / bound",
                  "recommended dt/t_c", "seconds", "verdict"], rows)


def _where(failures):
    if not failures:
        return "–"
    phases = sorted({f["phase"] for f in failures})
    times = sorted(f["t_s"] for f in failures if f["t_s"] is not None)
    t = "" if not times else ", t = %.3g s" % times[0] if times[0] == times[-1] else \
        ", t = %.3g–%.3g s" % (times[0], times[-1])
    return " / ".join(phases) + t


def _first_failure(s):
    if not s["failures"]:
        return "none on the ladder"
    by = {}
    for f in s["failures"]:
        by.setdefault("%g" % f["dt_over_tc"], []).append(f["seed"])
    return ", ".join("%s (seed %s)" % (k, ", ".join(v)) for k, v in by.items())


def _largest(s):
    if s["every_rung_passed"]:
        return "≥ %g" % s["top_rung"]
    return "–" if s["largest_stable_dt_over_tc"] is None else "%g" % s["largest_stable_dt_over_tc"]


def stability(j):
    st = j["stability"]
    scenes = [n for n in ("small_test", "s_type") if n in st]
    rows = []
    for integ, gate in st["gate"].items():
        row = [integ]
        for n in scenes:
            s = st[n]["integrators"].get(integ)
            row += ["not run", "", ""] if s is None else [_largest(s), _first_failure(s), _where(s["failures"])]
        row += ["%g" % gate["measured_stable_dt_over_tc"], "%g" % gate["bound_dt_over_tc"]]
        rows.append(row)
    header = ["integrator"]
    for n in scenes:
        header += [f"`{n}`: largest stable (both seeds)", "failed at", "where"]
    text = lines(header + ["gate: the smaller", "gate bound (÷ %g)" % gate["safety_factor"]], rows)
    if st["gate_mismatches"]:
        text += "\n\n**verification/gate.cpp differs from the ladders**: " + "; ".join(st["gate_mismatches"]) + "."
    return text


def advisor(j):
    a = j["advisor"]["integrators"]
    fixed = ["verlet", "gear5", "gear6", "arkode-fixed", "odeint-rkn"]
    order = [k for k in fixed if k in a] + sorted(k for k in a if k not in fixed)
    rows = []
    for k in order:
        r = a[k]
        step = ("rel_tol %s (outputs every dt)" % ("%.0e" % r["rel_tol"]).replace("e-0", "e-")) if r["adaptive"] else \
            ("none passes" if r.get("dt_over_tc") is None else "%g t_c" % r["dt_over_tc"])
        rows.append([k, step, e1(r.get("worst_e_n_error")), e1(r.get("worst_t_c_error")),
                     "%.3g" % r["seconds_per_rotation"] if r.get("seconds_per_rotation") is not None else "-",
                     "%.3g" % r["force_evaluations_per_step"] if r.get("force_evaluations_per_step") else "-"])
    return lines(["integrator", "step", "worst e_n error", "worst t_c error", "s/rotation (1 thread)",
                  "f-evals/step"], rows)


def chi(name):
    return lambda j: chi_report.table(j["chi_convergence"][name], name)


GENERATORS = {
    "reference-2d-self-checks": reference_self_checks,
    "turning-normal-angles": turning_normal_angles,
    "kernel-2d": kernel_2d,
    "onset-phase": onset_phase,
    "fixed-normal": fixed_normal,
    "momentum": momentum,
    "drum-energy": drum_energy,
    "gate-scenes": gate_scenes,
    "stability": stability,
    "advisor": advisor,
    "chi-converge_stype": chi("converge_stype"),
}
