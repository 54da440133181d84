#!/usr/bin/env python3
"""The flow-regime figure of a rotation-rate sweep (docs/reproduction.md "Flow regimes"): the
fractions of discs moving with the drum and in free flight, and chi, against the rotation rate,
each with its block-averaged standard error as the error bar (the rows of
`scripts/sweep_table.py --flow`). Writes OUT.dat and the rerunnable OUT.gp (run it in OUT's
folder) beside OUT.png and runs gnuplot.

    python3 scripts/flow_regimes_plot.py DIR/sweep.json OUT.png
"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sweep_table import flow_rows  # noqa: E402


def cell(entry):
    """mean and standard error of a summary.json time average, nan for none."""
    if entry is None or entry.get("mean") is None:
        return "nan nan"
    se = entry.get("standard_error")
    return f"{entry['mean']:.6g} {se if se is not None else float('nan'):.6g}"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    report_path, png = sys.argv[1], os.path.abspath(sys.argv[2])
    with open(report_path) as f:
        rows, unfinished = flow_rows(json.load(f), report_path)
    base = os.path.splitext(png)[0]
    with open(base + ".dat", "w") as f:
        f.write("# rpm Fr with_drum se free_flight se chi se\n")
        for r in rows:
            f.write(f"{r['rpm']:g} {r['fr']:.4g} {cell(r['with_drum'])} {cell(r['free_flight'])} {cell(r['chi'])}\n")
    dat = os.path.basename(base + ".dat")  # the script runs in OUT's folder: it names its files alone
    with open(base + ".gp", "w") as f:
        f.write(f"""# python3 scripts/flow_regimes_plot.py {report_path} {sys.argv[2]}
set terminal pngcairo enhanced size 900,600 font 'sans,12' linewidth 1.5
set encoding utf8
set output '{os.path.basename(png)}'
set grid
set key outside right
set title 'Flow regimes of the S-type system ({len(rows)} rates)'
set xlabel 'rotation rate [rpm]'
set ylabel 'fraction of the discs, χ'
set yrange [-0.05:1.05]
set offsets graph 0.03, graph 0.03, 0, 0
plot '{dat}' using 1:3:4 with yerrorlines lc rgb '#2ca02c' pt 7 title 'with the drum', \\
     '{dat}' using 1:5:6 with yerrorlines lc rgb '#ff7f0e' pt 5 title 'free flight', \\
     '{dat}' using 1:7:8 with yerrorlines lc rgb '#1f77b4' pt 9 title 'χ'
""")
    subprocess.run(["gnuplot", os.path.basename(base + ".gp")], check=True, cwd=os.path.dirname(png))
    print(f"{png}: {len(rows)} rate(s)" + (f", {unfinished} point(s) not finished left out" if unfinished else ""))


if __name__ == "__main__":
    main()
