#!/usr/bin/env python3
"""ctest RefreshSweepAveragesScript.ReplacesOnlyTheTimeAverages: scripts/refresh_sweep_averages.py on a
made-up report of two finished points and one unfinished: a restated summary's chi and h_m go into
the report and nothing else changes; an up-to-date report is not rewritten; a summary whose chi mean
is not the report's is refused (exit status not 0) and the report left as it was."""
import json
import os
import subprocess
import sys
import tempfile

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "refresh_sweep_averages.py")


def average(mean, se):
    return {"mean": mean, "standard_error": se, "samples": 21}


def fail(message):
    sys.exit("refresh_sweep_averages.py: " + message)


def main():
    with tempfile.TemporaryDirectory() as d:
        points = []
        for k in range(3):
            folder = f"points/{k}"
            os.makedirs(os.path.join(d, folder))
            old = {"chi": average(0.1 * k, 0.001), "h_m": {"big": average(0.02, 1e-5)}}
            points.append({"folder": folder, "status": "finished" if k < 2 else "running", "index": k,
                           "attempts": 1, **old})
            summary = dict(old, chi=average(0.1 * k, 0.003 + k), wall_seconds=5.0)  # restated errors
            with open(os.path.join(d, folder, "summary.json"), "w") as f:
                json.dump(summary, f)
        report = os.path.join(d, "sweep.json")
        with open(report, "w") as f:
            json.dump({"name": "made-up", "points": points}, f)

        run = subprocess.run([sys.executable, SCRIPT, report], capture_output=True, text=True)
        if run.returncode != 0 or "2 time averages refreshed" not in run.stdout:
            fail(f"first refresh: exit {run.returncode}, printed {run.stdout!r} {run.stderr!r}")
        with open(report) as f:
            got = json.load(f)["points"]
        if [p["chi"]["standard_error"] for p in got] != [0.003, 1.003, 0.001]:  # the running point untouched
            fail(f"chi errors {[p['chi']['standard_error'] for p in got]}")
        if any(p["attempts"] != 1 or "wall_seconds" in p for p in got):
            fail("fields other than the time averages changed")

        before = os.stat(report).st_mtime_ns
        run = subprocess.run([sys.executable, SCRIPT, report], capture_output=True, text=True)
        if run.returncode != 0 or "0 time averages refreshed" not in run.stdout or os.stat(report).st_mtime_ns != before:
            fail(f"an up-to-date report was rewritten or refused: {run.stdout!r} {run.stderr!r}")

        with open(os.path.join(d, "points/1/summary.json"), "w") as f:
            json.dump({"chi": average(0.5, 0.003)}, f)  # another run's summary
        with open(report) as f:
            text = f.read()
        run = subprocess.run([sys.executable, SCRIPT, report], capture_output=True, text=True)
        with open(report) as f:
            after = f.read()
        if run.returncode == 0 or "not the run the report describes" not in run.stderr + run.stdout or after != text:
            fail(f"a foreign summary was not refused: exit {run.returncode}, {run.stderr!r}")
    print("refresh_sweep_averages.py: only the finished points' time averages refreshed, a foreign summary refused")


if __name__ == "__main__":
    main()
