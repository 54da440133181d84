#!/usr/bin/env bash
# Compares the drum step rate of two drumdem builds on one machine, alternating them so that both
# see the same load (docs/performance.md). Prints one line per run and the medians and the median
# of the pairwise new/old ratios.
# Usage: compare_rates.sh OLD_EXE NEW_EXE [THREADS=1] [ALTERNATIONS=8] [STEPS=4000]
# BENCH_ARGS (environment): more arguments for both, e.g. "--set time_step.fraction_of_tc=0.02".
set -euo pipefail
old=$1 new=$2 threads=${3:-1} n=${4:-8} steps=${5:-4000}
rate() { "$1" bench ${BENCH_ARGS:-} --threads "$threads" --steps "$steps" --repeats 3 2>&1 |
  grep -oE '^ +[0-9.e+]+ particle-steps/s' | awk '{print $1}'; }
olds=() news=() ratios=()
for k in $(seq "$n"); do
  o=$(rate "$old"); w=$(rate "$new")
  olds+=("$o"); news+=("$w"); ratios+=("$(awk -v a="$w" -v b="$o" 'BEGIN{printf "%.4f", a/b}')")
  echo "run $k: old $o, new $w particle-steps/s (new/old ${ratios[-1]})"
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END{print (NR%2 ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2)}'; }
echo "threads $threads, $n alternations, $steps steps: old median $(median "${olds[@]}"), new median" \
  "$(median "${news[@]}"), median new/old $(median "${ratios[@]}")"
