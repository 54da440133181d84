#!/usr/bin/env bash
# Quick start 1: set up, build and run the main job.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$here/scripts/setup.sh"
exec "$here/build/src/cli/drumdem" collide --cases "$here/tests/data/public_cases.json" "$@"
