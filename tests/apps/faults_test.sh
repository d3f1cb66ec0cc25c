#!/bin/bash
# Faults and determinism of the real commands on tiny inputs (docs/testing.md, "Hardening: faults and determinism").
# Usage: faults_test.sh MODE GCASP SOURCE_DIR WORK_DIR [REFERENCE_DIR], MODE one of
#   reference    the uninterrupted runs the others compare with (the tiny dataset and its reconstruction) in WORK_DIR,
#                for REFERENCE_DIR
#   kill         kill -9 in the middle of `synth scenes`, `reconstruct`, `train shape` and `train segment`; the same
#                command again
#                resumes, removes the temporaries a kill leaves (one planted in each for sure), and its files equal
#                an uninterrupted run's (timings apart)
#   disk         a full disk (a small tmpfs) under `reconstruct`, `synth scenes` and a training checkpoint and model:
#                exit 1 with "cannot write FILE: No space left on device", no temporaries and nothing a later run takes
#                as complete; the same command with room then equals an uninterrupted run (exit 77, skipped, when no
#                tmpfs can be mounted: it needs root)
#   lock         frames and a checkpoint held by another process: `reconstruct` and `synth scenes` leave such a frame
#                to it and say so, the trainer refuses naming the lock file; two reconstructs started at once on one
#                folder give what one gives
#   determinism  `synth scenes` with 1 and 2 threads; `reconstruct` again as 2 shards and a merge; with 1 thread
#                against 2 (`--refine pose`): byte-identical files, timings apart; with the default joint refinement,
#                1 thread against 2: the same files, every number within 1 %
set -euo pipefail
mode="$1"; gcasp="$(realpath "$2")"; source_dir="$(realpath "$3")"; work="$4"; reference_dir="${5:-}"
[[ -z "$reference_dir" ]] || reference_dir="$(realpath "$reference_dir")"
if mountpoint -q "$work/tmpfs" 2>/dev/null; then umount "$work/tmpfs"; fi  # left by an interrupted disk run
rm -rf "$work"; mkdir -p "$work"; work="$(realpath "$work")"
export GCASP_ASSETS="$source_dir/assets"
compare() { python3 "$source_dir/tests/apps/compare_outputs.py" "$@"; }
fail() { echo "FAIL: $*"; exit 1; }
synth=(synth scenes --count 6 --seed 4 --split val --pool 1 --pool-resolution 64 --max-objects 3)
recon=(reconstruct --max-points 1000)
# A tiny shape model: 2 bottles, small networks, an epoch in ~7 ms (2 cores), 400 epochs, a checkpoint every 20.
shape_train=(train shape --category bottle --library "$work/lib" --epochs 400 --checkpoint-every 20 --checkpoint ckpt
             --out model --spheres 64 --latent-dim 16 --fine-width 32 --fine-depth 2 --coarse-width 32
             --fine-points 8192 --coarse-points 1024 --batch 2)
# A tiny segmentation network on 7 objects of training shapes (their z* are the models' own latents): width 8,
# 256 points, one step of 4 examples per epoch, 1500 epochs (6-10 s), a checkpoint at every epoch end.
segment_synth=(synth scenes --count 4 --seed 0 --split train --pool 2 --pool-resolution 64 --max-objects 3)
segment_train=(train segment --examples ../../seg/examples.bin --arch pointnet --width 8 --points 256 --epochs 1500
               --batch 4 --threads 1 --checkpoint ckpt --out model)
SECONDS=0

