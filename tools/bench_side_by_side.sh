#!/usr/bin/env bash
# Two or more builds' Google Benchmarks measured side by side, in turn, so
# that the machine's drift (±20 % over an hour here) falls on all of them
# alike: ROUNDS rounds, each running every build's benchmarks matching
# FILTER with 5 repetitions; per benchmark and build, the fastest CPU time,
# the first quartile and the median of all the repetitions (docs/numerics.md,
# "Speed").
#
#   tools/bench_side_by_side.sh FILTER ROUNDS BENCH_EXE...
#   e.g. tools/bench_side_by_side.sh RhsManual 8 old/bench/paraload_bench build/bench/paraload_bench
#
# Needs python3 for the statistics.
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,12p' "$0"; exit 2; }
filter=$1
rounds=$2
shift 2
for _ in $(seq "$rounds"); do
  for exe in "$@"; do
    "$exe" --benchmark_filter="$filter" --benchmark_repetitions=5 --benchmark_format=csv 2>/dev/null |
      grep -v -e _mean -e _median -e _stddev -e _cv | awk -F, -v exe="$exe" 'NR > 1 { print exe, $1, $4 }'
  done
done | python3 -c '
import statistics, sys
times = {}
for line in sys.stdin:
    exe, name, cpu = line.split()
    times.setdefault((name.strip("\""), exe), []).append(float(cpu))
for (name, exe), v in sorted(times.items()):
    v.sort()
    print(f"{name:36s} {exe:48s} fastest {v[0]:9.1f}  first quartile {v[len(v) // 4]:9.1f}"
          f"  median {statistics.median(v):9.1f}  ({len(v)} repetitions)")
'
