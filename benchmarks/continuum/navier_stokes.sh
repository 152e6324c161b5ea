#!/usr/bin/env bash
# Speed of the Navier–Stokes model of granular-continuum against Euler on the same grids (SPEC
# section 10): the 1D paper run (1538 cells, dx = d) and the 2D paper grid (dx = 0.343, 60 x 17.2),
# u_p = 20, eps = 0.95, u* = 10, to t = 6; best of three runs each. Counts hyperbolic cell updates
# (steps x cells) per wall second, so the NS rate includes its RKL2 stages; also the mean number of
# RKL2 stages per step. Writes NAVIER_STOKES.md next to this script.
# Usage: benchmarks/continuum/navier_stokes.sh
set -euo pipefail
source "$(dirname "$0")/setup.sh"
paper=(--eps 0.95 --ustar 10 --up 20 --eta 0.012 --t-end 6 --dt-out 0.05)
best() {  # output, command...: the best cell-update rate of three runs
  local out=$1; shift
  local r=0
  for i in 1 2 3; do
    "$@" --out "$out" > /dev/null
    r=$(/usr/bin/python3 -c "print(max($r, $(attr "$out" cell_updates_per_second)))")
  done
  echo "$r"
}
rows=""
for grid in "1D, 1538 cells (dx = d):--dim 1 --length 60 --dx 0.039" \
            "2D, 175 x 50 (dx = 0.343):--dim 2 --length 60 --height 17.2 --dx 0.343 --perturb 0.10 --seed 1"; do
  name=${grid%%:*}; read -r -a flags <<< "${grid#*:}"
  e=$(best "$work/e.h5" $bin "${flags[@]}" "${paper[@]}" --model euler)
  n=$(best "$work/n.h5" $bin "${flags[@]}" "${paper[@]}" --model navier-stokes)
  stages=$(/usr/bin/python3 -c "import h5py; a=h5py.File('$work/n.h5').attrs; print(f\"{a['diffusion_stages']/a['steps']:.2f}\")")
  steps_e=$(attr "$work/e.h5" steps); steps_n=$(attr "$work/n.h5" steps)
  rows+=$(printf '| %s | %.3g (%s steps) | %.3g (%s steps) | %.2f | %s |' "$name" "$e" "$steps_e" "$n" "$steps_n" \
    "$(/usr/bin/python3 -c "print($e / $n)")" "$stages")$'\n'
done
{
  echo "# Navier–Stokes against Euler: speed"
  echo
  echo "Written by \`benchmarks/continuum/navier_stokes.sh\` on $(date -u +%Y-%m-%d), commit $(git rev-parse --short HEAD),"
  echo "$(nproc) cores, load average $(cut -d' ' -f1 /proc/loadavg) at the end. u_p = 20, ε = 0.95, u* = 10, to t = 6; best of three."
  echo
  echo "| grid | Euler cell updates/s | NS cell updates/s | Euler/NS time per cell update | RKL2 stages per step |"
  echo "| --- | --- | --- | --- | --- |"
  printf '%s' "$rows"
} > "$here/NAVIER_STOKES.md"
cat "$here/NAVIER_STOKES.md"
