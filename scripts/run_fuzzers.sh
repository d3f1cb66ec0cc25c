#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang-14, ASan + UBSan, build folder build-fuzz) and runs each for
# a while; fails on any crash, leak, timeout or sanitizer report (the input that did it is left in the work
# folder, with the log). Seeds: tests/fuzz/corpus/<target>/ (read only; what a run adds goes to the work folder).
# Usage: scripts/run_fuzzers.sh [seconds_per_target (30)] [target ...]   (targets: capture, detections, ...)
# Environment: GCASP_FUZZ_BUILD (build folder, build-fuzz), GCASP_FUZZ_WORK (work folder, <build>/fuzz-runs),
#   GCASP_FUZZ_RUNS (stop a target after this many executions as well), GCASP_FUZZ_JOBS (build jobs, 2).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

seconds="${1:-30}"
shift || true
build="${GCASP_FUZZ_BUILD:-build-fuzz}"
work="${GCASP_FUZZ_WORK:-$build/fuzz-runs}"
targets=("$@")
if ((${#targets[@]} == 0)); then
  targets=(capture detections eval_input nocs_meta nocs_image nocs_frame mesh shape_manifest segmentation_manifest
    weights)
fi

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
    -DCMAKE_CXX_COMPILER=clang++-14 -DGCASP_BUILD_FUZZERS=ON -DGCASP_BUILD_TESTS=OFF
fi
start=$(date +%s)
cmake --build "$build" -j "${GCASP_FUZZ_JOBS:-2}" --target "${targets[@]/%/_fuzzer}"
echo "fuzz: built ${#targets[@]} targets in $(($(date +%s) - start)) s"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# Leaks inside third-party libraries that gcasp cannot fix (each one explained there).
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/tests/fuzz/lsan.supp}"
if command -v llvm-symbolizer-14 >/dev/null; then export ASAN_SYMBOLIZER_PATH="$(command -v llvm-symbolizer-14)"; fi
failed=()
for t in "${targets[@]}"; do
  dir="$work/$t"
  mkdir -p "$dir/corpus"
  runs=()
  [[ -n "${GCASP_FUZZ_RUNS:-}" ]] && runs=(-runs="$GCASP_FUZZ_RUNS")
  t0=$(date +%s)
  rc=0
  # The target's scratch folder goes to the work folder (libFuzzer's exit skips the cleanup at exit).
  TMPDIR="$dir" "$build/fuzz/${t}_fuzzer" -max_total_time="$seconds" "${runs[@]}" -timeout=20 -rss_limit_mb=2560 \
    -print_final_stats=1 -artifact_prefix="$dir/" "$dir/corpus" "tests/fuzz/corpus/$t" >"$dir/log" 2>&1 || rc=$?
  execs=$(awk '/stat::number_of_executed_units/ {print $2}' "$dir/log")
  echo "fuzz: $t: rc $rc, ${execs:-?} executions in $(($(date +%s) - t0)) s," \
    "corpus $(find "$dir/corpus" "tests/fuzz/corpus/$t" -type f | wc -l) files"
  if ((rc != 0)); then
    failed+=("$t")
    grep -E "^(==[0-9]+==ERROR|SUMMARY|.*runtime error|.*exception|artifact_prefix|Test unit written)" "$dir/log" |
      head -20 || true
    echo "fuzz: $t failed; log $dir/log"
  fi
done
if ((${#failed[@]})); then
  echo "fuzz: FAILED: ${failed[*]}"
  exit 1
fi
echo "fuzz: all ${#targets[@]} targets ran ${seconds} s each without a finding"
