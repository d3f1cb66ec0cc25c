#!/usr/bin/env python3
"""Splits a predictions file of `gcasp estimate` / `gcasp ablate` by how the
ground-truth objects rest on their table, for `gcasp eval`.

usage: scripts/pose_subsets.py PRED.json OUT_PREFIX
writes OUT_PREFIX.upright.json (the up axis within 45 degrees of the table's
normal: upright or tilted) and OUT_PREFIX.lying.json (the others). The
table's normal of a frame is the support plane with the most inliers among
its objects' records in PRED.objects.json (`--refine joint` finds them);
frames without one are left out of both. Each kept ground truth keeps the
prediction of its class nearest to it (within 30 cm), as the estimator makes
one per annotated object.
"""
import copy
import json
import math
import sys


def unit_column(m, j):
    v = [m[i][j] for i in range(3)]
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def angle_deg(a, b):
    return math.degrees(math.acos(max(-1.0, min(1.0, sum(x * y for x, y in zip(a, b))))))


def table_normals(objects):
    best = {}
    for o in objects:
        plane = o.get('support_plane', {})
        if 'normal_in_camera' in plane and plane.get('num_inliers', 0) > best.get(o['frame'], (0, None))[0]:
            best[o['frame']] = (plane['num_inliers'], plane['normal_in_camera'])
    return {frame: normal for frame, (_, normal) in best.items()}


def nearest_predictions(frame, kept):
    taken = set()
    for i in kept:
        t = [frame['gt_RTs'][i][r][3] for r in range(3)]
        best = None
        for j, (rt, cls) in enumerate(zip(frame['pred_RTs'], frame['pred_class_ids'])):
            if cls != frame['gt_class_ids'][i] or j in taken:
                continue
            d = math.dist([rt[r][3] for r in range(3)], t)
            if best is None or d < best[0]:
                best = (d, j)
        if best and best[0] < 0.3:
            taken.add(best[1])
    return sorted(taken)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    pred_path, prefix = sys.argv[1], sys.argv[2]
    predictions = json.load(open(pred_path))
    objects_path = pred_path[:-len('.json')] + '.objects.json'
    normals = table_normals(json.load(open(objects_path))['objects'])
    out = {'upright': [], 'lying': []}
    counts = {'upright': 0, 'lying': 0, 'no table plane': 0}
    for frame in predictions['frames']:
        if frame['name'] not in normals:
            counts['no table plane'] += len(frame['gt_RTs'])
            continue
        normal = normals[frame['name']]
        kinds = ['upright' if angle_deg(unit_column(rt, 1), normal) < 45 else 'lying' for rt in frame['gt_RTs']]
        for kind in out:
            kept = [i for i, k in enumerate(kinds) if k == kind]
            if not kept:
                continue
            part = copy.deepcopy(frame)
            for key in ['gt_RTs', 'gt_class_ids', 'gt_scales', 'gt_handle_visibility']:
                part[key] = [frame[key][i] for i in kept]
            chosen = nearest_predictions(frame, kept)
            for key in ['pred_RTs', 'pred_class_ids', 'pred_scales', 'pred_scores']:
                part[key] = [frame[key][j] for j in chosen]
            counts[kind] += len(kept)
            out[kind].append(part)
    for kind, frames in out.items():
        with open(prefix + '.' + kind + '.json', 'w') as f:
            json.dump({'frames': frames}, f)
    print(json.dumps(counts))


if __name__ == '__main__':
    main()
