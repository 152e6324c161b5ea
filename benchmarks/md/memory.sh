#!/usr/bin/env bash
# The machine's memory latency and memory-level parallelism (benchmarks/md/memory_chase.cpp), written
# to benchmarks/md/MEMORY.md with the machine, the date and the commit: the yardstick of the MD event
# loop's cost at large N (benchmarks/md/LOG.md, 2026-12-12).
# Usage: [MD_CHASE_BIN=...] benchmarks/md/memory.sh [MAX_MB] [HOPS]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin="${MD_CHASE_BIN:-$root/build/bin/md-memory-chase}"
out="$root/benchmarks/md/MEMORY.md"
tmp="$out.tmp"
{
  echo "# Memory latency and parallelism (\`benchmarks/md/memory.sh\`)"
  echo
  echo "$(date -u +%Y-%m-%d), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores," \
       "commit $(git -C "$root" rev-parse --short=10 HEAD), \`md-memory-chase ${*:-256 4000000}\`:"
  echo
  echo '```'
  "$bin" "$@"
  echo '```'
} > "$tmp"
mv "$tmp" "$out"
echo "wrote $out" >&2
