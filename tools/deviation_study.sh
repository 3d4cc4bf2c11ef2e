#!/usr/bin/env bash
# Runs the sample deck under each equation set with every model switch
# flipped, and prints the peak riser tension (over every step) and its time:
# the numbers behind docs/deviations.md.
# Usage: tools/deviation_study.sh [build/paraload] [deck]
set -euo pipefail
exe=${1:-build/paraload}
deck=${2:-examples/sample.deck}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
peak() {
  "$exe" run "$deck" --csv "$tmp/x.csv" --listing "$tmp/x.lst" "$@" 2>&1 >/dev/null |
    sed -nE 's/.*peak riser tension +([0-9.]+) N at T = ([0-9.]+) s.*/\1 \2/p'
}
printf '%-34s %-28s %-28s\n' "switch" "1973 with it flipped" "manual with it flipped"
read -r t73 tt73 < <(peak --equations 1973)
read -r tm ttm < <(peak --equations manual)
printf '%-34s %-28s %-28s\n' "(none)" "$t73 N at $tt73 s" "$tm N at $ttm s"
switches=$("$exe" run --help | sed -nE 's/^ +([a-z-]+): .*/\1/p')
for s in $switches; do
  row=()
  for set in 1973 manual; do
    base=$t73; [ "$set" = manual ] && base=$tm
    # Flip: try both values, keep the one that changes something.
    read -r on ton < <(peak --equations "$set" --switch "$s=on")
    read -r off toff < <(peak --equations "$set" --switch "$s=off")
    if [ "$on" != "$base" ]; then v=$on; tv=$ton; w=on; else v=$off; tv=$toff; w=off; fi
    pct=$(awk -v a="$v" -v b="$base" 'BEGIN{printf "%+.3f", 100*(a-b)/b}')
    row+=("$w: $v ($pct %) at $tv s")
  done
  printf '%-34s %-28s %-28s\n' "$s" "${row[0]}" "${row[1]}"
done
