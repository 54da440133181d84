#!/usr/bin/env bash
# Quick start 1: set up, build and run the main job: the study's S-type drum (built-in scene,
# 3 rotations at 150 rpm after settling) with a progress bar; pictures and summary.json in
# ./drumdem-out. Extra arguments go to `drumdem run` (e.g. --set output.rotations=10).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$here/scripts/setup.sh"
# --overwrite: a second quick start replaces the first one's results (a fresh run refuses a used folder).
"$here/build/src/cli/drumdem" run --out drumdem-out --overwrite "$@"
echo "drumdem: pictures: drumdem-out/final.png, drumdem-out/timeseries.png; numbers: drumdem-out/summary.json"
