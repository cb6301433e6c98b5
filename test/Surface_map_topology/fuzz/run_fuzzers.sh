#!/bin/sh
# Builds the libFuzzer harnesses with clang and fuzzes each for a bounded time.
# SPDX-License-Identifier: GPL-3.0-or-later
#
#   test/Surface_map_topology/fuzz/run_fuzzers.sh [seconds per harness] [harness...]
#
# Environment: BUILD_DIR (default: build_fuzz beside the source tree), CXX (default clang++),
# JOBS (parallel build jobs, default 2), MERGE=1 to merge new coverage into corpus/<harness>
# (keep the corpus small: at most ~200 small files per harness).
# SMT_FUZZ_SEED (default 0 = random) and SMT_FUZZ_RUNS (default -1 = unbounded) make a run
# reproducible: CI uses a fixed seed and a run count, so the same code gives the same verdict.
# KEEP_GOING=1 (default) fuzzes in libFuzzer's fork mode and keeps going after a crash, OOM or
# time-out, so that a known bug does not end the run; KEEP_GOING=0 stops at the first one.
# Before fuzzing, each harness replays its reproducers in crashes/ (a failure fails the run).
# New inputs go to $BUILD_DIR/fuzz_runs/<harness>/new, never into the repo's corpus/ (unless
# MERGE=1). Exit status: 0 if no harness found anything, 1 otherwise; crash inputs are left in
# $BUILD_DIR/fuzz_runs/<harness>/ (artifact files crash-*, leak-*, timeout-*, oom-*).
set -u
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../../.." && pwd)
seconds=${1:-60}
[ $# -gt 0 ] && shift
all_harnesses="fuzz_mesh_off fuzz_mesh_obj fuzz_mesh_ply fuzz_indexed_mesh fuzz_vtpm fuzz_landmarks fuzz_matrix fuzz_inp fuzz_lem fuzz_embedding_json"
harnesses=${*:-$all_harnesses}
build_dir=${BUILD_DIR:-$source_dir/../build_fuzz}
jobs=${JOBS:-2}
keep_going=""
[ "${KEEP_GOING:-1}" = 1 ] && keep_going="-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1"

CXX=${CXX:-clang++} cmake -S "$source_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSMT_BUILD_FUZZERS=ON >/dev/null || exit 1
# One aggregate target when all are wanted: make builds a list of targets one after the other.
targets=$harnesses
[ "$harnesses" = "$all_harnesses" ] && targets=smt_fuzz_harnesses
# shellcheck disable=SC2086
cmake --build "$build_dir" -j "$jobs" --target $targets || exit 1

bin="$build_dir/test/Surface_map_topology/fuzz"
status=0
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
for h in $harnesses; do
  out="$build_dir/fuzz_runs/$h"
  rm -rf "$out"
  mkdir -p "$out/new"
  # The reproducers of crashes/ that belong to this harness (crashes/<h without fuzz_>_*) must
  # all be handled now, under ASan + UBSan (the g++ build replays them too, see CMakeLists.txt).
  short=${h#fuzz_}
  reproducers=$(find "$here/crashes" -maxdepth 1 -type f -name "${short}_*" | sort)
  if [ -n "$reproducers" ]; then
    # shellcheck disable=SC2086
    if ! "$bin/$h" -runs=1 -timeout=10 -rss_limit_mb=2048 $reproducers >"$out/reproducers.log" 2>&1; then
      echo "$h: a reproducer of crashes/ fails again (see $out/reproducers.log)"
      status=1
    fi
  fi
  # shellcheck disable=SC2086
  "$bin/$h" $keep_going -max_total_time="$seconds" -seed="${SMT_FUZZ_SEED:-0}" -runs="${SMT_FUZZ_RUNS:--1}" -timeout=5 -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 \
    -artifact_prefix="$out/" "$out/new" "$here/corpus/$h" >"$out/log" 2>&1
  rc=$?
  # Executions: the final statistics, or in fork mode the last '#<n>:' progress line.
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/log" | tail -n 1)
  [ -z "$execs" ] && execs=$(sed -n 's/^#\([0-9][0-9]*\): .*/\1/p' "$out/log" | tail -n 1)
  artifacts=$(find "$out" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' \
              -o -name 'oom-*' -o -name 'slow-unit-*' \) | wc -l)
  echo "$h: ${execs:-?} executions in ${seconds}s, exit $rc, $artifacts artifact(s) ($out)"
  { [ "$rc" -ne 0 ] || [ "$artifacts" -ne 0 ]; } && status=1
  if [ "${MERGE:-0}" = 1 ]; then  # crashing inputs are never added to new/
    "$bin/$h" -merge=1 -max_len=4096 -timeout=5 -rss_limit_mb=2048 "$here/corpus/$h" "$out/new" >>"$out/log" 2>&1
  fi
done
exit $status
