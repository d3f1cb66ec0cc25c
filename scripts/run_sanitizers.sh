#!/usr/bin/env bash
# Builds a subset of the unit tests with AddressSanitizer + UndefinedBehaviorSanitizer (GCC, build folder
# build-asan, GCASP_SANITIZE=ON) and runs them; any sanitizer report fails the test that made it.
# The subset: the modules below libtorch whose code reads, checks and computes on untrusted input (core,
# geometry, io, eval, mesh); the rest links libtorch and would double the build (docs/testing.md, "Hardening").
# Usage: scripts/run_sanitizers.sh [test ...]   (default: core_test geometry_test io_test eval_test mesh_test)
# Environment: GCASP_ASAN_BUILD (build folder, build-asan), GCASP_ASAN_JOBS (build jobs, 2).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

build="${GCASP_ASAN_BUILD:-build-asan}"
tests=("$@")
if ((${#tests[@]} == 0)); then tests=(core_test geometry_test io_test eval_test mesh_test); fi

start=$(date +%s)
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGCASP_SANITIZE=ON
fi
cmake --build "$build" -j "${GCASP_ASAN_JOBS:-2}" --target "${tests[@]}"
built=$(date +%s)
echo "sanitizers: built ${tests[*]} in $((built - start)) s"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export GCASP_SHARED_DIR="${GCASP_SHARED_DIR:-$PWD/../shared}"
failed=()
for t in "${tests[@]}"; do
  t0=$(date +%s)
  rc=0
  (cd "$build" && "tests/$t") >"$build/$t.log" 2>&1 || rc=$?
  echo "sanitizers: $t: rc $rc in $(($(date +%s) - t0)) s;" \
    "$(grep -E '^\[  (PASSED|SKIPPED|FAILED)  \]' "$build/$t.log" | tr '\n' ' ')"
  if ((rc != 0)); then
    failed+=("$t")
    grep -E "ERROR: |runtime error|SUMMARY|FAILED" "$build/$t.log" | head -20 || true
  fi
done
echo "sanitizers: ran in $(($(date +%s) - built)) s"
if ((${#failed[@]})); then
  echo "sanitizers: FAILED: ${failed[*]} (logs: $build/<test>.log)"
  exit 1
fi
echo "sanitizers: ${tests[*]} passed under ASan + UBSan"
