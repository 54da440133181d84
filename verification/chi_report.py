#!/usr/bin/env python3
"""The chi-convergence section of docs/verification.md, docs/verification.json and
results/<name>/, regenerated from a finished `drumdem verify --full --json RUN/verify.json --out RUN`.

Usage: python3 verification/chi_report.py RUN [NAME]   (NAME default: the folder's name, e.g. converge_stype)

Copies the small files of the run folder to results/NAME/ (verify.json, chi_convergence.json and
.png, every run's scene, summary.json and timeseries.csv, the series from which `drumdem
restate-errors` can state a summary's errors again), puts the same verify.json (its folders relative to
results/NAME) under chi_convergence.NAME of docs/verification.json, leaving its other sections, and
writes docs/verification.md's tables from that JSON (verification/report_lib/page.py; the chi
table is `table` below, between the markers `generated: chi-NAME`). Nothing is computed here: every
number is drumdem's. verification/report.py reads results/NAME/verify.json again when it runs.
"""
import json
import os
import shutil
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def relative(report, run):
    """The report with every run folder relative to the run folder (as results/NAME holds them)."""
    c = report["chi_convergence"]
    for r in c["table"] + c["seeds"]["runs"] + ([c["reference"]] if c["reference"] else []):
        r["folder"] = os.path.relpath(r["folder"], run)
    c["out"] = None
    c["figure"] = "chi_convergence.png" if c["figure"] else None
    return report


def copy_results(run, dest, report):
    os.makedirs(dest, exist_ok=True)
    for name in ("chi_convergence.png", "chi_convergence.json", "chi-convergence-plan.toml"):
        if os.path.exists(os.path.join(run, name)):
            shutil.copy(os.path.join(run, name), dest)
    c = report["chi_convergence"]
    folders = {r["folder"] for r in c["table"] + c["seeds"]["runs"]}
    for f in sorted(folders):
        os.makedirs(os.path.join(dest, f), exist_ok=True)
        for name in ("summary.json", "scene.toml", "timeseries.csv"):
            if os.path.exists(os.path.join(run, f, name)):
                shutil.copy(os.path.join(run, f, name), os.path.join(dest, f))
    with open(os.path.join(dest, "verify.json"), "w") as out:
        json.dump(report, out, indent=2)
        out.write("\n")


def fmt(x, digits=4):
    return "–" if x is None else f"{x:.{digits}f}"


def table(report, name):
    c = report["chi_convergence"]
    sig = c["agreement_sigmas"]
    lines = [f"Scene `{report['scene']}`; every run {c['rotations']:g} rotations, χ averaged over the last "
             f"{c['window_rotations']:g} (`results/{name}/`). Error bars: the s.e. of the window (summary.json's: block "
             f"averaging's, and for runs made since the lag-1 widening of 6b1648d the larger of that and the widened "
             f"naive error, docs/verification.md \"Error bars of time averages\"); "
             f"the agreement bound is {sig:g} × √(e² + e_ref²) with e = max(s.e., seed sd).", "",
             "| integrator | dt/t_c | χ | s.e. | samples (plateau) | χ − χ_ref | bound | bound by s.e. alone | "
             "(χ − χ_ref)/seed sd | verdict |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in c["table"]:
        bound = None if r["combined_error"] is None else sig * r["combined_error"]
        bound_se = None if r["combined_run_error"] is None else sig * r["combined_run_error"]
        verdict = "reference" if r["reference"] else ("agrees" if r["agrees"] else "**disagrees**")
        if not r["reference"] and r["agrees"] != r["agrees_within_run_errors"]:
            verdict += " (not by s.e. alone)" if r["agrees"] else ""
        if r["status"] != "finished":
            verdict = f"**{r['status']}**"
        plateau = "" if r["block_average_plateau"] else ", no plateau"
        lines.append(f"| {r['integrator']} | {r['dt_over_tc']:g} | {fmt(r['chi_mean'])} | "
                     f"{fmt(r['chi_standard_error'])} | {r['samples']}{plateau} | {fmt(r['difference'])} | "
                     f"{fmt(bound)} | {fmt(bound_se)} | {fmt(r['difference_over_seed_sd'], 2)} | {verdict} |")
    s = c["seeds"]
    seeds = ", ".join(f"{r['seed']}: {fmt(r['chi_mean'])} ± {fmt(r['chi_standard_error'])}" for r in s["runs"])
    lines += ["", f"Seeds ({s['integrator']} at dt/t_c = {s['dt_over_tc']:g}, independent fills): {seeds}. "
              f"Mean {fmt(s['chi_mean'])}, **sd {fmt(s['chi_sd'])}** (the noise floor of one run), s.e. of the "
              f"mean {fmt(s['chi_mean_error'])}; the runs' own s.e. average {fmt(s['mean_run_standard_error'])}.", ""]
    rec = ", ".join(f"{k} {v if v is not None else 'none'}" for k, v in c["recommended"].items())
    lines.append(f"Recommended dt/t_c for χ (the coarsest step that agrees, with every finer one): {rec}. "
                 f"Verdict: **{'passed' if c['passed'] else 'failed'}**"
                 + ("." if c["passed"] else ": " + "; ".join(c["problems"]) + "."))
    if c["figure"]:
        lines += ["", f"![chi against dt/t_c](../results/{name}/chi_convergence.png)"]
    return "\n".join(lines)


def main():
    run = os.path.abspath(sys.argv[1])
    name = sys.argv[2] if len(sys.argv) > 2 else os.path.basename(run.rstrip("/"))
    with open(os.path.join(run, "verify.json")) as f:
        report = relative(json.load(f), run)
    copy_results(run, os.path.join(ROOT, "results", name), report)
    path = os.path.join(ROOT, "docs", "verification.json")
    with open(path) as f:
        everything = json.load(f)
    everything.setdefault("chi_convergence", {})[name] = report
    with open(path, "w") as out:
        json.dump(everything, out, indent=2)
        out.write("\n")
    from report_lib import page  # here: report_lib.tables imports this file

    md = os.path.join(ROOT, "docs", "verification.md")
    with open(md) as f:
        text = f.read()
    with open(md, "w") as f:
        f.write(page.render(text, everything))


if __name__ == "__main__":
    main()
