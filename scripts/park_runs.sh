#!/usr/bin/env bash
# Keeps sweep points across a change of machine. Run folders live outside the repository
# (docs/reproduction.md "The study's sweeps"), and a fresh machine starts without them, so a point
# that outlasts a session, or a finished one that a longer plan extends, is parked in the
# repository at a stop and unparked by the next session:
#   bash scripts/park_runs.sh park RUNS POINT_FOLDER...   # RUNS/RUN/points/POINT -> results/parked/RUN/POINT
#   bash scripts/park_runs.sh unpark RUNS                 # every parked point back under RUNS
# A parked point is its folder's small files (not VTK frames, nor an unfinished point's pictures,
# which its run writes again at its end) and checkpoint.bin compressed with xz (~0.5 MB for 3,620 discs, tested
# before it replaces anything), with BUILD naming the commit that ran it ($DRUMDEM_COMMIT if set,
# else the last attempt's build in its sweep-point.json). Parking replaces an earlier parked copy
# only if the live folder has come at least as far (timeseries.csv rows; PARK_FORCE=1 overrides),
# and never leaves neither copy. Unparking refuses to overwrite a folder that exists (exit 1 at the
# end, the other points unparked); the sweep then resumes or extends the point from its checkpoint
# (docs/sweep.md "Point folders"), bit for bit with a build of the same commit and thread count
# (docs/checkpoint.md). Remove a parked point (git rm) once finished.
set -euo pipefail
shopt -s nullglob
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
parked=${PARK_DIR:-$here/results/parked} # PARK_DIR: elsewhere (the test)
usage() { echo "usage: park_runs.sh park RUNS POINT_FOLDER... | unpark RUNS" >&2; exit 2; }
[ $# -ge 2 ] || usage
mode=$1 runs=$(realpath "$2")
shift 2

rows() { [ -f "$1/timeseries.csv" ] && wc -l < "$1/timeseries.csv" || echo 0; }

# The commit of the build that ran the point: its last attempt's (drumdem sweep records it).
recorded_commit() {
  python3 -c 'import json, sys
try:
    print(json.load(open(sys.argv[1]))["last"]["drumdem"]["commit"])
except Exception:
    pass' "$1/sweep-point.json" 2> /dev/null || true
}

park_one() { # FOLDER: parks it, or exits non-zero leaving the earlier parked copy as it was
  local folder rel run point dest build
  folder=$(realpath "$1")
  rel=${folder#"$runs"/} # RUN/points/POINT
  run=${rel%%/points/*} point=${rel##*/points/}
  if [ "$rel" = "$folder" ] || [ "$run" = "$rel" ] || [[ "$run$point" == */* ]] ||
    [ ! -f "$folder/checkpoint.bin" ]; then
    echo "park_runs.sh: $folder is not RUNS/RUN/points/POINT (RUN without '/') with a checkpoint.bin (RUNS = $runs)" >&2
    exit 2
  fi
  dest=$parked/$run/$point
  if [ -d "$dest" ] && [ "${PARK_FORCE:-0}" != 1 ]; then
    local parked_rows live_rows
    parked_rows=$(rows "$dest") live_rows=$(rows "$folder")
    if [ "$parked_rows" -gt "$live_rows" ]; then
      echo "park_runs.sh: $dest is further along ($parked_rows rows of timeseries.csv) than $folder ($live_rows): left as it was; PARK_FORCE=1 replaces it" >&2
      exit 1
    fi
  fi
  rm -rf "$dest.tmp" && mkdir -p "$dest.tmp"
  cleanup=$dest.tmp # global: the EXIT trap runs after the function's locals are gone
  trap 'rm -rf "$cleanup"' EXIT # a failed park leaves no half-made folder
  # The checkpoint first: timeseries.csv, copied after it, is then at least as long as the
  # checkpoint records, even for a point still running (a resume cuts the rows after it).
  xz -T1 -6 -c "$folder/checkpoint.bin" > "$dest.tmp/checkpoint.bin.xz"
  xz -t "$dest.tmp/checkpoint.bin.xz"
  # one cp for all (find then fails if it fails, which -exec ... \; would not)
  # a finished point's pictures too: a sweep skips it when it comes back, and writes them no more
  local pictures=(! -name '*.png')
  [ ! -f "$folder/summary.json" ] || pictures=()
  find "$folder" -maxdepth 1 -type f ! -name 'checkpoint.bin*' ! -name '*.tmp*' "${pictures[@]}" \
    ! -name '*.vtu' -exec cp -p -t "$dest.tmp/" {} +
  build=${DRUMDEM_COMMIT:-$(recorded_commit "$folder")}
  [ -z "$build" ] || echo "$build" > "$dest.tmp/BUILD"
  # Whole or not at all: the earlier copy is set aside until the new one is in place (unpark
  # takes a DEST.old whose DEST is missing, left by a park cut short between the two moves).
  rm -rf "$dest.old"
  [ ! -e "$dest" ] || mv "$dest" "$dest.old"
  mv "$dest.tmp" "$dest"
  trap - EXIT
  rm -rf "$dest.old"
  echo "parked $run/$point ($(du -sh "$dest" | cut -f1))"
}

unpark_one() { # DEST FOLDER: returns non-zero (and leaves no half-made folder) if it fails
  local dest=$1 folder=$2
  rm -rf "$folder.tmp" && mkdir -p "$folder.tmp"
  if ! find "$dest" -maxdepth 1 -type f ! -name checkpoint.bin.xz ! -name BUILD -exec cp -p -t "$folder.tmp/" {} + ||
    ! xz -d -c "$dest/checkpoint.bin.xz" > "$folder.tmp/checkpoint.bin"; then
    rm -rf "$folder.tmp"
    return 1
  fi
  mv "$folder.tmp" "$folder"
}

case "$mode" in
park)
  [ $# -ge 1 ] || usage
  for folder in "$@"; do park_one "$folder"; done
  ;;
unpark)
  [ -d "$parked" ] || { echo "park_runs.sh: nothing parked ($parked)"; exit 0; }
  status=0
  for dest in "$parked"/*/*/; do
    dest=${dest%/}
    [[ "$dest" == *.tmp ]] && continue # left by a park cut short
    if [[ "$dest" == *.old ]]; then
      [ -e "${dest%.old}" ] && continue # the park that set it aside finished its new copy
      echo "park_runs.sh: using $dest (a park was cut short before its new copy was in place)" >&2
    fi
    point=$(basename "${dest%.old}") run=$(basename "$(dirname "$dest")")
    folder=$runs/$run/points/$point
    if [ -e "$folder" ]; then
      echo "park_runs.sh: $folder exists; left as is (and the parked copy too)" >&2
      status=1
      continue
    fi
    mkdir -p "$(dirname "$folder")"
    if ! unpark_one "$dest" "$folder"; then
      echo "park_runs.sh: could not unpark $dest into $folder" >&2
      status=1
      continue
    fi
    echo "unparked $run/$point$([ -f "$dest/BUILD" ] && echo " (run by a build of $(cat "$dest/BUILD"))")"
  done
  exit "$status"
  ;;
*) usage ;;
esac
