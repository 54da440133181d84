#!/usr/bin/env bash
# ctest ParkScript.RoundTripAndRefusals: scripts/park_runs.sh on made-up run folders (PARK_DIR in a
# temporary folder, nothing of the repository touched): a parked point unparks byte for byte (its
# checkpoint through xz), a finished one with its pictures; unparking over an existing folder is refused (exit 1) and leaves both;
# parking an older folder over a further-along parked copy is refused unless PARK_FORCE=1; a park
# whose copy fails exits non-zero and leaves the earlier parked copy whole.
set -euo pipefail
script=$(cd "$(dirname "$0")/../../scripts" && pwd)/park_runs.sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export PARK_DIR=$tmp/parked
fail() { echo "park_runs_test: $*" >&2; exit 1; }
point=$tmp/runs/sweep-a/points/3-seed=2
mkdir -p "$point"
head -c 200000 /dev/urandom > "$point/checkpoint.bin"
seq 1 50 > "$point/timeseries.csv"
echo '{"last": {"drumdem": {"commit": "0123abcd"}}}' > "$point/sweep-point.json"
echo 'x' > "$point/final.png" # an unfinished point's pictures are not parked

bash "$script" park "$tmp/runs" "$point" > /dev/null
[ "$(cat "$PARK_DIR/sweep-a/3-seed=2/BUILD")" = 0123abcd ] || fail "BUILD is not the recorded build"
[ ! -e "$PARK_DIR/sweep-a/3-seed=2/final.png" ] || fail "a picture was parked"
bash "$script" unpark "$tmp/fresh" > /dev/null
back=$tmp/fresh/sweep-a/points/3-seed=2
cmp "$point/checkpoint.bin" "$back/checkpoint.bin" || fail "the checkpoint did not come back byte for byte"
cmp "$point/timeseries.csv" "$back/timeseries.csv" || fail "timeseries.csv did not come back"

# a finished point (summary.json) keeps its pictures: a sweep skips it and draws them no more
done_point=$tmp/runs/sweep-a/points/4-seed=3
mkdir -p "$done_point"
head -c 1000 /dev/urandom > "$done_point/checkpoint.bin"
echo '{}' > "$done_point/summary.json"
echo 'y' > "$done_point/final.png"
bash "$script" park "$tmp/runs" "$done_point" > /dev/null
cmp "$done_point/final.png" "$PARK_DIR/sweep-a/4-seed=3/final.png" || fail "a finished point's picture was not parked"
rm -rf "$PARK_DIR/sweep-a/4-seed=3"

# unparking over a folder that exists: refused, nothing changed
echo changed > "$back/timeseries.csv"
if bash "$script" unpark "$tmp/fresh" 2> /dev/null; then fail "unpark over an existing folder exited 0"; fi
[ "$(cat "$back/timeseries.csv")" = changed ] || fail "unpark overwrote an existing folder"

# an older live folder over a further-along parked copy: refused unless PARK_FORCE=1
seq 1 10 > "$point/timeseries.csv"
if bash "$script" park "$tmp/runs" "$point" 2> /dev/null; then fail "parking an older folder exited 0"; fi
[ "$(wc -l < "$PARK_DIR/sweep-a/3-seed=2/timeseries.csv")" -eq 50 ] || fail "the further-along copy was replaced"
PARK_FORCE=1 bash "$script" park "$tmp/runs" "$point" > /dev/null
[ "$(wc -l < "$PARK_DIR/sweep-a/3-seed=2/timeseries.csv")" -eq 10 ] || fail "PARK_FORCE=1 did not replace it"

# a copy that fails (a cp that fails on run.log, as a full disk would) keeps the parked copy whole
mkdir -p "$tmp/bin"
printf '#!/bin/sh\nfor a in "$@"; do case "$a" in *run.log) exit 1;; esac; done\nexec /bin/cp "$@"\n' > "$tmp/bin/cp"
chmod +x "$tmp/bin/cp"
seq 1 60 > "$point/timeseries.csv"
echo log > "$point/run.log"
if PATH=$tmp/bin:$PATH bash "$script" park "$tmp/runs" "$point" 2> /dev/null; then fail "a park whose copy failed exited 0"; fi
[ "$(wc -l < "$PARK_DIR/sweep-a/3-seed=2/timeseries.csv")" -eq 10 ] || fail "a failed park changed the parked copy"
[ -f "$PARK_DIR/sweep-a/3-seed=2/checkpoint.bin.xz" ] || fail "a failed park removed the parked checkpoint"
[ ! -e "$PARK_DIR/sweep-a/3-seed=2.tmp" ] || fail "a failed park left its temporary folder"
# a truncated parked checkpoint: unpark fails for it and leaves no half-made folder
head -c 1000 "$PARK_DIR/sweep-a/3-seed=2/checkpoint.bin.xz" > "$tmp/cut.xz"
mv "$tmp/cut.xz" "$PARK_DIR/sweep-a/3-seed=2/checkpoint.bin.xz"
if bash "$script" unpark "$tmp/third" 2> /dev/null; then fail "unparking a truncated checkpoint exited 0"; fi
[ ! -e "$tmp/third/sweep-a/points/3-seed=2" ] && [ ! -e "$tmp/third/sweep-a/points/3-seed=2.tmp" ] ||
  fail "a failed unpark left a folder"
echo "park_runs.sh: round trip byte for byte; refusals and failures leave what was there"
