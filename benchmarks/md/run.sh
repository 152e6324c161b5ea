#!/usr/bin/env bash
# Benchmarks of granular-md: runs the cases of cases.sh one at a time,
# each REPS times (default 3; the other paper cases e* once), keeps the fastest run of each (by CPU
# time of the event loop: the machine is shared and its speed varies by tens of per cent between
# runs) and writes benchmarks/md/RESULTS.md from the run statistics stored in the output files.
# Usage: [REPS=3] [MD_BIN=...] benchmarks/md/run.sh [a b c d e10 e15 e090 e080]   (default: all; cases not rerun
# keep their old output)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$root/benchmarks/md/cases.sh"
bin="${MD_BIN:-$root/build/bin/granular-md}"  # (MD_BIN: another build)
work="${MD_BENCH_DIR:-$root/build/benchmarks/md}"  # outputs (not in git)
mkdir -p "$work"
cases=("$@")
[ ${#cases[@]} -eq 0 ] && cases=("${bench_cases[@]}")
cpu_seconds() { /usr/bin/python3 -c "import h5py, sys; print(h5py.File(sys.argv[1]).attrs['simulation_cpu_seconds'])" "$1"; }
for c in "${cases[@]}"; do
  case_args "$c"
  reps=${REPS:-3}
  [[ $c == e* ]] && reps=1
  echo "== case $c (best of $reps): granular-md ${args[*]}" >&2
  rm -f "$work/$c.h5"
  for r in $(seq "$reps"); do
    "$bin" "${args[@]}" --progress on --out "$work/$c.try.h5"
    if [ ! -e "$work/$c.h5" ] || /usr/bin/python3 -c "import sys; sys.exit(not float(sys.argv[1]) < float(sys.argv[2]))" \
         "$(cpu_seconds "$work/$c.try.h5")" "$(cpu_seconds "$work/$c.h5")"; then
      mv "$work/$c.try.h5" "$work/$c.h5"
    else
      rm "$work/$c.try.h5"
    fi
  done
done
/usr/bin/python3 "$root/benchmarks/md/report.py" "$work" "$root/benchmarks/md/RESULTS.md"
