#!/usr/bin/env python3
"""docs/verification.json and the tables of docs/verification.md, from one command.

Usage: python3 verification/report.py [--quick] [--build DIR] [--runs DIR]
       python3 verification/report.py --check

Runs the checks of docs/verification.md, each through drumdem or a test binary and read from its
machine-readable output: the collision tables (`drumdem collide --json`), the 2-D reference's
self-checks, the onset-phase errors and the momentum figures (the test binaries' recorded figures,
tests/figures.hpp), the drum's energy ladder (scripts/drum_energy_ladder.sh, 3 seeds), the
stability ladders of the small and the study-size scene (scripts/drum_stability_ladder.sh), the
gate on every shipped scene and its stability bounds (`drumdem verify --quick --json`) and the
advisor (`drumdem advise --json`). It writes every number to docs/verification.json under named
sections, then each table of docs/verification.md between its markers from that JSON alone.
The chi convergence takes hours: it is read from the committed results/converge_stype/verify.json
(rerun it with the `drumdem verify --full` command of the page, then verification/chi_report.py).

--quick keeps the drum ladders' sections (stability, drum_energy) from the committed JSON and runs
the rest (seconds). From scratch the command takes about 1.7 h of wall time on a shared 2-core
machine, nearly all of it the study-size stability ladder (38 runs of 3,620 discs). Drum runs go to --runs (default build/verification-runs); a stability
rung whose result is there is not run again. --check runs nothing: it fails (exit 1) when a table
of the page differs from what the committed JSON gives (the ctest VerificationReport.PageMatchesJson).
"""
import argparse
import datetime
import difflib
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report_lib import collisions, drum, figures, page  # noqa: E402
from report_lib.tools import ROOT, Tools  # noqa: E402

JSON_PATH = os.path.join(ROOT, "docs", "verification.json")
PAGE_PATH = os.path.join(ROOT, "docs", "verification.md")
DRUM_SECTIONS = ("stability", "drum_energy")


def read(path):
    with open(path) as f:
        return f.read()


def check():
    with open(JSON_PATH) as f:
        report = json.load(f)
    committed = read(PAGE_PATH)
    expected = page.render(committed, report)
    if expected == committed:
        print("docs/verification.md: every generated table is what docs/verification.json gives")
        return 0
    sys.stdout.writelines(difflib.unified_diff(committed.splitlines(True), expected.splitlines(True),
                                               "docs/verification.md (committed)", "from docs/verification.json"))
    print("docs/verification.md is stale: run python3 verification/report.py (or --check's diff above)")
    return 1


def collect(tools, quick):
    old = {}
    if quick:
        with open(JSON_PATH) as f:
            old = json.load(f)
    steps = [("collisions", lambda: collisions.collisions(tools)),
             ("reference_2d", lambda: figures.reference_2d(tools)),
             ("kernel_2d", lambda: figures.kernel_2d(tools)),
             ("momentum", lambda: figures.momentum(tools)),
             ("drum_energy", lambda: drum.energy_ladder(tools)),
             ("stability", lambda: dict(drum.stability(tools, list(drum.STABILITY_SCENES)),
                                        gate=drum.gate_bounds(tools))),
             ("gate", lambda: drum.gate_scenes(tools)),
             ("advisor", lambda: drum.advisor(tools))]
    report, sources = {}, {}
    for name, run in steps:
        if quick and name in DRUM_SECTIONS:
            report[name] = old[name]
            sources[name] = "kept from the committed docs/verification.json (--quick)"
            if name == "stability":
                report[name]["gate"] = drum.gate_bounds(tools)
            continue
        start = time.monotonic()
        print(f"report: {name} ...", file=sys.stderr, flush=True)
        report[name] = run()
        sources[name] = "measured, %.1f s" % (time.monotonic() - start)
    report["stability"]["gate_mismatches"] = drum.gate_mismatches(report["stability"])
    for problem in report["stability"]["gate_mismatches"]:
        print(f"report: warning: {problem}", file=sys.stderr)
    report["chi_convergence"] = drum.chi_convergence()
    sources["chi_convergence"] = ("kept from the committed results/converge_stype/verify.json (hours to rerun: "
                                  "the drumdem verify --full command of docs/verification.md, then "
                                  "verification/chi_report.py)")
    return report, sources


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--quick", action="store_true", help="keep the drum ladders from the committed JSON")
    p.add_argument("--check", action="store_true", help="only compare the page with the committed JSON")
    p.add_argument("--build", default=os.path.join(ROOT, "build"), help="the build folder (default build)")
    p.add_argument("--runs", default=None, help="folder for the drum runs (default BUILD/verification-runs)")
    a = p.parse_args()
    if a.check:
        return check()
    tools = Tools(a.build, a.runs or os.path.join(a.build, "verification-runs"))
    for exe in (tools.drumdem, os.path.join(tools.build, "tests", "test_momentum")):
        if not os.path.exists(exe):
            print(f"report: --build = {a.build}: no {exe}; build first (cmake --build {a.build} -j2)", file=sys.stderr)
            return 2
    start = time.monotonic()
    body, sources = collect(tools, a.quick)
    report = {"about": {"command": "python3 verification/report.py" + (" --quick" if a.quick else ""),
                        "generated_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M"),
                        "seconds": round(time.monotonic() - start), "sources": sources}}
    report.update(body)
    with open(JSON_PATH, "w") as f:
        json.dump(report, f, indent=2)
        f.write("\n")
    text = page.render(read(PAGE_PATH), report)  # read before the file is opened for writing
    with open(PAGE_PATH, "w") as f:
        f.write(text)
    print(f"report: docs/verification.json and docs/verification.md written in {report['about']['seconds']} s",
          file=sys.stderr)
    for name, source in sources.items():
        print(f"  {name}: {source}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
