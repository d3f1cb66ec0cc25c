#!/bin/bash
# The gcasp executable's surface: every subcommand's --help, exit codes and messages on bad flags and bad input.
# Usage: cli_smoke_test.sh GCASP
set -uo pipefail
gcasp="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0 checks=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect CODE PATTERN -- COMMAND...: the command exits with CODE (nonzero: any nonzero) and prints PATTERN.
expect() {
  local code="$1" pattern="$2"; shift 3
  local out rc
  checks=$((checks + 1))
  out="$("$@" 2>&1)"; rc=$?
  if [[ "$code" == 0 && $rc != 0 ]] || [[ "$code" != 0 && $rc == 0 ]]; then fail "$* exited $rc, expected $code"; fi
  if [[ -n "$pattern" ]] && ! grep -q -- "$pattern" <<<"$out"; then fail "$*: no '$pattern' in: ${out:0:300}"; fi
}

subcommands=(reconstruct report eval inspect bench render synth train estimate ablate segment shape)
for sub in "${subcommands[@]}"; do expect 0 "Usage" -- "$gcasp" "$sub" --help; done
for sub in "synth shapes" "synth scenes" "train shape" "train segment" "segment examples" "segment eval"; do
  # shellcheck disable=SC2086
  expect 0 "Usage" -- "$gcasp" $sub --help
done
expect 1 "A subcommand is required\|require" -- "$gcasp"
expect 1 "no-such-flag" -- "$gcasp" reconstruct --data "$work" --out "$work/out" --no-such-flag
expect 1 "data" -- "$gcasp" reconstruct --out "$work/out"
expect 1 "$work/missing" -- "$gcasp" reconstruct --data "$work/missing" --out "$work/out"
expect 1 "not K/N" -- "$gcasp" reconstruct --data "$work" --out "$work/out" --shard 3/2
expect 1 "neither a capture folder" -- "$gcasp" reconstruct --data "$work" --out "$work/out"
# --fuse's options are checked before any frame is done.
expect 1 "unknown camera pose source 'odometry'" -- "$gcasp" reconstruct --data "$work" --out "$work/out" --fuse \
  --camera-poses odometry
expect 1 "fuse-min-views must be >= 1" -- "$gcasp" reconstruct --data "$work" --out "$work/out" --fuse --fuse-min-views 0
echo '{"frames": [{"gt_class_ids": [9]}]}' > "$work/bad.json"
expect 1 "bad.json" -- "$gcasp" eval --input "$work/bad.json"
mkdir -p "$work/empty"
expect 1 "0 frames" -- "$gcasp" report "$work/empty" --no-html
expect 1 "stage" -- "$gcasp" bench no-such-stage
echo "$checks commands checked (--help of every subcommand, bad flags and input); $failures failures"
exit $((failures > 0))
