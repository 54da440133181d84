#!/usr/bin/env python3
"""Refreshes a committed sweep.json's time averages from its points' summary.json files, after
`drumdem restate-errors --write` has restated their error bars, where the run folders (and their
sweep-point.json records, which `drumdem sweep --report` needs for attempts and exit codes) are
gone. Every other field of the report stays as written.

    python3 scripts/refresh_sweep_averages.py results/NAME/sweep.json [...]
"""
import json
import os
import sys
from pathlib import Path

AVERAGES = ("chi", "free_flight_fraction", "with_drum_fraction", "h_m", "omega_rad_s", "orbital_rad_s")


def refresh(path):
    report = json.loads(path.read_text())
    changed = 0
    for point in report["points"]:
        summary_path = path.parent / point["folder"] / "summary.json"
        if point.get("status") != "finished" or not summary_path.exists():
            continue
        summary = json.loads(summary_path.read_text())
        for key in AVERAGES:
            if key in point and key in summary and point[key] != summary[key]:
                if key == "chi" and point[key]["mean"] != summary[key]["mean"]:
                    sys.exit(f"{summary_path}: chi's mean {summary[key]['mean']} is not the report's "
                             f"{point[key]['mean']}: not the run the report describes")
                point[key] = summary[key]
                changed += 1
    if changed:  # atomically: a failed write leaves the report as it was
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text(json.dumps(report, indent=2, ensure_ascii=False) + "\n")
        os.replace(tmp, path)
    print(f"{path}: {changed} time averages refreshed")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for p in sys.argv[1:]:
        refresh(Path(p))
