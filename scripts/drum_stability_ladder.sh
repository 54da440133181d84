#!/usr/bin/env bash
# The largest stable dt/t_c(1 m/s) of each fixed-step integrator in the drum itself
# (docs/verification.md "Stability in the drum"; issue #10 item 6): runs SCENE (settling, spin-up,
# flow) up a ladder of time_step.fraction_of_tc per integrator and fill seed, the gate skipped (it
# would refuse the coarse steps), one thread, and stops a seed at its first failure. When the first
# rung fails already, the seed goes down the finer rungs of LADDER_BELOW until one passes. Per rung
# it records passed, or the failure message with the phase (settling, spin-up, flow) and the time.
# Adaptive integrators have no such bound: their step follows their tolerance, and dt is only
# their output interval.
#
# Usage: scripts/drum_stability_ladder.sh SCENE OUT_DIR [extra --set key=value ...]
# Environment: INTEGRATORS (default: the five fixed-step ones), SEEDS (default "1 2"),
#   LADDER (default "0.05 0.07 0.1 0.12 0.15 0.2"; scene validation refuses steps above 0.2),
#   LADDER_BELOW (default "0.035 0.025 0.02 0.015 0.01", fine to finer),
#   DRUMDEM (default build/src/cli/drumdem).
# Output: one line per rung on stdout and in OUT_DIR/ladder.tsv (integrator, seed, dt/t_c, result,
#   phase, t_s, message); each rung's run and log in OUT_DIR/<integrator>/seed<S>/<dt/t_c>/. A rung
#   whose result file exists is not run again, so an interrupted ladder resumes.
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 SCENE OUT_DIR [--set key=value ...]" >&2
  exit 2
fi
scene=$1
out=$2
shift 2
exe=${DRUMDEM:-build/src/cli/drumdem}
integrators=${INTEGRATORS:-verlet gear5 gear6 odeint-rkn arkode-fixed}
seeds=${SEEDS:-1 2}
ladder=${LADDER:-0.05 0.07 0.1 0.12 0.15 0.2}
below=${LADDER_BELOW:-0.035 0.025 0.02 0.015 0.01}
mkdir -p "$out"

# The phase of a failure at time t, from the run's log: no "settled at" line yet is settling;
# then spin-up until t0 + drum.spin_up_s (both printed on stderr), flow after.
phase_of() {
  local log=$1 t=$2 t0 spin
  t0=$(sed -n 's/^drumdem run: settled at t = \([^ ]*\) s.*/\1/p' "$log")
  [ -z "$t0" ] && { echo settling; return; }
  [ -z "$t" ] && { echo "after settling (the message gives no time)"; return; }
  spin=$(sed -n 's/^spin_up_s = \([^ ]*\)$/\1/p' "$log" | head -1)
  python3 -c "print('spin-up' if $t < $t0 + $spin else 'flow')"
}

rung() {  # integrator seed fraction -> writes DIR/result.tsv
  local integ=$1 seed=$2 f=$3 dir="$out/$1/seed$2/$3" rc=0 result phase t msg
  shift 3
  mkdir -p "$dir"
  nice -n 5 "$exe" run "$scene" --set integrator="$integ" --set fill.seed="$seed" \
    --set time_step.fraction_of_tc="$f" --set output.checkpoint_every_rotations=0 "$@" \
    --no-verify --threads 1 --overwrite --out "$dir" >/dev/null 2>"$dir/run.log" || rc=$?
  if [ $rc -eq 0 ]; then
    result=passed
    t=$(jq -r '.simulated_time_s' "$dir/summary.json")
    phase=$(grep -q 'not settled within' "$dir/run.log" && echo "flow (not settled)" || echo flow)
    msg="ran through: $(jq -r '.rotations' "$dir/summary.json") rotations"
  elif [ $rc -eq 3 ]; then
    result=failed
    msg=$(sed -n 's/^drumdem: unstable run: //p' "$dir/run.log" | tail -1)
    t=$(sed -n 's/^t = \([0-9.e+-]*\) s.*/\1/p' <<<"$msg")
    phase=$(phase_of "$dir/run.log" "$t")
  else
    result="error (exit $rc)"
    msg=$(tail -1 "$dir/run.log")
    t=""
    phase=""
  fi
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$integ" "$seed" "$f" "$result" "$phase" "$t" "$msg" >"$dir/result.tsv"
}

passes() {  # integrator seed fraction [--set ...]: runs the rung unless done, prints it, passed?
  local result="$out/$1/seed$2/$3/result.tsv"
  [ -f "$result" ] || rung "$@"
  cat "$result"
  [ "$(cut -f4 "$result")" = passed ]
}

for integ in $integrators; do
  for seed in $seeds; do
    first=yes
    for f in $ladder; do
      passes "$integ" "$seed" "$f" "$@" || break
      first=no
    done
    if [ $first = yes ]; then
      for f in $below; do
        ! passes "$integ" "$seed" "$f" "$@" || break
      done
    fi
  done
done | tee "$out/ladder.tsv.part"
{
  printf 'integrator\tseed\tdt_over_tc\tresult\tphase\tt_s\tmessage\n'
  cat "$out/ladder.tsv.part"
} >"$out/ladder.tsv"
rm "$out/ladder.tsv.part"
