#!/bin/bash
# What a user of `gcasp` can trust, on copies of the bundled example capture (docs/failures.md): the exit statuses
# (0 all frames done, 3 some failed, 1 none could be done, 2 a flag error, 128 + signal when stopped), the message on
# SIGINT and SIGTERM and resuming after it, flag names (not option fields) in flag errors, a damaged result named by
# `gcasp report`, `gcasp eval` without ground truth, no colour codes in a log file, and --version.
# Usage: trust_test.sh GCASP SOURCE_DIR
set -uo pipefail
gcasp="$(realpath "$1")"; source_dir="$(realpath "$2")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export GCASP_ASSETS="$source_dir/assets"
failures=0 checks=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect CODE PATTERN -- COMMAND...: the command exits with exactly CODE and prints PATTERN (a grep -E pattern).
expect() {
  local code="$1" pattern="$2"; shift 3
  local out rc
  checks=$((checks + 1))
  out="$("$@" 2>&1)"; rc=$?
  [[ $rc == "$code" ]] || fail "$* exited $rc, expected $code: ${out: -400}"
  if [[ -n "$pattern" ]] && ! grep -qE -- "$pattern" <<<"$out"; then fail "$*: no '$pattern' in: ${out: -400}"; fi
}
# example NAME: a fresh copy of the bundled example capture at $work/NAME.
example() { rm -rf "${work:?}/$1"; cp -r "$source_dir/assets/examples/tabletop" "$work/$1"; }
# A fast reconstruct: given masks, few points, no refinement, result.json and the report only.
fast=(--instances given --max-points 300 --refine none --no-glb --no-ply --no-images)
# The default estimate and refinement (a second or more per frame): a signal lands while a frame is being done.
slow=(--instances given --no-glb --no-ply --no-images)

expect 0 "^gcasp [0-9]+\.[0-9]+\.[0-9]+" -- "$gcasp" --version

example ok
expect 2 "--mesh-resolution.*8 to 512" -- "$gcasp" reconstruct --data "$work/ok" --out "$work/o" --mesh-resolution 100000
expect 2 "--max-frames" -- "$gcasp" reconstruct --data "$work/ok" --out "$work/o" --max-frames -1
expect 2 "--min-score" -- "$gcasp" reconstruct --data "$work/ok" --out "$work/o" --min-score 2
expect 2 "--shard.*not K/N" -- "$gcasp" reconstruct --data "$work/ok" --out "$work/o" --shard 3/2
expect 2 "no-such-flag" -- "$gcasp" reconstruct --data "$work/ok" --out "$work/o" --no-such-flag
# The other dataset commands word their options' checks with their flags too.
expect 2 "E.*\] --max-frames must be >= 0" -- "$gcasp" render --data "$work/ok" --out "$work/o" --max-frames -1
expect 2 "E.*\] --max-frames must be >= 0" -- "$gcasp" inspect --data "$work/ok" --out "$work/o" --max-frames -1
expect 2 "E.*\] --max-points must be >= 0" -- "$gcasp" estimate --data "$work/ok" --out "$work/o.json" --max-points -4

# All frames done: 0. Its log (stderr to a file) has no colour codes.
expect 0 "3 frames \(0 failed\)" -- "$gcasp" reconstruct --data "$work/ok" --out "$work/ok_out" "${fast[@]}"
"$gcasp" reconstruct --data "$work/ok" --out "$work/ok_out" "${fast[@]}" > /dev/null 2> "$work/log.txt"
checks=$((checks + 1))
if grep -q $'\033\[' "$work/log.txt"; then fail "ANSI colour codes in a log file: $(head -c 300 "$work/log.txt")"; fi
# On a terminal (script(1) gives the command one) the warnings and errors are coloured.
if command -v script > /dev/null; then
  checks=$((checks + 1))
  script -qec "$gcasp eval --input $work/ok_out/predictions.json" /dev/null > "$work/tty.txt" 2>&1
  grep -q $'\033\[' "$work/tty.txt" || fail "no colour on a terminal: $(head -c 300 "$work/tty.txt")"
fi

# Predictions without ground truth: nothing to score, said so (not a table of -nan).
expect 1 "no ground truth" -- "$gcasp" eval --input "$work/ok_out/predictions.json"

# A damaged result (valid JSON, wrong shape): the report names it and counts the frame failed (3).
echo '{"name": 7, "objects": 5}' > "$work/ok_out/0001/result.json"
expect 3 "0001/result.json: damaged result" -- "$gcasp" report "$work/ok_out" --no-html

# One frame of three fails (an 8-bit depth image): 3, the message says 8-bit.
example some
cp "$work/some/mask/0001.png" "$work/some/depth/0001.png"  # an 8-bit grey PNG of the right size
expect 3 "got 8-bit 1-channel" -- "$gcasp" reconstruct --data "$work/some" --out "$work/some_out" "${fast[@]}"

# Depth in the wrong units on every frame: none can be done (1), and the message names the key to fix.
example units
sed -i 's/"depth_scale_m": 0.001/"depth_scale_m": 1.0/' "$work/units/capture.json"
expect 1 "fix depth_scale_m" -- "$gcasp" reconstruct --data "$work/units" --out "$work/units_out" "${fast[@]}"
# A typo'd key is warned about with the key it was meant to be.
example typo
sed -i 's/"depth_scale_m"/"depth_scale"/' "$work/typo/capture.json"
expect 0 "unknown key 'depth_scale' \(did you mean 'depth_scale_m'\?\)" -- \
  "$gcasp" reconstruct --data "$work/typo" --out "$work/typo_out" "${fast[@]}" --max-frames 1

# SIGINT, then SIGTERM, while a frame is being reconstructed: the frame is finished, the run stops with
# 128 + signal and says how far it got; the same command again resumes and does the rest.
for signal in INT TERM; do
  example "sig$signal"
  out="$work/sig${signal}_out"
  "$gcasp" reconstruct --data "$work/sig$signal" --out "$out" "${slow[@]}" > "$work/sig.log" 2>&1 &
  pid=$!
  for _ in $(seq 600); do [[ -e "$out/0000/.lock" ]] && break; sleep 0.05; done
  kill -"$signal" "$pid"
  wait "$pid"; rc=$?
  checks=$((checks + 1))
  code=$([[ $signal == INT ]] && echo 130 || echo 143)
  [[ $rc == "$code" ]] || fail "SIG$signal: exit $rc, expected $code: $(tail -c 400 "$work/sig.log")"
  grep -qE "interrupted after [0-9] of 3 frames; rerun the same command to resume" "$work/sig.log" ||
    fail "SIG$signal: no 'interrupted after N of 3 frames' in: $(tail -c 400 "$work/sig.log")"
  expect 0 "3 frames \(0 failed\)" -- "$gcasp" reconstruct --data "$work/sig$signal" --out "$out" "${slow[@]}"
done

echo "$checks checks (exit statuses, signals, flag names, damaged results, eval without ground truth, log colours," \
  "--version); $failures failures"
exit $((failures > 0))
