#!/usr/bin/env bash
# Quick start on a fresh Debian 12 machine.
#   scripts/quickstart.sh demo   installs what is missing, builds, runs the main demo
#   scripts/quickstart.sh test   installs what is missing, builds everything, runs the test suite,
#                                then the sanitizer job and the fuzzing job (below)
#   scripts/quickstart.sh sanitize   only the sanitizer job: a subset of the tests built with
#                                AddressSanitizer + UndefinedBehaviorSanitizer in a separate build
#                                folder ($SMT_SANITIZE_BUILD_DIR, default build-sanitize); any report fails
#   scripts/quickstart.sh fuzz   only the fuzzing job: the libFuzzer harnesses of every file parser,
#                                built with clang ($SMT_FUZZ_BUILD_DIR, default build-fuzz), each
#                                fuzzed for $SMT_FUZZ_SECONDS seconds (default 30) from the corpus
#                                in the repo (new inputs stay in the build folder), after replaying
#                                the reproducers of fuzz/crashes/; any crash, leak, time-out or
#                                out-of-memory fails
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-demo}
build=${SMT_BUILD_DIR:-build}
jobs=$(nproc 2>/dev/null || echo 2)

packages=(cmake g++ make libcgal-dev libcgal-demo libeigen3-dev libboost-dev libgmp-dev libmpfr-dev
          libopenmesh-dev libspectra-dev libtbb-dev ccache librsvg2-bin doxygen clang libclang-rt-14-dev)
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

# The sanitizer job: the kernel, map, inference and layout tests (the translation units that
# cover every parser and algorithm family; the whole suite would double the CI time).
# -O1 keeps the instrumented programs fast enough; -fno-sanitize-recover makes every UBSan
# report fatal, ASan aborts on its first report, LeakSanitizer reports leaks at exit.
sanitizer_tests=(test_topology_kernel test_surface_maps test_homology_inference test_layout_embedding)
sanitize() {
  local dir=${SMT_SANITIZE_BUILD_DIR:-build-sanitize}
  local flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
  local start=$SECONDS
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1" -DCMAKE_CXX_FLAGS="$flags" \
        -DSMT_BUILD_EXAMPLES=OFF -DSMT_BUILD_BENCHMARKS=OFF \
        -DSMT_TEST_PROGRAMS="$(IFS=';'; echo "${sanitizer_tests[*]}")"
  cmake --build "$dir" -j"$jobs"
  local pattern
  pattern="^($(IFS='|'; echo "${sanitizer_tests[*]}"))\$"
  ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0:check_initialization_order=1 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    ctest --test-dir "$dir" --output-on-failure --no-tests=error -j"$jobs" -R "$pattern"
  echo "sanitizer job: ${#sanitizer_tests[@]} tests built and run clean in $((SECONDS - start)) s"
}

# The fuzzing job (issue 6): a bounded run of every harness; run_fuzzers.sh prints the
# executions per harness and exits non-zero on any finding (inputs kept in the build folder).
fuzz() {
  local seconds=${SMT_FUZZ_SECONDS:-30}
  local start=$SECONDS
  BUILD_DIR=${SMT_FUZZ_BUILD_DIR:-$PWD/build-fuzz} JOBS=$jobs KEEP_GOING=0 CXX=clang++ \
    SMT_FUZZ_SEED=${SMT_FUZZ_SEED:-1} SMT_FUZZ_RUNS=${SMT_FUZZ_RUNS:-40000} \
    test/Surface_map_topology/fuzz/run_fuzzers.sh "$seconds"
  echo "fuzzing job: every harness fuzzed (seed ${SMT_FUZZ_SEED:-1}, at most ${SMT_FUZZ_RUNS:-40000} runs or ${seconds} s) without findings, $((SECONDS - start)) s in all"
}

if [[ $mode == sanitize ]]; then
  sanitize
  exit 0
fi
if [[ $mode == fuzz ]]; then
  fuzz
  exit 0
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
    sanitize
    fuzz
    ;;
  *)
    echo "usage: scripts/quickstart.sh demo|test|sanitize|fuzz" >&2
    exit 1
    ;;
esac
