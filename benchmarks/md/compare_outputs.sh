#!/usr/bin/env bash
# Bit-for-bit check of two builds of the engines: runs every granular-md and granular-continuum command
# line of the given workflow profiles (as `snakemake -n -p` prints them) with the binaries of OLD_DIR
# and of NEW_DIR, alternately, each in its own directory with the same relative --out path, and
# compares every pair of outputs: the root attributes with h5py (compare_root.py), all but the timing
# figures and the git commit, which differ by design; then everything else with h5diff, on copies
# whose one timing series (/diagnostics/wall_seconds, MD) is zeroed.
# Usage: [RECORD=benchmarks/md/OUTPUTS.md] benchmarks/md/compare_outputs.sh OLD_DIR NEW_DIR [profile...]
#        (default profiles: ci quick)
# Exit 0 when every output is identical; the list of outputs and the verdicts go to stdout (and, with
# RECORD, to that Markdown file with the date and the git commits of both builds).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
old=$(cd "$1" && pwd) new=$(cd "$2" && pwd)
shift 2
profiles=("$@")
[ ${#profiles[@]} -eq 0 ] && profiles=(ci quick)
work=${COMPARE_DIR:-$(mktemp -d)}
mkdir -p "$work"
status=0
declare -A commits  # per engine: the git commits the two builds record
for profile in "${profiles[@]}"; do
  # the engine command lines of the profile: "rm -f ...; build/bin/ENGINE FLAGS --out PATH 2> LOG"
  (cd "$root" && snakemake -n -p -F --config profile="$profile" 2>/dev/null) |
    sed -n 's|^.*; build/bin/\(granular-[a-z]*\) \(.*\) 2> .*$|\1 \2|p' | sort -u >"$work/$profile.cmds"
  echo "== profile $profile: $(wc -l <"$work/$profile.cmds") engine runs" >&2
  while read -r engine flags; do
    out=$(sed -n 's|.*--out \([^ ]*\).*|\1|p' <<<"$flags")
    for which in old new; do
      dir=$work/$which/$profile
      mkdir -p "$dir/$(dirname "$out")"
      # shellcheck disable=SC2086  # (flags are words without spaces, as snakemake prints them)
      (cd "$dir" && nice -n 10 "${!which}/$engine" $flags >/dev/null 2>&1)
    done
    a=$work/old/$profile/$out b=$work/new/$profile/$out
    verdict=identical
    /usr/bin/python3 "$root/benchmarks/md/compare_root.py" "$a" "$b" "$work/a.h5" "$work/b.h5" || verdict="DIFFERENT (root attributes)"
    h5diff --exclude-attribute / "$work/a.h5" "$work/b.h5" >"$work/diff.txt" 2>&1 ||
      verdict="DIFFERENT (h5diff: $(head -c 300 "$work/diff.txt" | tr '\n' ' '))"
    [[ $verdict == identical ]] || status=1
    echo "$profile $engine $out: $verdict" | tee -a "$work/verdicts"
    commits[$engine]="$(/usr/bin/python3 -c "import h5py, sys
for f in sys.argv[1:]:
    c = h5py.File(f).attrs['git_commit']; print(c.decode() if isinstance(c, bytes) else c)" "$a" "$b" | tr '\n' ' ')"
  done <"$work/$profile.cmds"
done
if [ -n "${RECORD:-}" ]; then
  {
    echo "# Engine outputs of two builds compared bit for bit"
    echo
    echo "Written by \`benchmarks/md/compare_outputs.sh\` on $(date -u +%Y-%m-%d): every granular-md and granular-continuum"
    echo "command line of the profiles ${profiles[*]} (as \`snakemake -n -p\` prints them), run with two builds"
    for engine in "${!commits[@]}"; do
      read -r old_commit new_commit <<<"${commits[$engine]}"
      echo "(${engine}: commit $old_commit, and $new_commit),"
    done
    echo "each in its own directory with the same relative paths. Data and attributes compared with h5diff, root"
    echo "attributes with h5py, all but the timing figures and the git commit (and the MD series"
    echo "/diagnostics/wall_seconds). $(grep -c ': identical$' "$work/verdicts") of $(wc -l <"$work/verdicts") outputs identical."
    echo
    sed 's/^/    /' "$work/verdicts"
  } >"$RECORD"
fi
[ -z "${COMPARE_DIR:-}" ] && rm -rf "$work"
exit $status
