#!/usr/bin/env bash
# Copies the small files of a finished sweep (drumdem sweep PLAN --out RUN, then --report) into
# results/NAME/ for committing: RUN/sweep.json and plan.toml, and per finished point its
# summary.json, timeseries.csv, timeseries.png and scene.toml (not VTK or snapshots; the checkpoint
# only with --checkpoint);
# with --final also its final.png (the last snapshot, ~0.6 MB: for the figures of the four systems);
# with --checkpoint also its final checkpoint, xz-compressed (~0.3-0.5 MB: the end state, which
# scripts/segregation_ceiling.py reads and from which the run can be extended, docs/checkpoint.md).
#   bash scripts/collect_sweep_results.sh RUN NAME [--final] [--checkpoint]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
usage="usage: collect_sweep_results.sh RUN NAME [--final] [--checkpoint]"
run=${1:?$usage}
name=${2:?$usage}
files="summary.json timeseries.csv timeseries.png scene.toml"
checkpoint=false
for option in "${@:3}"; do
  case "$option" in
    --final) files="$files final.png" ;;
    --checkpoint) checkpoint=true ;;
    *) echo "collect_sweep_results.sh: unknown option '$option'; allowed: --final, --checkpoint" >&2; exit 2 ;;
  esac
done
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
if $checkpoint; then # every checkpoint is there before anything is copied
  for folder in $finished; do
    [ -f "$run/$folder/checkpoint.bin" ] || { echo "collect_sweep_results.sh: $run/$folder has no checkpoint.bin" >&2; exit 2; }
  done
fi
tmp=""
trap '[ -z "$tmp" ] || rm -f "$tmp"' EXIT
for folder in $finished; do # every finished point has its summary, and no stale checkpoint is left
  point="$run/$folder"
  [ -f "$point/summary.json" ] || { echo "collect_sweep_results.sh: $point is finished by $run/sweep.json but has no summary.json" >&2; exit 2; }
  if ! $checkpoint && [ -f "$dest/points/$(basename "$point")/checkpoint.bin.xz" ]; then
    echo "collect_sweep_results.sh: $dest/points/$(basename "$point") holds a checkpoint of an earlier collect, which this one would leave stale; allowed: --checkpoint (to renew it)" >&2
    exit 2
  fi
done
for folder in $finished; do
  point="$run/$folder"
  p="$dest/points/$(basename "$point")"
  mkdir -p "$p"
  for f in $files; do
    [ -f "$point/$f" ] && cp "$point/$f" "$p/"
  done
  if $checkpoint; then # through a temporary, so that an interrupted copy leaves no truncated file
    tmp="$p/checkpoint.bin.xz.tmp"
    xz -9 -c "$point/checkpoint.bin" > "$tmp"
    mv "$tmp" "$p/checkpoint.bin.xz"
    tmp=""
  fi
done
echo "copied $(echo "$finished" | grep -c .) finished point(s) of $run to $dest"
