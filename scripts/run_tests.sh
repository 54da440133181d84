#!/usr/bin/env bash
# Quick start 2, and CI (.ci/run): set up, build and pass the whole test suite twice: the Release
# build in ./build, then the same suite built with AddressSanitizer + UndefinedBehaviorSanitizer
# (and LeakSanitizer) in ./build-asan, which fails on any sanitizer report, in a test or in a
# drumdem process a test started (docs/reliability.md). DRUMDEM_SANITIZED=0 runs the Release suite only.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)
seconds() { echo $(( $(date +%s) - $1 )); }

start=$(date +%s)
export DRUMDEM_WERROR=ON  # ./build treats warnings as errors (setup.sh reconfigures one made without)
bash "$here/scripts/setup.sh"
if ! ctest --test-dir "$here/build" --output-on-failure -j "$jobs"; then
  echo "drumdem tests: Release suite FAILED ($(seconds "$start") s)"
  exit 1
fi
echo "drumdem tests: Release suite passed ($(seconds "$start") s with setup and build)"
[ "${DRUMDEM_SANITIZED:-1}" = 1 ] || exit 0

# The sanitized build: -O1 with line tables (fast to build, readable reports), no benchmarks.
start=$(date +%s)
asan="$here/build-asan"
if [ ! -f "$asan/CMakeCache.txt" ]; then
  cmake -S "$here" -B "$asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
        -DDRUMDEM_SANITIZE=address,undefined -DDRUMDEM_BUILD_BENCH=OFF >&2
fi
cmake --build "$asan" -j "$jobs" >&2
# Every report goes to a file in $reports (from child processes too, whose exit status a test may
# not look at); a report also ends its process with a failure status (-fno-sanitize-recover=all).
reports="$asan/sanitizer-reports"
rm -rf "$reports"
mkdir -p "$reports"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:log_path=$reports/asan"
export LSAN_OPTIONS="suppressions=$here/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:log_path=$reports/ubsan"
status=0
# One test is left to the Release suite: DrumRun.HeavierBigDiscsSitFurtherOut, a physics trend over
# four 6-rotation drum runs (~60 s Release, ~340 s sanitized, alone a third of the sanitized suite); the
# same code (fill, settling, rotation, samples, summary) runs sanitized in the other DrumRun tests.
ctest --test-dir "$asan" --output-on-failure -j "$jobs" -E '^DrumRun\.HeavierBigDiscsSitFurtherOut$' || status=1
if [ -n "$(ls -A "$reports")" ]; then
  for r in "$reports"/*; do
    echo "---- sanitizer report $r"
    cat "$r"
  done
  status=1
fi
if [ "$status" -ne 0 ]; then
  echo "drumdem tests: sanitized suite (ASan + UBSan + LSan) FAILED ($(seconds "$start") s with build)"
  exit 1
fi
echo "drumdem tests: sanitized suite (ASan + UBSan + LSan) passed, no sanitizer report ($(seconds "$start") s with build)"
