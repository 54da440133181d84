#!/usr/bin/env bash
# Copies the small files of a finished sweep (drumdem sweep PLAN --out RUN, then --report) into
# results/NAME/ for committing: RUN/sweep.json and plan.toml, and per finished point its
# summary.json, timeseries.csv, timeseries.png and scene.toml (not checkpoints, VTK or snapshots);
# with --final also its final.png (the last snapshot, ~0.6 MB: for the figures of the four systems).
#   bash scripts/collect_sweep_results.sh RUN NAME [--final]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
run=${1:?usage: collect_sweep_results.sh RUN NAME [--final]}
name=${2:?usage: collect_sweep_results.sh RUN NAME [--final]}
files="summary.json timeseries.csv timeseries.png scene.toml"
case "${3:-}" in
  "") ;;
  --final) files="$files final.png" ;;
  *) echo "collect_sweep_results.sh: unknown option '$3'; allowed: --final" >&2; exit 2 ;;
esac
[ -f "$run/sweep.json" ] || { echo "collect_sweep_results.sh: no $run/sweep.json: run drumdem sweep PLAN --out $run --report first" >&2; exit 2; }
dest="$here/results/$name"
mkdir -p "$dest/points"
for f in sweep.json plan.toml chi.png; do
  [ -f "$run/$f" ] && cp "$run/$f" "$dest/"
done
# the points sweep.json lists as finished for this plan (a shorter run waiting to be extended to
# a raised output.rotations is "to extend" there, docs/sweep.md "Report")
finished=$(python3 -c 'import json, sys
for p in json.load(open(sys.argv[1]))["points"]:
    if p.get("status") == "finished": print(p["folder"])' "$run/sweep.json")
for folder in $finished; do
  point="$run/$folder"
  p="$dest/points/$(basename "$point")"
  mkdir -p "$p"
  for f in $files; do
    [ -f "$point/$f" ] && cp "$point/$f" "$p/"
  done
done
echo "copied $(echo "$finished" | grep -c .) finished point(s) of $run to $dest"
