#!/usr/bin/env bash
# Runs a queue of long jobs (sweep points) on this machine, WORKERS at a time under nice 19, in the
# order of QUEUE: each non-blank line that is not a comment is one shell command, run by bash in the
# directory the runner was started from (start it in the repository's root, so that the plans'
# relative paths resolve) with $DRUMDEM set (default: build/src/cli/drumdem there; point it at a
# copy so that a rebuild cannot touch running points, and run a copy of this script too, since
# bash reads a script as it goes). A worker takes the first line
# nobody has taken; a line that ends (any status) goes to QUEUE.done as "STATUS<TAB>LINE"; lines
# with status 0 there are skipped when the queue is started again, so after an interruption the
# same command resumes the unfinished lines (a sweep point resumes from its checkpoint,
# docs/sweep.md). Lines may be appended or reordered while it runs (write a copy, then mv it over
# QUEUE: an editor that rewrites the file in place may show a worker an empty queue, and a line is
# taken only once its newline is written), but a worker that finds no free line ends, so lines
# added after every worker has ended need a new start. The runner's exit status is 1 if a line it
# ran ended with a non-zero status (they are tried again at the next start), else 0. One runner per
# QUEUE (a second start is refused while the first or any of its commands lives). Usage:
#   setsid bash COPY_OF_run_queue.sh QUEUE [WORKERS] > QUEUE.out 2>&1 &
#   kill -TERM -- -PGID      # stop: the sweeps checkpoint their points (PGID: the runner's pid under setsid)
# The lines of the issue-11 queue look like
#   "$DRUMDEM" sweep plans/four_systems_100_seeds.toml --out /work/runs/four-100 --point 9
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: run_queue.sh QUEUE [WORKERS]" >&2; exit 2; }
queue=$(realpath -s "$1") # read through the path as given: a symlinked QUEUE replaced by mv is read anew
state=$(realpath "$1")    # but its lock and records sit beside the file itself, whatever path names it
workers=${2:-2}
here=$(pwd) # where the commands run: a copy of this script may live anywhere
export DRUMDEM=${DRUMDEM:-$here/build/src/cli/drumdem}
# Held while the runner or any command it started lives (they inherit the descriptor), so a
# second start cannot take the lines that are running.
exec 8> "$state.run.lock"
flock -n 8 || { echo "run_queue.sh: $queue is already being run (lock $state.run.lock)" >&2; exit 1; }
touch "$state.done"
: > "$state.taken" # nothing of an earlier start runs now: the lines it took are free again

take() { # prints the first line neither done (status 0) nor taken, and marks it taken
  (
    flock 9
    while IFS= read -r line; do # a last line without its newline may be half-written: not yet taken
      [[ -z "${line//[[:space:]]/}" || "$line" =~ ^[[:space:]]*# ]] && continue
      grep -qxF -e "0	$line" "$state.done" && continue
      grep -qxF -e "$line" "$state.taken" && continue
      printf '%s\n' "$line" >> "$state.taken"
      printf '%s\n' "$line"
      exit 0
    done < "$queue"
    exit 1
  ) 9> "$state.lock" 8>&-
}

worker() { # exits 1 if a line it ran failed
  local line status failed=0
  while line=$(take); do
    echo "$(date -u +%FT%TZ) worker $1 starts: $line"
    status=0
    (cd "$here" && nice -n 19 bash -c "$line") || status=$?
    (flock 9; printf '%s\t%s\n' "$status" "$line" >> "$state.done") 9> "$state.lock"
    echo "$(date -u +%FT%TZ) worker $1 ends ($status): $line"
    [ "$status" -eq 0 ] || failed=1
  done
  return "$failed"
}

pids=()
for w in $(seq 1 "$workers"); do
  worker "$w" &
  pids+=($!)
done
result=0
for pid in "${pids[@]}"; do wait "$pid" || result=1; done
exit "$result"
