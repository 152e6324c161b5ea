#!/usr/bin/env bash
# Benchmarks of granular-md (issue 3, "Performance"): runs the cases of cases.sh one at a time and
# writes benchmarks/md/RESULTS.md from the run statistics stored in each output file.
# Usage: benchmarks/md/run.sh [a b c d e10 e15 e090 e080]   (default: all; cases not rerun keep
# their old output)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$root/benchmarks/md/cases.sh"
bin="$root/build/bin/granular-md"
work="${MD_BENCH_DIR:-$root/build/benchmarks/md}"  # outputs (not in git)
mkdir -p "$work"
cases=("$@")
[ ${#cases[@]} -eq 0 ] && cases=("${bench_cases[@]}")
for c in "${cases[@]}"; do
  case_args "$c"
  echo "== case $c: granular-md ${args[*]}" >&2
  "$bin" "${args[@]}" --progress on --out "$work/$c.h5"
done
/usr/bin/python3 "$root/benchmarks/md/report.py" "$work" "$root/benchmarks/md/RESULTS.md"
