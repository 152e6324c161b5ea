#!/usr/bin/env bash
# Benchmark of the continuum engine granular-continuum: cell updates per second on a 2D
# 256x256 piston problem with the granular EOS and the cooling source, and the wall times of the
# paper-scale runs (SPEC section 4) to t = 6 at u_p = 20, eps = 0.95, u* = 10; writes RESULTS.md
# and the figures next to this script. Usage: benchmarks/continuum/run.sh [--skip-fine]
set -euo pipefail
source "$(dirname "$0")/setup.sh"

# 1. Throughput: 256 x 256 cells (60 x 60 lambda1), piston problem, 2D perturbations, to t = 1.
bench=(--dim 2 --length 60 --height 60 --cells 256 --t-end 1 --dt-out 0.5 --snapshots 1)
rates=()
for i in 1 2 3; do
  $bin "${bench[@]}" --out "$work/bench.h5" > /dev/null
  rates+=("$(attr "$work/bench.h5" cell_updates_per_second)")
done
best=$(printf '%s\n' "${rates[@]}" | sort -g | tail -1)
median=$(printf '%s\n' "${rates[@]}" | sort -g | sed -n 2p)

# 2. Paper-scale runs.
paper=(--eps 0.95 --ustar 10 --up 20 --eta 0.012 --t-end 6 --dt-out 0.05)
row() {  # name, output, command...
  local name=$1 out=$2; shift 2
  "$@" --out "$out" > /dev/null
  printf '| %s | %s x %s | %s | %.1f | %.3g |\n' "$name" "$(attr "$out" nx)" "$(attr "$out" ny)" \
    "$(attr "$out" steps)" "$(attr "$out" wall_seconds)" "$(attr "$out" cell_updates_per_second)"
}
rows=$(row "1D, 60 lambda1, dx = 0.039 (= d)" "$work/p1.h5" $bin --dim 1 --length 60 --dx 0.039 "${paper[@]}")
rows+=$'\n'$(row "2D, 60 x 17.2 lambda1, dx = 0.343" "$work/p2.h5" $bin --dim 2 --length 60 --height 17.2 --dx 0.343 \
  --perturb 0.10 --perturb-cell 0.5 --seed 1 --snapshots 0.3,1.5,2.7,3.9 "${paper[@]}")
rows+=$'\n'$(row "2D, 2x finer (dx = 0.1715, 4x the cells)" "$work/p2f2.h5" $bin --dim 2 --length 60 --height 17.2 \
  --dx 0.1715 --perturb 0.10 --perturb-cell 0.5 --seed 1 --snapshots 0.3,1.5,2.7,3.9 "${paper[@]}")
if [ "${1:-}" != "--skip-fine" ]; then
  rows+=$'\n'$(row "2D, 4x finer (dx = 0.08575, 16x the cells)" "$work/p2f4.h5" $bin --dim 2 --length 60 --height 17.2 \
    --dx 0.08575 --perturb 0.10 --perturb-cell 0.5 --seed 1 --snapshots 0.3,1.5,2.7,3.9 "${paper[@]}")
fi
# 3. 1D sensitivity and the other cases of the paper (1D, cheap).
base=(--dim 1 --length 60 --eta 0.012 --t-end 6 --dt-out 0.05)
for c in "dx2d:--up 20 --eps 0.95 --ustar 10 --dx 0.078" "dxhalf:--up 20 --eps 0.95 --ustar 10 --dx 0.0195" \
         "mc:--up 20 --eps 0.95 --ustar 10 --dx 0.039 --limiter mc" "hlle:--up 20 --eps 0.95 --ustar 10 --dx 0.039 --riemann hlle" \
         "up10:--up 10 --eps 0.95 --ustar 10 --dx 0.039" "up15:--up 15 --eps 0.95 --ustar 10 --dx 0.039" \
         "eps0.90:--up 20 --eps 0.90 --ustar 10 --dx 0.039" "eps0.80:--up 20 --eps 0.80 --ustar 10 --dx 0.039" \
         "ustar0:--up 20 --eps 0.95 --ustar 0 --dx 0.039" "ustar0_cut:--up 20 --eps 0.95 --ustar 0 --dx 0.039 --eta-elastic 0.7"; do
  name=${c%%:*}
  # shellcheck disable=SC2086
  $bin "${base[@]}" ${c#*:} --out "$work/$name.h5" > /dev/null 2> "$work/$name.log" || true
done
cases=$(/usr/bin/python3 "$here/fronts.py" "u_p = 20, eps = 0.95, dx = d=$work/p1.h5" "dx = 2d=$work/dx2d.h5" \
  "dx = d/2=$work/dxhalf.h5" "MC limiter=$work/mc.h5" "HLLE=$work/hlle.h5" "u_p = 10=$work/up10.h5" \
  "u_p = 15=$work/up15.h5" "eps = 0.90=$work/eps0.90.h5" "eps = 0.80=$work/eps0.80.h5" \
  "u* = 0=$work/ustar0.h5" "u* = 0, --eta-elastic 0.7=$work/ustar0_cut.h5")
ustar0_log=$(cat "$work/ustar0.log")
fronts=$(MPLBACKEND=Agg /usr/bin/python3 "$here/plot.py" "$work/p1.h5" "$work/p2.h5" "$here")

cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')
cat > "$here/RESULTS.md" <<MD
# granular-continuum benchmark

Produced by \`benchmarks/continuum/run.sh\` on $(date -u +%Y-%m-%d) at commit $(git rev-parse --short HEAD),
$cpu, one core (the machine was shared; rates vary by ~20 % between runs).
Scheme: unsplit MUSCL-Hancock, van Leer limiter, hybrid Riemann solver (HLLC, HLLE across strong shocks and where HLLC fails positivity), granular EOS, Strang-split cooling, CFL 0.4.

## Throughput, 2D 256 x 256

Piston problem (60 x 60 lambda1, u_p = 20, eps = 0.95, u* = 10, perturbations sigma = 0.1) to t = 1:
three runs $(printf "%.3g " "${rates[@]}")cell updates/s; median **$(printf '%.3g' "$median")**, best $(printf '%.3g' "$best").
Reference: ~4e6 zone-cycles/s per core for a widely used Godunov code (2D, PLM + HLLC + VL2).
(Command: \`$bin ${bench[*]} --out bench.h5\`.)

## Paper-scale runs to t = 6 (u_p = 20, eps = 0.95, u* = 10, eta1 = 0.012)

| run | cells | steps | wall seconds | cell updates/s |
| --- | --- | --- | --- | --- |
$rows

## Shock front of the 1D runs (defaults u_p = 20, eps = 0.95, u* = 10, dx = 0.039, to t = 6)

Front: largest x with T >= (T1 + T_peak)/2. Each row changes one flag of the paper case. A "first
max" at t_end means the front never stopped; a negative minimum speed is a pullback.

$cases

u* = 0 without a cut-off: \`$ustar0_log\`

## What the 1D paper case shows

Figure: \`xt_1d.png\` (temperature and density on the x–t plane, piston frame); 2D: \`snapshots_2d.png\`.

\`\`\`
$fronts
\`\`\`
MD
echo "wrote $here/RESULTS.md"
