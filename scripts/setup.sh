#!/usr/bin/env bash
# Installs what drumdem needs from Debian 12 packages (only what is missing), then configures and
# builds it in ./build. Idempotent: a second run installs nothing and rebuilds incrementally.
# Sourced by run_main.sh and run_tests.sh; may be run alone.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

packages=(
  build-essential cmake pkg-config libcairo2-dev gnuplot-nox python3-vtk9 clang-format
  libsundials-dev libboost-dev libgsl-dev
  libgtest-dev libbenchmark-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  libopenmpi-dev openmpi-bin
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "drumdem setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

jobs=$(nproc 2>/dev/null || echo 2)
# DRUMDEM_WERROR=ON (set by run_tests.sh): warnings are errors in the tested build, also when
# run_main.sh configured ./build first (without it); unset, an existing ./build keeps its setting.
cache="$here/build/CMakeCache.txt"
if [ ! -f "$cache" ]; then
  cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release -DDRUMDEM_WERROR="${DRUMDEM_WERROR:-OFF}" >&2
elif [ -n "${DRUMDEM_WERROR:-}" ] && ! grep -qx "DRUMDEM_WERROR:BOOL=${DRUMDEM_WERROR}" "$cache"; then
  cmake -S "$here" -B "$here/build" -DDRUMDEM_WERROR="$DRUMDEM_WERROR" >&2
fi
cmake --build "$here/build" -j "$jobs" >&2
