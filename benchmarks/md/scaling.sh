#!/usr/bin/env bash
# Cost per collision against N (do the event queue and cells scale?): the dilute
# equilibrium gas of cases (a) and (d), eta = 0.012, in a square box, at each N, REPS rounds
# (default 3) over all N in turn, so that every N sees the machine's same phases. Keeps every run's
# statistics and writes benchmarks/md/SCALING.md (scaling_report.py): the best and median CPU ns per
# collision against N, beside the machine's latency at the hot data's size (MEMORY.md).
# With INSTRUCTIONS=1 it also counts the event loop's instructions per collision under callgrind
# (deterministic, blind to the memory system) at N = 3e5, 1e6, 3e6 over t = 0.4 (about 2-5 min each).
# Usage: [REPS=3] [INSTRUCTIONS=0|1] [MD_BIN=...] benchmarks/md/scaling.sh [N...]
#        (default N: 10000 30000 100000 300000 1000000 3000000 10000000)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin="${MD_BIN:-$root/build/bin/granular-md}"
work="${MD_BENCH_DIR:-$root/build/benchmarks/md}/scaling"
sizes=("$@")
[ ${#sizes[@]} -eq 0 ] && sizes=(10000 30000 100000 300000 1000000 3000000 10000000)
rm -rf "$work" && mkdir -p "$work"
for r in $(seq "${REPS:-3}"); do
  for n in "${sizes[@]}"; do
    # square box (n1 lambda1^2 = 10.0306 at eta = 0.012, SPEC section 1); at least 1.5e6 collisions
    # (N t / 2 at one collision per disk per unit time), half of the time thermalisation
    read -r ly half < <(/usr/bin/python3 -c "import math, sys; n = int(sys.argv[1])
print(f'{math.sqrt(n / 10.0306):.6g} {max(1.0, 1.5e6 / n):.6g}')" "$n")
    args=(--n "$n" --eta 0.012 --ly "$ly" --eps 1 --up 0 --t-therm "$half" --t-end "$half" --dt-out "$half"
          --dx 5 --snapshots 1e9 --walls reflective --seed "$r")
    echo "== N = $n, round $r: granular-md ${args[*]}" >&2
    "$bin" "${args[@]}" --out "$work/n$n.r$r.h5"
  done
done
if [ "${INSTRUCTIONS:-0}" = 1 ]; then
  for n in 300000 1000000 3000000; do
    ly=$(/usr/bin/python3 -c "import math, sys; print(f'{math.sqrt(int(sys.argv[1]) / 10.0306):.6g}')" "$n")
    echo "== callgrind, N = $n" >&2
    valgrind --tool=callgrind --callgrind-out-file=/dev/null --toggle-collect='granular::md::Simulation::advance_to*' \
      "$bin" --n "$n" --eta 0.012 --ly "$ly" --eps 1 --up 0 --t-therm 0.2 --t-end 0.2 --dt-out 0.2 --dx 5 \
      --snapshots 1e9 --walls reflective --seed 1 --timing off --progress off --out "$work/cg$n.h5" 2> "$work/cg$n.log"
  done
fi
/usr/bin/python3 "$root/benchmarks/md/scaling_report.py" "$work" "$root/benchmarks/md/SCALING.md"
