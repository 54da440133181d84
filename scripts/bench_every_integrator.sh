#!/usr/bin/env bash
# drumdem bench of every integrator on one thread: the small test scene (300 steps) and the
# built-in S-type scene in established flow (200 steps; not the adaptive ones, whose S-type
# preparation is long), medians of 3 repeats each; the ns per particle-step and the
# integrator_cost line (docs/performance.md, "Every integrator at the cost of its own arithmetic").
#   bash scripts/bench_every_integrator.sh DRUMDEM OUTDIR
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${1:?usage: bench_every_integrator.sh DRUMDEM OUTDIR}
out=${2:?usage: bench_every_integrator.sh DRUMDEM OUTDIR}
mkdir -p "$out"
for i in verlet gear5 gear6 odeint-rkn arkode-fixed odeint-adaptive arkode; do
  "$bin" bench "$here/scenes/small_test.toml" --integrator "$i" --threads 1 --steps 300 --repeats 3 > "$out/small-$i.txt" 2>&1
done
for i in verlet gear5 gear6 odeint-rkn arkode-fixed; do
  "$bin" bench --integrator "$i" --threads 1 --steps 200 --repeats 3 > "$out/stype-$i.txt" 2>&1
done
grep -H "ns per particle-step" "$out"/*.txt | sed -e 's#.*/##' -e 's/\.txt:.*(/: /' -e 's/ per particle-step.*//'
