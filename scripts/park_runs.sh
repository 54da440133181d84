#!/usr/bin/env bash
# Keeps sweep points across a change of machine. Run folders live outside the repository
# (docs/reproduction.md "The study's sweeps"), and a fresh machine starts without them, so a point
# that outlasts a session, or a finished one that a longer plan extends, is parked in the
# repository at a stop and unparked by the next session:
#   bash scripts/park_runs.sh park RUNS POINT_FOLDER...   # RUNS/RUN/points/POINT -> results/parked/RUN/POINT
#   bash scripts/park_runs.sh unpark RUNS                 # every parked point back under RUNS
# A parked point is its folder's small files (not the pictures, which the run writes again at its
# end, nor VTK frames) and checkpoint.bin compressed with xz (~0.5 MB for 3,620 discs), with BUILD
# naming the commit of $DRUMDEM_COMMIT if set (the build that ran it). Unparking refuses to
# overwrite a folder that exists; the sweep then resumes or extends the point from its checkpoint
# (docs/sweep.md "Point folders"), bit for bit with a build of the same commit and thread count
# (docs/checkpoint.md). Remove a parked point (git rm) once finished.
set -euo pipefail
shopt -s nullglob
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
parked=$here/results/parked
usage() { echo "usage: park_runs.sh park RUNS POINT_FOLDER... | unpark RUNS" >&2; exit 2; }
[ $# -ge 2 ] || usage
mode=$1 runs=$(realpath "$2")
shift 2

case "$mode" in
park)
  [ $# -ge 1 ] || usage
  for folder in "$@"; do
    folder=$(realpath "$folder")
    rel=${folder#"$runs"/}          # RUN/points/POINT
    run=${rel%%/points/*} point=${rel##*/points/}
    if [ "$rel" = "$folder" ] || [ "$run" = "$rel" ] || [[ "$run$point" == */* ]] ||
      [ ! -f "$folder/checkpoint.bin" ]; then
      echo "park_runs.sh: $folder is not RUNS/RUN/points/POINT (RUN without '/') with a checkpoint.bin (RUNS = $runs)" >&2
      exit 2
    fi
    dest=$parked/$run/$point
    rm -rf "$dest.tmp" && mkdir -p "$dest.tmp"
    trap 'rm -rf "$dest.tmp"' EXIT # a failed park leaves no half-made folder
    # The checkpoint first: timeseries.csv, copied after it, is then at least as long as the
    # checkpoint records, even for a point still running (a resume cuts the rows after it).
    xz -T1 -6 -c "$folder/checkpoint.bin" > "$dest.tmp/checkpoint.bin.xz"
    find "$folder" -maxdepth 1 -type f ! -name 'checkpoint.bin*' ! -name '*.tmp*' ! -name '*.png' \
      ! -name '*.vtu' -exec cp -p {} "$dest.tmp/" \;
    [ -z "${DRUMDEM_COMMIT:-}" ] || echo "$DRUMDEM_COMMIT" > "$dest.tmp/BUILD"
    rm -rf "$dest" && mv "$dest.tmp" "$dest" # whole or not at all: never half-written
    trap - EXIT
    echo "parked $run/$point ($(du -sh "$dest" | cut -f1))"
  done
  ;;
unpark)
  [ -d "$parked" ] || { echo "park_runs.sh: nothing parked ($parked)"; exit 0; }
  for dest in "$parked"/*/*/; do
    dest=${dest%/}
    [[ "$dest" == *.tmp ]] && continue # left by a park cut short
    point=$(basename "$dest") run=$(basename "$(dirname "$dest")")
    folder=$runs/$run/points/$point
    if [ -e "$folder" ]; then
      echo "park_runs.sh: $folder exists; left as is" >&2
      continue
    fi
    rm -rf "$folder.tmp" && mkdir -p "$folder.tmp"
    find "$dest" -maxdepth 1 -type f ! -name checkpoint.bin.xz ! -name BUILD -exec cp -p {} "$folder.tmp/" \;
    xz -d -c "$dest/checkpoint.bin.xz" > "$folder.tmp/checkpoint.bin"
    mv "$folder.tmp" "$folder"
    echo "unparked $run/$point$([ -f "$dest/BUILD" ] && echo " (run by a build of $(cat "$dest/BUILD"))")"
  done
  ;;
*) usage ;;
esac
