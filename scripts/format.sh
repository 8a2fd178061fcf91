#!/usr/bin/env bash
# clang-format (clang-format-14, Debian's; style in .clang-format) over the project's C++ files.
# Usage: scripts/format.sh [--check] [FILE...]
#   without --check: rewrites the files in place;
#   --check: changes nothing, lists each file that is not formatted and exits 1 if any is;
#            without FILEs it also fails on a merge's conflict markers left in any tracked file.
# Without FILEs: every C++ file git tracks (the fuzz corpora aside).
set -euo pipefail
cd "$(dirname "$0")/.."
check=0
if [[ ${1:-} == --check ]]; then
  check=1
  shift
fi
format=${CLANG_FORMAT:-clang-format-14}
command -v "$format" >/dev/null ||
  { echo "format.sh: $format not found (Debian: clang-format-14; scripts/install-deps.sh)" >&2; exit 2; }
if (($#)); then
  files=("$@")
else
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.hpp.in' | grep -v '^tests/fuzz/corpus/')
fi
if ((check)); then
  bad=0
  if ! (($#)) && git grep -nE '^(<<<<<<<|>>>>>>>) ' -- . ':!tests/fuzz/corpus' >&2; then
    echo "format.sh: conflict markers of a merge left in the files above" >&2
    bad=1
  fi
  for f in "${files[@]}"; do
    if ! "$format" --dry-run --Werror "$f" >/dev/null 2>&1; then
      echo "not formatted: $f (scripts/format.sh $f)" >&2
      bad=1
    fi
  done
  exit "$bad"
fi
"$format" -i "${files[@]}"