# count DIR NAME: files named NAME (a glob) under DIR.
count() { find "$1" -name "$2" 2>/dev/null | wc -l; }
# kill_when DIR NAME N PID: kill -9 PID as soon as N files named NAME exist under DIR (fails if PID ends first).
kill_when() {
  local dir="$1" name="$2" n="$3" pid="$4"
  while kill -0 "$pid" 2>/dev/null; do
    if (($(count "$dir" "$name") >= n)); then
      kill -9 "$pid"
      wait "$pid" 2>/dev/null || true
      return 0
    fi
    sleep 0.02
  done
  fail "the run ended before $n files $name existed: nothing to interrupt"
}
# hold_lock FILE: another process (a sleep) takes flock(1) on FILE, as a second gcasp would; its pid in $holder.
hold_lock() {
  mkdir -p "$(dirname "$1")"
  (exec 9> "$1" && flock 9 && exec sleep 120) &
  holder=$!
  while flock -n "$1" true; do sleep 0.02; done
}
# no_temporaries DIR: WriteAtomically's temporaries (.<stem>.tmp<pid>-<n>...) must not be left under DIR.
no_temporaries() {
  local left
  left="$(find "$1" -name '.*.tmp[0-9]*' | head -3)"
  [[ -z "$left" ]] || fail "temporaries left under $1: $left"
}
# The reference: the tiny dataset and its reconstruction, uninterrupted, in $ref: REFERENCE_DIR when given (made
# once by the `reference` mode, a ctest fixture), else made here.
make_reference() {
  if [[ -n "$reference_dir" ]]; then
    ref="$reference_dir"
    [[ -e "$ref/complete" ]] || fail "no complete reference in $ref (run: faults_test.sh reference GCASP SOURCE $ref)"
    return
  fi
  ref="${ref_target:-$work/ref}"
  mkdir -p "$ref"
  "$gcasp" "${synth[@]}" --out "$ref/data" > "$ref/synth.log" 2>&1
  "$gcasp" "${recon[@]}" --data "$ref/data" --out "$ref/out" > "$ref/reconstruct.log" 2>&1
  touch "$ref/complete"
}
# Frame names of the reference data (NOCS layout: CAMERA/val/00000/0000), sorted.
frame_names() { (cd "$ref/data" && find . -name '*_meta.txt' | sed -e 's|^\./||' -e 's/_meta.txt$//' | sort); }

