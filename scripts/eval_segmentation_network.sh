#!/usr/bin/env bash
# Measures a segmentation network on the held-out sets (#32):
#   scripts/eval_segmentation_network.sh NAME NETWORK_DIR [estimate flags...]
# Needs outputs/instances/test_scenes, outputs/segment/held_out_g.bin (docs/experiments/2026-12-25-gravity-axes.md)
# and ../shared/data/nocs; writes outputs/segment/eval/NAME*.
set -euo pipefail
G=${G:-build/bin/gcasp}
name=$1; net=$2; shift 2
E=outputs/segment/eval
mkdir -p $E
$G segment eval --model $net --examples outputs/segment/held_out_g.bin --json $E/$name.segment.json > /dev/null 2>&1
$G estimate --data outputs/instances/test_scenes --segmentation $net --out $E/$name.json "$@" > $E/$name.log 2>&1
python3 scripts/pose_subsets.py $E/$name.json $E/$name > /dev/null
for s in "" .upright .lying; do
  echo "== $name$s"; $G eval --input $E/$name$s.json 2>&1 | grep -v "^[IWE]2026"
done
$G estimate --data ../shared/data/nocs --segmentation $net --out $E/real_$name.json "$@" > /dev/null 2>&1
python3 - "$E/real_$name.objects.json" "$E/$name.segment.json" <<'PY'
import json, sys
o = json.load(open(sys.argv[1]))['objects']
print("real:", ", ".join(f"{x['category']} {x.get('rotation_error_deg', -1):.1f}deg/{x.get('translation_error_cm', -1):.1f}cm" for x in o))
print("worst: %.1f deg, %.1f cm" % (max(x.get('rotation_error_deg', 99) for x in o), max(x.get('translation_error_cm', 99) for x in o)))
s = json.load(open(sys.argv[2]))
print("held-out accuracy %.3f" % s['accuracy'], {c: round(v['accuracy'], 3) for c, v in s['per_category'].items()})
PY
