#!/usr/bin/env bash
# Benchmarks of granular-md (issue 3, "Performance"): runs the four cases one at a time and writes
# benchmarks/md/RESULTS.md from the run statistics stored in each output file.
#   (a) equilibrium dilute gas, N = 30,000, eta = 0.012
#   (b) equilibrium dense gas,  N = 30,000, eta = 0.3
#   (c) the paper case u_p = 20, eps = 0.95, u* = 10, N = 30,000, to t = 6 (takes minutes)
#   (d) N = 10^6 dilute, a short run (cost per collision against (a))
#   e10 e15 e090 e080: the other paper cases (u_p = 10, 15 at eps = 0.95; eps = 0.90, 0.80 at
#   u_p = 20), one seed each, for the projection of the whole paper ensemble
# Usage: benchmarks/md/run.sh [a b c d e10 e15 e090 e080]   (default: all; cases not rerun keep
# their old output)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin="$root/build/bin/granular-md"
work="${MD_BENCH_DIR:-$root/build/benchmarks/md}"  # outputs (not in git)
mkdir -p "$work"
cases=("$@")
[ ${#cases[@]} -eq 0 ] && cases=(a b c d e10 e15 e090 e080)
paper=(--n 30000 --eta 0.012 --ly 17.2 --ustar 10 --t-therm 20 --t-end 6 --dt-out 0.05 --dx 0.5 --snapshots 0.3,1.5,2.7,3.9)
common=(--walls reflective --seed 1 --progress on)
for c in "${cases[@]}"; do
  case "$c" in
    a) args=(--n 30000 --eta 0.012 --ly 17.2 --eps 1 --up 0 --t-therm 20 --t-end 40 --dt-out 1 --snapshots 100) ;;
    b) args=(--n 30000 --eta 0.3 --ly 200 --eps 1 --up 0 --t-therm 20 --t-end 40 --dt-out 1 --dx 5 --snapshots 100) ;;
    c) args=(--n 30000 --eta 0.012 --ly 17.2 --eps 0.95 --ustar 10 --up 20 --t-therm 20 --t-end 6 --dt-out 0.05
             --dx 0.5 --snapshots 0.3,1.5,2.7,3.9) ;;
    d) args=(--n 1000000 --eta 0.012 --ly 100 --eps 1 --up 0 --t-therm 1 --t-end 1 --dt-out 1 --dx 5 --snapshots 100) ;;
    e10) args=("${paper[@]}" --up 10 --eps 0.95) ;;
    e15) args=("${paper[@]}" --up 15 --eps 0.95) ;;
    e090) args=("${paper[@]}" --up 20 --eps 0.90) ;;
    e080) args=("${paper[@]}" --up 20 --eps 0.80) ;;
    *) echo "unknown case $c" >&2; exit 2 ;;
  esac
  echo "== case $c: granular-md ${args[*]}" >&2
  "$bin" "${args[@]}" "${common[@]}" --out "$work/$c.h5"
done
/usr/bin/python3 "$root/benchmarks/md/report.py" "$work" "$root/benchmarks/md/RESULTS.md"
