#!/usr/bin/env bash
# Two granular-md binaries on the same cases, run alternately (so that both see the same load on a
# shared machine), each case REPS times: prints the best and the median CPU ns per collision, and
# appends them to benchmarks/md/COMPARE.md with the git commits the binaries were built from.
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
  /usr/bin/python3 - "$c" "$work/$c.old" "$work/$c.new" "$work/old.h5" "$work/new.h5" <<'PY' | tee -a "$work/lines"
import statistics, sys
import h5py
c, old, new = sys.argv[1], [float(x) for x in open(sys.argv[2])], [float(x) for x in open(sys.argv[3])]
commit = [h5py.File(f).attrs["git_commit"] for f in sys.argv[4:6]]
commit = [x.decode() if isinstance(x, bytes) else str(x) for x in commit]
print(f"| ({c}) | {commit[0][:10]} | {min(old):.0f} ({statistics.median(old):.0f}) | {commit[1][:10]} | "
      f"{min(new):.0f} ({statistics.median(new):.0f}) | {min(old) / min(new):.2f}x | {len(old)} |")
PY
done
{
  echo
  echo "## $(date -u +%Y-%m-%d) ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores)"
  echo
  echo "| case | old commit | old ns/coll. best (median) | new commit | new ns/coll. best (median) | speed-up (best) | runs |"
  echo "| --- | --- | --- | --- | --- | --- | --- |"
  cat "$work/lines"
} >> "$root/benchmarks/md/COMPARE.md"
