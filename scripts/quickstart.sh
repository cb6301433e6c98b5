#!/usr/bin/env bash
# Quick start on a fresh Debian 12 machine.
#   scripts/quickstart.sh demo   installs what is missing, builds, runs the main demo
#   scripts/quickstart.sh test   installs what is missing, builds everything, runs the test suite
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-demo}
build=${SMT_BUILD_DIR:-build}
jobs=$(nproc 2>/dev/null || echo 2)

packages=(cmake g++ make libcgal-dev libcgal-demo libeigen3-dev libboost-dev libgmp-dev libmpfr-dev
          libopenmesh-dev libspectra-dev libtbb-dev ccache librsvg2-bin doxygen)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "Installing: ${missing[*]}"
  sudo=""
  [[ $(id -u) -ne 0 ]] && sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
case "$mode" in
  demo)
    cmake --build "$build" -j"$jobs" --target homology_basis
    mesh="$build/cgal_data/data/meshes/elephant.off"
    "$build/examples/Surface_map_topology/homology_basis" "$mesh" --svg "$build/demo_homology_basis.svg"
    ;;
  test)
    cmake --build "$build" -j"$jobs"
    ctest --test-dir "$build" --output-on-failure -j"$jobs"
    ;;
  *)
    echo "usage: scripts/quickstart.sh demo|test" >&2
    exit 1
    ;;
esac