run_kill() {
  make_reference
  mkdir -p "$work/int"
  # synth scenes: killed once 2 of the 6 frames are complete, then the same command again.
  "$gcasp" "${synth[@]}" --out "$work/int/data" > "$work/int/synth1.log" 2>&1 &
  kill_when "$work/int/data" '*_meta.txt' 2 $!
  local n; n=$(count "$work/int/data" '*_meta.txt')
  ((n < 6)) || fail "synth scenes: all frames were complete when killed"
  # What a kill during a write leaves, planted in an incomplete frame for sure: the rerun must remove it.
  local frame
  for frame in $(frame_names); do [[ -e "$work/int/data/${frame}_meta.txt" ]] || break; done
  mkdir -p "$(dirname "$work/int/data/$frame")"
  touch "$(dirname "$work/int/data/$frame")/.$(basename "$frame")_color.tmp99999-0.png"
  "$gcasp" "${synth[@]}" --out "$work/int/data" > "$work/int/synth2.log" 2>&1
  echo "synth scenes: killed -9 with $n of 6 frames complete; rerun: $(tail -1 "$work/int/synth2.log")"
  compare "$ref/data" "$work/int/data"
  # reconstruct: killed once 2 of the 6 frames have their result.json, then the same command again.
  "$gcasp" "${recon[@]}" --data "$ref/data" --out "$work/int/out" > "$work/int/reconstruct1.log" 2>&1 &
  kill_when "$work/int/out" result.json 2 $!
  n=$(count "$work/int/out" result.json)
  ((n < 6)) || fail "reconstruct: all frames were complete when killed"
  for frame in $(frame_names); do [[ -e "$work/int/out/$frame/result.json" ]] || break; done
  mkdir -p "$work/int/out/$frame/objects"
  touch "$work/int/out/$frame/.overlay.tmp99999-0.png" "$work/int/out/$frame/objects/.1_mug.tmp99999-1.ply"
  "$gcasp" "${recon[@]}" --data "$ref/data" --out "$work/int/out" > "$work/int/reconstruct2.log" 2>&1
  echo "reconstruct: killed -9 with $n of 6 frames complete; rerun: $(grep '^shard' "$work/int/reconstruct2.log")"
  grep -q "reconstructed, $n done before" "$work/int/reconstruct2.log" || fail "reconstruct: the rerun did not resume"
  compare "$ref/out" "$work/int/out"
  # train shape: killed after its first checkpoint (every 20 of 400 epochs), then the same command again.
  "$gcasp" synth shapes --out "$work/lib" --count 2 --categories bottle --resolution 64 --contact-sheet 0 > "$work/shapes.log" 2>&1
  mkdir -p "$work/ref/train" "$work/int/train"
  (cd "$work/ref/train" && "$gcasp" "${shape_train[@]}") > "$work/ref/train.log" 2>&1
  (cd "$work/int/train" && exec "$gcasp" "${shape_train[@]}") > "$work/int/train1.log" 2>&1 &
  kill_when "$work/int/train" ckpt 1 $!
  [[ ! -e "$work/int/train/model/weights.safetensors" ]] || fail "train shape: finished before the kill"
  touch "$work/int/train/.ckpt.tmp99999-0"
  (cd "$work/int/train" && "$gcasp" "${shape_train[@]}") > "$work/int/train2.log" 2>&1
  local resumed; resumed="$(grep -o 'resumed .* at epoch [0-9]*' "$work/int/train2.log")" || fail "train: no resume"
  echo "train shape: killed -9, then $resumed of 400"
  compare "$work/ref/train/model" "$work/int/train/model"
  no_temporaries "$work/int/train"
  # train segment: killed a second after its first checkpoint (one at every epoch end), then the same command again.
  mkdir -p "$work/seg"
  "$gcasp" "${segment_synth[@]}" --out "$work/seg/data" > "$work/seg/synth.log" 2>&1
  "$gcasp" segment examples --data "$work/seg/data" --out "$work/seg/examples.bin" --training-shapes-only \
    > "$work/seg/examples.log" 2>&1
  mkdir -p "$work/ref/seg" "$work/int/seg"
  (cd "$work/ref/seg" && "$gcasp" "${segment_train[@]}") > "$work/ref/seg_train.log" 2>&1
  (cd "$work/int/seg" && exec "$gcasp" "${segment_train[@]}") > "$work/int/seg_train1.log" 2>&1 &
  local pid=$!
  while [[ ! -e "$work/int/seg/ckpt" ]]; do
    kill -0 $pid 2>/dev/null || fail "train segment: ended before its first checkpoint"
    sleep 0.02
  done
  sleep 1  # a second past the first checkpoint: some hundred of the 1500 steps
  kill -9 $pid
  wait $pid 2>/dev/null || true
  [[ ! -e "$work/int/seg/model/weights.safetensors" ]] || fail "train segment: finished before the kill"
  touch "$work/int/seg/.ckpt.tmp99999-0"
  (cd "$work/int/seg" && "$gcasp" "${segment_train[@]}") > "$work/int/seg_train2.log" 2>&1
  resumed="$(grep -o 'resumed .* at step [0-9]*' "$work/int/seg_train2.log")" || fail "train segment: no resume"
  echo "train segment: killed -9, then $resumed of 1500"
  compare "$work/ref/seg/model" "$work/int/seg/model"
  no_temporaries "$work/int/seg"
}

