#!/usr/bin/env bash
# Runs a queue of long jobs (sweep points) on this machine, WORKERS at a time under nice 19, in the
# order of QUEUE: each non-blank line that is not a comment is one shell command, run by bash with
# $DRUMDEM set (default: build/src/cli/drumdem; point it at a copy so that a rebuild cannot touch
# running points). A worker takes the first line nobody has taken; a line that ends (any status)
# goes to QUEUE.done as "STATUS<TAB>LINE"; lines with status 0 there are skipped when the queue is
# started again, so after an interruption the same command resumes the unfinished lines (a sweep
# point resumes from its checkpoint, docs/sweep.md). Edit QUEUE while it runs to add or reorder
# lines not yet taken. Usage:
#   setsid bash scripts/run_queue.sh QUEUE [WORKERS] > QUEUE.out 2>&1 &
# The lines of the issue-11 queue look like
#   "$DRUMDEM" sweep plans/four_systems_100_seeds.toml --out /work/runs/four-100 --point 9
set -euo pipefail
queue=$(realpath "$1")
workers=${2:-2}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export DRUMDEM=${DRUMDEM:-$here/build/src/cli/drumdem}
touch "$queue.done"
: > "$queue.taken" # nothing is running now: lines taken by an earlier start are free again

take() { # prints the first line neither done (status 0) nor taken, and marks it taken
  (
    flock 9
    while IFS= read -r line; do
      [[ -z "${line//[[:space:]]/}" || "$line" =~ ^[[:space:]]*# ]] && continue
      grep -qxF "0	$line" "$queue.done" && continue
      grep -qxF "$line" "$queue.taken" && continue
      printf '%s\n' "$line" >> "$queue.taken"
      printf '%s\n' "$line"
      exit 0
    done < "$queue"
    exit 1
  ) 9> "$queue.lock"
}

worker() {
  local line status
  while line=$(take); do
    echo "$(date -u +%FT%TZ) worker $1 starts: $line"
    status=0
    (cd "$here" && nice -n 19 bash -c "$line") || status=$?
    (flock 9; printf '%s\t%s\n' "$status" "$line" >> "$queue.done") 9> "$queue.lock"
    echo "$(date -u +%FT%TZ) worker $1 ends ($status): $line"
  done
}

for w in $(seq 1 "$workers"); do worker "$w" & done
wait
