#!/bin/bash
# gcasp reconstruct at scale on the one-node Slurm of scripts/start_slurm.sh: a 2-task job array over a small
# synthetic dataset (each task takes its shard from SLURM_ARRAY_TASK_ID/COUNT), one `gcasp report` merge, and a
# single-process run of the same frames: the merged predictions and summary must equal the single run's
# (timings aside). Exit 77 (skipped) when no Slurm controller answers.
# Usage: reconstruct_slurm_test.sh GCASP SOURCE_DIR WORK_DIR
set -euo pipefail
gcasp="$(realpath "$1")"; source_dir="$(realpath "$2")"; work="$3"
if ! command -v sbatch >/dev/null || ! sinfo -h -o '%T' 2>/dev/null | grep -qE 'idle|mixed'; then
  echo "SKIP: no Slurm controller answers (run scripts/start_slurm.sh as root; .ci/run does)"
  exit 77
fi
rm -rf "$work"; mkdir -p "$work"; work="$(realpath "$work")"
export GCASP_ASSETS="$source_dir/assets"
"$gcasp" synth scenes --out "$work/data" --count 6 --seed 4 --split val --pool 1 --pool-resolution 64 --max-objects 3 \
  > "$work/synth.log" 2>&1
flags=(--data "$work/data" --max-points 1000 --no-images)
sbatch --array=0-1 --wait --output="$work/task_%a.log" \
  --wrap "'$gcasp' reconstruct ${flags[*]} --out '$work/sharded'" > "$work/sbatch.log"
grep -h "^shard" "$work"/task_*.log
"$gcasp" report "$work/sharded" --no-html > "$work/report_sharded.log"
"$gcasp" reconstruct "${flags[@]}" --out "$work/one" > "$work/one.log" 2>&1
"$gcasp" report "$work/one" --no-html > "$work/report_one.log"
grep -q "^shard 0/2: 3 frames" "$work/task_0.log" || { echo "FAIL: task 0 did not take shard 0/2"; exit 1; }
grep -q "^shard 1/2: 3 frames" "$work/task_1.log" || { echo "FAIL: task 1 did not take shard 1/2"; exit 1; }
cmp "$work/one/predictions.json" "$work/sharded/predictions.json" || { echo "FAIL: predictions differ"; exit 1; }
python3 - "$work/one/summary.json" "$work/sharded/summary.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for s in (a, b):
    s.pop("median_ms")
if a != b:
    sys.exit("FAIL: summaries differ")
print("merged shards = one process: %d frames, %d objects" % (a["num_frames"], a["num_objects"]))
PY
