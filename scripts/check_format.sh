#!/usr/bin/env bash
# ctest Format.SourcesFollowClangFormat: every C++ file of the project follows .clang-format.
# Usage: check_format.sh CLANG_FORMAT. Names the files that differ and fails if there are any;
# `clang-format -i FILE` mends one.
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
mapfile -d '' files < <(find src integrators verification tests bench fuzz -type f \
  \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) -print0)
if ! report=$("$1" --dry-run --Werror "${files[@]}" 2>&1); then
  echo "not in .clang-format style (clang-format -i FILE mends one):"
  printf '%s\n' "$report" | grep -o '^[^:]*\.[ch]pp' | sort -u | sed 's/^/  /'
  exit 1
fi
echo "all ${#files[@]} C++ sources follow .clang-format"
