#!/usr/bin/env python3
"""Compares two output folders of gcasp file by file, hidden files included.

Usage: compare_outputs.py EXPECTED ACTUAL [--ignore NAME ...] [--numbers-within R]

Every file must exist in both and hold the same bytes, except that in .json
and .html files the values of timing keys ("..._ms", "seconds",
"timings_ms": {...}, the report's "median N ms per frame") are blanked first: wall times are the only thing a
rerun may change. Lock files (empty) count like any other file, so a
temporary a killed run left behind is a difference. Exit 0 when equal, 1
with the differences listed otherwise.

--numbers-within R (for what is deterministic only up to float rounding):
the same files must exist, and each .json file must hold the same structure
with every number within R * max(1, |expected|), integers (counts) within 2
as well (timings apart); other files are not compared.
"""
import json
import os
import re
import sys

# "total_ms": 12.3, "median_ms": {...}, "timings_ms": {...}, "seconds": 4.5 (JSON, and the report's embedded JSON).
TIMING_OBJECT = re.compile(rb'"(timings_ms|median_ms)":\s*\{[^{}]*\}')
TIMING_NUMBER = re.compile(rb'"([A-Za-z_]*_ms|seconds|[A-Za-z_]*_seconds)":\s*-?[0-9][0-9.eE+-]*')
# The report's summary line: "...; median 1065 ms per frame."
TIMING_PROSE = re.compile(rb'median [0-9.]+ ms per frame')


def normalise(path, data):
    if path.endswith((".json", ".html")):
        data = TIMING_OBJECT.sub(rb'"\1":{}', data)
        data = TIMING_NUMBER.sub(rb'"\1":0', data)
        data = TIMING_PROSE.sub(rb'median - ms per frame', data)
    return data


def numbers_within(x, y, tolerance, where):
    """The first difference beyond the tolerance between two parsed JSON values, or None."""
    if isinstance(x, dict) and isinstance(y, dict):
        if x.keys() != y.keys():
            return where + ": keys differ"
        for k in x:
            if k.endswith("_ms") or k in ("seconds", "timings_ms", "median_ms"):
                continue
            d = numbers_within(x[k], y[k], tolerance, where + "/" + k)
            if d:
                return d
        return None
    if isinstance(x, list) and isinstance(y, list):
        if len(x) != len(y):
            return where + ": lengths differ"
        for i, (u, v) in enumerate(zip(x, y)):
            d = numbers_within(u, v, tolerance, "%s/%d" % (where, i))
            if d:
                return d
        return None
    numbers = (int, float)
    if isinstance(x, numbers) and isinstance(y, numbers) and not isinstance(x, bool):
        # Counts (pixels, inliers) of small objects move by whole units: two
        # of them are within the tolerance however small the count.
        slack = 2 if isinstance(x, int) and isinstance(y, int) else 0
        if abs(x - y) <= max(slack, tolerance * max(1.0, abs(x))):
            return None
        return "%s: %r against %r" % (where, x, y)
    return None if x == y else "%s: %r against %r" % (where, x, y)


def files_under(root, ignore):
    found = set()
    for folder, _, names in os.walk(root):
        for name in names:
            if name in ignore:
                continue
            found.add(os.path.relpath(os.path.join(folder, name), root))
    return found


def main():
    args = sys.argv[1:]
    ignore = set()
    while "--ignore" in args:
        i = args.index("--ignore")
        ignore.add(args[i + 1])
        del args[i:i + 2]
    tolerance = None
    if "--numbers-within" in args:
        i = args.index("--numbers-within")
        tolerance = float(args[i + 1])
        del args[i:i + 2]
    expected, actual = args
    a, b = files_under(expected, ignore), files_under(actual, ignore)
    problems = ["only in %s: %s" % (expected, p) for p in sorted(a - b)]
    problems += ["only in %s: %s" % (actual, p) for p in sorted(b - a)]
    same = 0
    for rel in sorted(a & b):
        with open(os.path.join(expected, rel), "rb") as f:
            x = f.read()
        with open(os.path.join(actual, rel), "rb") as f:
            y = f.read()
        if tolerance is not None:
            if rel.endswith(".json"):
                d = numbers_within(json.loads(x), json.loads(y), tolerance, rel)
                if d:
                    problems.append("differs beyond %g: %s" % (tolerance, d))
                    continue
            same += 1
        elif x == y or normalise(rel, x) == normalise(rel, y):
            same += 1
        else:
            problems.append("differs: %s" % rel)
    if problems:
        print("\n".join(problems[:40]))
        print("%d differences (%d files equal)" % (len(problems), same))
        return 1
    what = "equal (timings apart)" if tolerance is None else "present, numbers in .json within %g" % tolerance
    print("%d files %s: %s = %s" % (same, what, expected, actual))
    return 0


if __name__ == "__main__":
    sys.exit(main())
