#!/usr/bin/env bash
# Bounded fuzzing (docs/reliability.md): builds the libFuzzer targets of fuzz/ with clang 14 in
# ./build-fuzz (-DDRUMDEM_FUZZ=ON: libFuzzer + ASan + UBSan) and runs each for SECONDS (default 60)
# from its seed corpus fuzz/corpus/<target> (read only; the inputs it adds go to
# build-fuzz/corpus/<target>). Prints the executions per target. An input that crashes, hangs or
# makes a sanitizer report is saved in build-fuzz/findings/<target>/ and the script fails: copy it
# to fuzz/regressions/<target>/ (the ctest FuzzRegressions tests feed it to the normal reader) and fix.
#   bash scripts/fuzz.sh [SECONDS] [TARGET...]     targets: fuzz_scene fuzz_cases fuzz_checkpoint
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_scene fuzz_cases fuzz_checkpoint)

bash "$here/scripts/setup.sh"  # the build's Debian packages (and the Release build)
missing=()
for p in clang-14 libclang-rt-14-dev libomp-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

build="$here/build-fuzz"
jobs=$(nproc 2>/dev/null || echo 2)
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$here" -B "$build" -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
        -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
        -DDRUMDEM_FUZZ=ON -DDRUMDEM_BUILD_TESTS=OFF -DDRUMDEM_BUILD_BENCH=OFF >&2
fi
cmake --build "$build" -j "$jobs" --target "${targets[@]}" >&2

failed=0
summary=""
for t in "${targets[@]}"; do
  mkdir -p "$build/corpus/$t" "$build/findings/$t"
  log="$build/$t.log"
  echo "drumdem fuzz: $t for $seconds s" >&2
  dict=()
  [ -f "$here/fuzz/$t.dict" ] && dict=(-dict="$here/fuzz/$t.dict")
  set +e
  ASAN_OPTIONS="detect_leaks=1:halt_on_error=1" UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
    "$build/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 "${dict[@]}" \
    -print_final_stats=1 -artifact_prefix="$build/findings/$t/" "$build/corpus/$t" "$here/fuzz/corpus/$t" \
    > "$log" 2>&1
  rc=$?
  set -e
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1)
  line="$t: ${runs:-?} executions in $seconds s ($cov)"
  if [ "$rc" -ne 0 ]; then
    failed=1
    line="$line: FINDING (exit $rc), inputs in $build/findings/$t/, log $log"
  fi
  summary="$summary$line"$'\n'
done
printf '%s' "$summary"
if [ "$failed" -ne 0 ]; then
  echo "drumdem fuzz: FINDINGS (see above)"
  exit 1
fi
echo "drumdem fuzz: no finding"
