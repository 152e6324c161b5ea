# The benchmark cases of granular-md, sourced by run.sh and compare.sh: case_args C sets the array
# args to the granular-md flags of case C (common: seed 1, reflective walls).
#   (a) equilibrium dilute gas, N = 30,000, eta = 0.012
#   (b) equilibrium dense gas,  N = 30,000, eta = 0.3
#   (c) the paper case u_p = 20, eps = 0.95, u* = 10, N = 30,000, to t = 6
#   (d) N = 10^6 dilute, a short run (cost per collision against (a))
#   e10 e15 e090 e080: the other paper cases (u_p = 10, 15 at eps = 0.95; eps = 0.90, 0.80 at
#   u_p = 20), one seed each, for the projection of the whole paper ensemble
bench_cases=(a b c d e10 e15 e090 e080)
case_args() {
  local paper=(--n 30000 --eta 0.012 --ly 17.2 --ustar 10 --t-therm 20 --t-end 6 --dt-out 0.05 --dx 0.5
               --snapshots 0.3,1.5,2.7,3.9)
  case "$1" in
    a) args=(--n 30000 --eta 0.012 --ly 17.2 --eps 1 --up 0 --t-therm 20 --t-end 40 --dt-out 1 --snapshots 100) ;;
    b) args=(--n 30000 --eta 0.3 --ly 200 --eps 1 --up 0 --t-therm 20 --t-end 40 --dt-out 1 --dx 5 --snapshots 100) ;;
    c) args=("${paper[@]}" --up 20 --eps 0.95) ;;
    d) args=(--n 1000000 --eta 0.012 --ly 100 --eps 1 --up 0 --t-therm 1 --t-end 1 --dt-out 1 --dx 5 --snapshots 100) ;;
    e10) args=("${paper[@]}" --up 10 --eps 0.95) ;;
    e15) args=("${paper[@]}" --up 15 --eps 0.95) ;;
    e090) args=("${paper[@]}" --up 20 --eps 0.90) ;;
    e080) args=("${paper[@]}" --up 20 --eps 0.80) ;;
    *) echo "unknown case $1" >&2; return 2 ;;
  esac
  args+=(--walls reflective --seed 1)
}