run_disk() {
  local mnt="$work/tmpfs"
  mkdir -p "$mnt"
  if ! mount -t tmpfs -o size=2m tmpfs "$mnt" 2>/dev/null; then
    echo "SKIP: cannot mount a tmpfs on $mnt (needs root): the full-disk checks did not run"
    exit 77
  fi
  trap "umount '$mnt' 2>/dev/null || true" EXIT
  make_reference
  # full_then_room NAME DIR COMMAND...: COMMAND on a tmpfs of $SIZE (4 MB: about two frames of reconstruct), filled up
  # first when FILL=1, fails naming a file under DIR and leaves no temporaries; with room the same command then
  # completes.
  full_then_room() {
    local name="$1" dir="$2"; shift 2
    mount -o remount,size="${SIZE:-4m}" "$mnt"
    if [[ "${FILL:-0}" == 1 ]]; then dd if=/dev/zero of="$mnt/.fill" bs=64k > /dev/null 2>&1 || true; fi
    local rc=0; "$@" > "$work/$name.full.log" 2>&1 || rc=$?
    rm -f "$mnt/.fill"
    ((rc == 1)) || fail "$name on a full disk exited $rc, expected 1"
    local message; message="$(grep -o "cannot write $dir/[^ ]*: No space left on device" "$work/$name.full.log" | head -1)"
    [[ -n "$message" ]] || fail "$name: no 'cannot write $dir/...: No space left on device' in $work/$name.full.log"
    echo "$name on a full disk: exit 1, $message"
    no_temporaries "$dir"
    mount -o remount,size=256m "$mnt"
    "$@" > "$work/$name.room.log" 2>&1 || fail "$name with room failed: $work/$name.room.log"
  }
  full_then_room reconstruct "$mnt/out" "$gcasp" "${recon[@]}" --data "$ref/data" --out "$mnt/out"
  compare "$ref/out" "$mnt/out"
  rm -rf "${mnt:?}"/*
  full_then_room synth "$mnt/data" "$gcasp" "${synth[@]}" --out "$mnt/data"
  compare "$ref/data" "$mnt/data"
  rm -rf "${mnt:?}"/*
  # Every result.json of a full disk's run is complete: "ok" and with all its frame's files.
  mount -o remount,size=4m "$mnt"
  "$gcasp" "${recon[@]}" --data "$ref/data" --out "$mnt/out" > /dev/null 2>&1 && fail "reconstruct did not fail"
  local complete; complete=$(count "$mnt/out" result.json)
  python3 - "$mnt/out" "$ref/out" <<'PY'
import json, os, sys
out, ref = sys.argv[1:3]
for folder, _, names in os.walk(out):
    if "result.json" in names:
        r = json.load(open(os.path.join(folder, "result.json")))
        assert r["ok"], folder + ": a failed result on a full disk"
        rel = os.path.relpath(folder, out)
        want = {n for n in os.listdir(os.path.join(ref, rel)) if n != "scene.glb.js"}
        have = set(os.listdir(folder))
        assert want <= have, folder + ": result.json without " + str(want - have)
PY
  echo "reconstruct on a full disk: $complete complete frames (every result.json ok, with all its files)"
  rm -rf "${mnt:?}"/*
  # Training: the checkpoint, then the model folder, on a full disk.
  "$gcasp" synth shapes --out "$work/lib" --count 2 --categories bottle --resolution 64 --contact-sheet 0 > "$work/shapes.log" 2>&1
  mkdir -p "$work/train"
  local args=("${shape_train[@]/#ckpt/$mnt/ckpt}")
  (cd "$work/train" && FILL=1 full_then_room checkpoint "$mnt" "$gcasp" "${args[@]}" --max-epochs-this-run 2)
  rm -rf "${mnt:?}"/* "$work/train"/*
  args=("${shape_train[@]/#model/$mnt/model}")
  (cd "$work/train" && FILL=1 full_then_room model "$mnt/model" "$gcasp" "${args[@]}" --max-epochs-this-run 2)
}

run_lock() {
  make_reference
  local frame; frame="$(frame_names | sed -n 2p)"
  # reconstruct: frame 2's lock held by another process (flock(1)); it is left, then done by the next run.
  local holder
  hold_lock "$work/out/$frame/.lock"
  "$gcasp" "${recon[@]}" --data "$ref/data" --out "$work/out" > "$work/locked.log" 2>&1 || fail "reconstruct failed"
  grep -q "$frame: skipped, another process is reconstructing it ($work/out/$frame/.lock is held)" "$work/locked.log" ||
    fail "reconstruct: no message about the locked frame in $work/locked.log"
  grep -q "1 left to another process" "$work/locked.log" || fail "reconstruct: the summary does not count it"
  [[ ! -e "$work/out/$frame/result.json" ]] || fail "reconstruct: wrote the locked frame"
  echo "reconstruct with $frame locked: $(grep '^shard' "$work/locked.log")"
  kill "$holder"; wait "$holder" 2>/dev/null || true
  "$gcasp" "${recon[@]}" --data "$ref/data" --out "$work/out" > "$work/unlocked.log" 2>&1
  grep -q "1 reconstructed, 5 done before" "$work/unlocked.log" || fail "reconstruct: the freed frame was not done"
  compare "$ref/out" "$work/out"
  # Two reconstructs at once on one folder: each frame done once, the result as one process's.
  "$gcasp" "${recon[@]}" --data "$ref/data" --out "$work/two/out" --no-report > "$work/two_a.log" 2>&1 & local a=$!
  "$gcasp" "${recon[@]}" --data "$ref/data" --out "$work/two/out" --no-report > "$work/two_b.log" 2>&1 & local b=$!
  wait "$a" || fail "the first of two reconstructs failed"; wait "$b" || fail "the second of two reconstructs failed"
  echo "two reconstructs at once: $(grep -h '^shard' "$work/two_a.log" "$work/two_b.log" | tr '\n' ' ')"
  "$gcasp" report "$work/two/out" > /dev/null
  compare "$ref/out" "$work/two/out"
  # synth scenes: frame 2's lock held; it is left, then written by the next run.
  local scene_dir="$work/data/$(dirname "$frame")" lock
  lock="$scene_dir/.$(basename "$frame").lock"
  hold_lock "$lock"
  "$gcasp" "${synth[@]}" --out "$work/data" > "$work/synth_locked.log" 2>&1 || fail "synth scenes failed"
  grep -q "1 left to another process" "$work/synth_locked.log" || fail "synth scenes: the locked frame was not left"
  [[ ! -e "$work/data/${frame}_meta.txt" ]] || fail "synth scenes: wrote the locked frame"
  echo "synth scenes with $frame locked: $(tail -1 "$work/synth_locked.log")"
  kill "$holder"; wait "$holder" 2>/dev/null || true
  "$gcasp" "${synth[@]}" --out "$work/data" > "$work/synth_unlocked.log" 2>&1
  compare "$ref/data" "$work/data"
  # Training: a second trainer on a held checkpoint refuses, naming the lock file.
  "$gcasp" synth shapes --out "$work/lib" --count 2 --categories bottle --resolution 64 --contact-sheet 0 > "$work/shapes.log" 2>&1
  hold_lock "$work/train/ckpt.lock"
  local rc=0; (cd "$work/train" && "$gcasp" "${shape_train[@]}") > "$work/train_locked.log" 2>&1 || rc=$?
  kill "$holder"; wait "$holder" 2>/dev/null || true
  ((rc == 1)) || fail "train shape on a held checkpoint exited $rc, expected 1"
  grep -q "ckpt.lock is held: another process is training" "$work/train_locked.log" || fail "train: no lock message"
  echo "train shape on a held checkpoint: exit 1, $(grep -o 'ckpt.lock is held[^;]*' "$work/train_locked.log")"
}

run_determinism() {
  make_reference
  # synth scenes with 1 thread against the reference's 2 (OpenMP over frames).
  OMP_NUM_THREADS=1 "$gcasp" "${synth[@]}" --out "$work/one_thread/data" > "$work/synth_t1.log" 2>&1
  compare "$ref/data" "$work/one_thread/data"
  # reconstruct again, as 2 shards into one folder and one merge.
  for k in 0 1; do
    "$gcasp" "${recon[@]}" --data "$ref/data" --out "$work/shards/out" --shard "$k/2" > "$work/shard$k.log" 2>&1
  done
  "$gcasp" report "$work/shards/out" > /dev/null
  compare "$ref/out" "$work/shards/out"
  # 1 thread against 2: byte-identical with --refine pose; with the default joint refinement libtorch's g_f gradients
  # differ in the last bits between the two (README), so the numbers agree to 1 % (counts to 2) and the files are the
  # same ones.
  OMP_NUM_THREADS=1 "$gcasp" "${recon[@]}" --data "$ref/data" --out "$work/one_thread/out" > "$work/t1.log" 2>&1
  compare "$ref/out" "$work/one_thread/out" --numbers-within 0.01
  for t in 1 2; do
    OMP_NUM_THREADS=$t "$gcasp" "${recon[@]}" --refine pose --data "$ref/data" --out "$work/pose_t$t/out" \
      > "$work/pose_t$t.log" 2>&1
  done
  compare "$work/pose_t2/out" "$work/pose_t1/out"
}

case "$mode" in
  reference) reference_dir="" ref_target="$work" make_reference ;;
  kill) run_kill ;;
  disk) run_disk ;;
  lock) run_lock ;;
  determinism) run_determinism ;;
  *) fail "unknown mode $mode" ;;
esac
echo "faults_test $mode: passed in $SECONDS s"
