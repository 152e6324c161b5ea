#!/usr/bin/env bash
# Two granular-md binaries on the same cases, run alternately (so that both see the same load on a
# shared machine), each case REPS times: prints the best and the median CPU ns per collision.
# Usage: benchmarks/md/compare.sh OLD_BIN NEW_BIN [REPS] [cases...]   (default: 3; a b c)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$root/benchmarks/md/cases.sh"
old=$1 new=$2 reps=${3:-3}
shift $(( $# < 3 ? $# : 3 ))
cases=("$@")
[ ${#cases[@]} -eq 0 ] && cases=(a b c)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for c in "${cases[@]}"; do
  case_args "$c"
  for r in $(seq "$reps"); do
    for which in old new; do
      bin=${!which}
      "$bin" "${args[@]}" --out "$work/$which.h5" 2>/dev/null
      /usr/bin/python3 -c "import h5py, sys; a = h5py.File(sys.argv[1]).attrs
print(1e9 * a['simulation_cpu_seconds'] / a['n_collisions'])" "$work/$which.h5" >> "$work/$c.$which"
    done
  done
  /usr/bin/python3 - "$c" "$work/$c.old" "$work/$c.new" <<'PY'
import statistics, sys
c, old, new = sys.argv[1], [float(x) for x in open(sys.argv[2])], [float(x) for x in open(sys.argv[3])]
print(f"({c}) ns/collision, best (median) of {len(old)}: old {min(old):.0f} ({statistics.median(old):.0f})"
      f" -> new {min(new):.0f} ({statistics.median(new):.0f}); speed-up {min(old) / min(new):.2f}x")
PY
done
