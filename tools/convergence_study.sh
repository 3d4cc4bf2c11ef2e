#!/usr/bin/env bash
# The convergence study of docs/numerics.md: builds the study executable
# (bench/, -DPARALOAD_BENCH=ON), runs it on the sample deck, writes its
# tables to BUILD_DIR/convergence_study.md (docs/numerics.md quotes them)
# and the plot to docs/convergence_study.png.
#
#   tools/convergence_study.sh [BUILD_DIR]      (default build-ode)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-ode}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPARALOAD_BENCH=ON > /dev/null
cmake --build "$build" -j2 --target convergence_study > /dev/null
data=$(mktemp -d)
trap 'rm -rf "$data"' EXIT
"$build/bench/convergence_study" examples/sample.deck "$data" > "$build/convergence_study.md"
gnuplot -e "data='$data'; out='docs/convergence_study.png'" tools/convergence_study.gp
echo "wrote $build/convergence_study.md and docs/convergence_study.png"
