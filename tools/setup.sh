#!/usr/bin/env bash
# Installs the Debian packages paraload needs and builds it into build/.
# Usage: tools/setup.sh [CMAKE OPTIONS]   (as root, or with sudo available);
# the options go to the configure step (.ci/run: -DPARALOAD_MPI=ON).
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(cmake g++ make libeigen3-dev libboost-dev libcli11-dev libgtest-dev libtomlplusplus-dev nlohmann-json3-dev libsqlite3-dev gnuplot-nox clang-format libopenmpi-dev openmpi-bin
  pybind11-dev python3-dev python3-numpy python3-pytest python3-pandas python3-matplotlib python3-distributed)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update
  $sudo_cmd apt-get install -y "${missing[@]}"
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build -j"$(nproc)"
