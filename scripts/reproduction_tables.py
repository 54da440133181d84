#!/usr/bin/env python3
"""The generated tables of docs/reproduction.md, made again from the committed results: each block
between `<!-- NAME -->` and `<!-- end NAME -->` is the output of its command below, run from the
repository's root. Without options the blocks are rewritten; with --check nothing is written and
the exit status is 1 if a block differs from its command's output (ctest
ReproductionPage.TablesMatchResults), so a number edited by hand, or results committed without the
page, fails the suite.

    python3 scripts/reproduction_tables.py [--check]
"""
import argparse
import difflib
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PAGE = ROOT / "docs" / "reproduction.md"
# Scripts whose output is plain text (not Markdown), set in the page as a ```text fence around it.
PLAIN_TEXT = {"scripts/segregation_ceiling.py"}
BLOCKS = {  # marker name: the command whose stdout the block is
    "phase-diagram table": ["scripts/phase_diagram.py", "results/phase_diagram", "--single-seed-sd", "0.024",
                            "--seeds", "1", "--tables-only"],
    "phase-diagram all fills": ["scripts/phase_diagram.py", "results/phase_diagram", "--single-seed-sd", "0.024",
                                "--tables-only", "--brief"],
    "chi windows table": ["scripts/chi_windows.py", "results/phase_diagram", "--seeds", "1"],
    "four systems table": ["scripts/four_systems.py", "results/four_systems_100_seeds/sweep.json",
                           "results/four_systems_500/sweep.json", "results/literal_500/sweep.json",
                           "--single-seed-sd", "0.024", "--single-seed-h-sd", "0.22"],
    "four systems milestones": ["scripts/four_systems.py", "results/four_systems_100_seeds/sweep.json",
                                "results/four_systems_500/sweep.json", "results/literal_500/sweep.json",
                                "--milestones", "100"],
    "four systems energy table": ["scripts/sweep_table.py", "results/four_systems_500/sweep.json",
                                  "results/literal_500/sweep.json", "--energy"],
    "what moves chi table": ["scripts/sweep_table.py", "results/what_moves_chi/sweep.json",
                             "results/what_moves_chi_wall/sweep.json", "--study", "0.37,22.06,15.12",
                             "--single-seed-sd", "0.024", "--single-seed-h-sd", "0.22"],
    "what moves chi paired table": ["scripts/sweep_table.py", "results/what_moves_chi/sweep.json",
                                    "results/what_moves_chi_wall/sweep.json", "--paired", "variant=default"],
    "what moves chi energy table": ["scripts/sweep_table.py", "results/what_moves_chi/sweep.json", "--energy",
                                    "--fit", "--where", "fill.seed=1"],
    "literal table": ["scripts/sweep_table.py", "results/literal_sensitivity/sweep.json", "--study",
                      "0.37,22.06,15.12", "--single-seed-sd", "0.024", "--single-seed-h-sd", "0.22"],
    "literal energy table": ["scripts/sweep_table.py", "results/literal_sensitivity/sweep.json", "--energy"],
    "flow table": ["scripts/sweep_table.py", "results/flow_regimes/sweep.json",
                   "results/flow_regimes_fine/sweep.json", "--flow"],
    "flow energy table": ["scripts/sweep_table.py", "results/flow_regimes/sweep.json",
                          "results/flow_regimes_fine/sweep.json", "--energy"],
    "bed ceiling D-type": ["scripts/segregation_ceiling.py",
                           "results/four_systems_500/points/1-base=d_type_seed=1/checkpoint.bin.xz",
                           "--study", "31.89,11.24"],
    "bed ceiling S-type": ["scripts/segregation_ceiling.py",
                           "results/four_systems_500/points/0-base=s_type_seed=1/checkpoint.bin.xz",
                           "--study", "22.06,15.12"],
    "bed ceiling D-type literal": ["scripts/segregation_ceiling.py",
                                   "results/literal_500/points/1-seed=1_base=d_type/checkpoint.bin.xz",
                                   "--study", "31.89,11.24"],
}


def block_span(text, name):
    start, end = f"<!-- {name} -->\n", f"<!-- end {name} -->"
    a = text.find(start)
    b = text.find(end, a + len(start)) if a >= 0 else -1
    if a < 0 or b < 0:
        sys.exit(f"{PAGE}: no block '{start.strip()}' ... '{end}'")
    return a + len(start), b


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="compare only; exit 1 on a difference")
    args = ap.parse_args()
    text = PAGE.read_text()
    stale = []
    for name, command in BLOCKS.items():
        run = subprocess.run([sys.executable] + command, cwd=ROOT, capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"{' '.join(command)} failed (exit {run.returncode}):\n{run.stderr}")
        want = run.stdout.strip() + "\n"
        if command[0] in PLAIN_TEXT:
            want = "```text\n" + want + "```\n"
        a, b = block_span(text, name)
        if text[a:b] != want:
            stale.append(name)
            if args.check:
                sys.stdout.writelines(difflib.unified_diff(text[a:b].splitlines(True), want.splitlines(True),
                                                           f"{PAGE.name} ({name})", " ".join(command)))
            text = text[:a] + want + text[b:]
    if args.check:
        if stale:
            print(f"\n{PAGE}: stale block(s): {', '.join(stale)}; run python3 scripts/reproduction_tables.py")
        return 1 if stale else 0
    PAGE.write_text(text)
    print(f"{PAGE}: {len(stale)} block(s) rewritten" if stale else f"{PAGE}: up to date")
    return 0


if __name__ == "__main__":
    sys.exit(main())
