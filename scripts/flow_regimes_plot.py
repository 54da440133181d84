#!/usr/bin/env python3
"""The flow-regime figure of a rotation-rate sweep (docs/reproduction.md "Flow regimes"): the
fractions of discs moving with the drum and in free flight, and chi, against the rotation rate,
each with its standard error as the error bar, and each species' mean orbital
angular velocity over the wall's (1: turning with the wall on average) (the rows of
`scripts/sweep_table.py --flow`). Writes OUT.dat and the rerunnable OUT.gp (run it in OUT's
folder) beside OUT.png and runs gnuplot.

    python3 scripts/flow_regimes_plot.py OUT.png DIR/sweep.json [MORE/sweep.json ...]
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sweep_table import flow_rows, read_points  # noqa: E402


def cell(entry):
    """mean and standard error of a summary.json time average, nan for none."""
    if entry is None or entry.get("mean") is None:
        return "nan nan"
    se = entry.get("standard_error")
    return f"{entry['mean']:.6g} {se if se is not None else float('nan'):.6g}"


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    png, reports = os.path.abspath(sys.argv[1]), sys.argv[2:]
    rows, unfinished = flow_rows(read_points(reports))
    base = os.path.splitext(png)[0]
    with open(base + ".dat", "w") as f:
        f.write("# rpm Fr with_drum se free_flight se chi se orbital_big/wall orbital_small/wall\n")
        for r in rows:
            f.write(f"{r['rpm']:g} {r['fr']:.4g} {cell(r['with_drum'])} {cell(r['free_flight'])} {cell(r['chi'])} "
                    f"{r['orbital_big'] / r['wall_rad_s']:.6g} {r['orbital_small'] / r['wall_rad_s']:.6g}\n")
    dat = os.path.basename(base + ".dat")  # the script runs in OUT's folder: it names its files alone
    with open(base + ".gp", "w") as f:
        f.write(f"""# python3 scripts/flow_regimes_plot.py {' '.join(sys.argv[1:])}
set terminal pngcairo enhanced size 900,600 font 'sans,12' linewidth 1.5
set encoding utf8
set output '{os.path.basename(png)}'
set grid
set key outside right
set title 'Flow regimes of the S-type system ({len(rows)} rates)'
set xlabel 'rotation rate [rpm]'
set ylabel 'fraction of the discs, χ, orbital ω / Ω'
set yrange [-0.2:1.05]
set offsets graph 0.03, graph 0.03, 0, 0
plot '{dat}' using 1:3:4 with yerrorlines lc rgb '#2ca02c' pt 7 title 'with the drum', \\
     '{dat}' using 1:5:6 with yerrorlines lc rgb '#ff7f0e' pt 5 title 'free flight', \\
     '{dat}' using 1:7:8 with yerrorlines lc rgb '#1f77b4' pt 9 title 'χ', \\
     '{dat}' using 1:9 with linespoints lc rgb '#d62728' dt 2 pt 6 title 'orbital ω_b / Ω', \\
     '{dat}' using 1:10 with linespoints lc rgb '#9467bd' dt 2 pt 4 title 'orbital ω_s / Ω'
""")
    subprocess.run(["gnuplot", os.path.basename(base + ".gp")], check=True, cwd=os.path.dirname(png))
    print(f"{png}: {len(rows)} rate(s)" + (f", {unfinished} point(s) not finished left out" if unfinished else ""))


if __name__ == "__main__":
    main()
