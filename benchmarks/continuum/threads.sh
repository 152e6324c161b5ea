#!/usr/bin/env bash
# Speed-up of granular-continuum's OpenMP threads (SPEC section 9) on the benchmark grid of that
# section: 2D, dx = 0.086 lambda1, 25 x 17.2 lambda1 (291 x 200 cells), the piston problem at u_p = 20,
# eps = 0.95, u* = 10 with entropy seeds, to t = 1 (shocked gas in the domain). Runs with 1 and 2
# threads alternate (so a change in the machine's load hits both), ROUNDS times; the best of each is
# kept (the machine is shared). Checks that both give the same data; writes THREADS.md next to this
# script. Usage: benchmarks/continuum/threads.sh [ROUNDS]   (default 5)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
cd "$root"
rounds=${1:-5}
bin=build/bin/granular-continuum
[ -x "$bin" ] || { echo "threads.sh: $bin missing: build first" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=(--dim 2 --length 25 --height 17.2 --dx 0.086 --up 20 --eps 0.95 --ustar 10 --perturb 0.1 --perturb-mode entropy
      --seed 1 --t-end 1 --dt-out 0.1 --snapshots 1)
attr() { /usr/bin/python3 -c "import h5py,sys; print(h5py.File(sys.argv[1]).attrs[sys.argv[2]])" "$1" "$2"; }
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
t1=() t2=()
for i in $(seq "$rounds"); do
  for n in 1 2; do
    $bin "${args[@]}" --threads $n --out "$work/t$n.h5" > /dev/null
    w=$(attr "$work/t$n.h5" wall_seconds)
    if [ $n = 1 ]; then t1+=("$w"); else t2+=("$w"); fi
  done
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
same=$(/usr/bin/python3 - "$work/t1.h5" "$work/t2.h5" <<'PY'
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1]), h5py.File(sys.argv[2])
names = []
a.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
print("identical" if all(np.array_equal(a[n][()], b[n][()]) for n in names) else "DIFFERENT")
PY
)
best1=$(printf '%s\n' "${t1[@]}" | sort -g | head -1)
best2=$(printf '%s\n' "${t2[@]}" | sort -g | head -1)
cells=$(( $(attr "$work/t1.h5" nx) * $(attr "$work/t1.h5" ny) ))
steps=$(attr "$work/t1.h5" steps)
speedup=$(/usr/bin/python3 -c "print(f'{$best1 / $best2:.2f}')")
cat > "$here/THREADS.md" <<MD
# granular-continuum: OpenMP speed-up on 2 cores (SPEC section 9)

Produced by \`benchmarks/continuum/threads.sh $rounds\` on $(date -u +%Y-%m-%d) at commit $(git rev-parse --short HEAD),
$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//'), $(nproc) cores, shared with other jobs:
load average $load_before before, $load_after after (a load above 2 means other processes competed for the cores).

Run: \`$bin ${args[*]} --threads N\` ($cells cells, $steps steps), 1 and 2 threads alternating, $rounds rounds.

| threads | wall seconds (each round) | best |
| --- | --- | --- |
| 1 | ${t1[*]} | $best1 |
| 2 | ${t2[*]} | $best2 |

Speed-up (best of 1 thread / best of 2): **$speedup**. Data of the two runs: $same.
MD
echo "wrote $here/THREADS.md (speed-up $speedup, $same)"
