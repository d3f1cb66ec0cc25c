#!/usr/bin/env python3
"""What the scene.json files of `gcasp reconstruct --fuse` say, summed up.

Usage: scripts/fused_scene_stats.py OUT/fused

Prints, over every scene.json under the folder:
- the estimated camera path's error against the given poses (when the run
  estimated it and the data had poses): median, 90th percentile and worst,
  and how many frames lie within 1 cm and 1 degree of where they stood;
- the shapes' chamfer distances to the ground truth (x1e-3, NOCS frame;
  when measured): the frames' own shapes against the fused ones, over the
  fused objects' views;
- the spread across frames of each object's own answers: the standard
  deviation of its box centre in the world (cm) and of its box diagonal (%),
  averaged over the objects seen in at least two frames.
"""
import glob
import json
import math
import os
import sys


def percentile(values, share):
    values = sorted(values)
    return values[min(len(values) - 1, int(share * len(values)))] if values else float("nan")


def std(values):
    mean = sum(values) / len(values)
    return math.sqrt(sum((v - mean) ** 2 for v in values) / len(values))


def main():
    root = sys.argv[1]
    paths = sorted(glob.glob(os.path.join(root, "**", "scene.json"), recursive=True))
    camera, single_cd, fused_cd, centre_spread, size_spread = [], [], [], [], []
    objects = views = left_out = 0
    for path in paths:
        scene = json.load(open(path))
        for frame in scene["frames"]:
            if "camera_error" in frame:
                camera.append((frame["camera_error"]["translation_m"], frame["camera_error"]["rotation_deg"]))
        for o in scene["objects"]:
            objects += 1
            used = [v for v in o["views"] if v["used"]]
            views += len(used)
            left_out += len(o["views"]) - len(used)
            if "chamfer_x1e3" in o:
                for v in used:
                    if "chamfer_single_x1e3" in v:
                        single_cd.append(v["chamfer_single_x1e3"])
                        fused_cd.append(o["chamfer_x1e3"])
            if len(used) >= 2:
                centres = [[v["world_from_object_single"][r][3] for r in range(3)] for v in used]
                # The scale of [sR | t] (the box diagonal): the norm of a column of sR.
                diagonals = [math.sqrt(sum(v["world_from_object_single"][r][0] ** 2 for r in range(3))) for v in used]
                centre_spread.append(100 * math.sqrt(sum(std([c[k] for c in centres]) ** 2 for k in range(3))))
                size_spread.append(100 * std(diagonals) / (sum(diagonals) / len(diagonals)))
    print(f"{len(paths)} scenes, {objects} fused objects, {views} views used, {left_out} left out")
    if camera:
        t = [c[0] for c in camera]
        r = [c[1] for c in camera]
        within = sum(1 for c in camera if c[0] < 0.01 and c[1] < 1.0)
        print(f"camera path: {len(camera)} frames; median {1e3 * percentile(t, 0.5):.1f} mm {percentile(r, 0.5):.3f} deg;"
              f" p90 {1e3 * percentile(t, 0.9):.1f} mm {percentile(r, 0.9):.2f} deg; worst {1e3 * max(t):.1f} mm"
              f" {max(r):.2f} deg; within 1 cm and 1 deg: {within} of {len(camera)}")
    if single_cd:
        mean_single = sum(single_cd) / len(single_cd)
        mean_fused = sum(fused_cd) / len(fused_cd)
        print(f"chamfer x1e-3 over {len(single_cd)} views: frames' own {mean_single:.3f} (median"
              f" {percentile(single_cd, 0.5):.3f}), fused {mean_fused:.3f} (median {percentile(fused_cd, 0.5):.3f});"
              f" mean {100 * (1 - mean_fused / mean_single):.1f} % lower")
    if centre_spread:
        print(f"frames' own answers across frames, {len(centre_spread)} objects: centre spread"
              f" {sum(centre_spread) / len(centre_spread):.2f} cm, diagonal spread"
              f" {sum(size_spread) / len(size_spread):.2f} %")


if __name__ == "__main__":
    main()
