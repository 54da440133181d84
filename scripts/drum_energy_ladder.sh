#!/usr/bin/env bash
# The drum's energy residual against the step (docs/verification.md "The drum's energy budget"):
# runs a scene at dt = t_c/25, t_c/50, t_c/100, t_c/200 (the gate skipped: it refuses the coarse
# steps) for 1.25 rotations, and prints from each summary.json the budget over the last rotation
# (after the 0.25 rotations of spin-up) and the observed order between neighbouring steps.
# Usage: scripts/drum_energy_ladder.sh [SCENE] [OUT_DIR] [extra --set ...]
set -euo pipefail
scene=${1:-scenes/small_test.toml}
out=${2:-drum-energy-ladder}
shift $(($# < 2 ? $# : 2))
exe=${DRUMDEM:-build/src/cli/drumdem}
mkdir -p "$out"
printf '%-8s %-12s %-14s %-14s %-14s %s\n' "dt/t_c" "dt_s" "wall_work_J" "residual_J" "residual/work" "order"
prev=""
for n in 25 50 100 200; do
  dir="$out/tc$n"
  "$exe" run "$scene" --no-verify --quiet --overwrite --out "$dir" --threads 1 \
    --set time_step.fraction_of_tc="$(python3 -c "print(1/$n)")" --set output.rotations=1.25 \
    --set output.sample_every_rotations=0.25 --set output.summary_last_rotations=1 \
    --set output.checkpoint_every_rotations=0 "$@" >/dev/null 2>"$dir.log" || { cat "$dir.log"; exit 1; }
  read -r dt work res rel < <(jq -r '[.dt_s, .energy.wall_work_J, .energy.residual_J, .energy.residual_over_wall_work] | @tsv' "$dir/summary.json")
  order=$([ -n "$prev" ] && python3 -c "import math; print('%.2f' % math.log2(abs($prev / $rel)))" || echo "")
  printf '1/%-6s %-12.4e %-14.6e %-14.6e %-14.3e %s\n' "$n" "$dt" "$work" "$res" "$rel" "$order"
  prev=$rel
done
