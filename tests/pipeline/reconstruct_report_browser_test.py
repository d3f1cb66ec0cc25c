#!/usr/bin/env python3
"""The reconstruction report in a real browser (Debian's headless Chromium, SwiftShader WebGL).

Runs `gcasp reconstruct --fuse` on the bundled example capture, loads OUT/index.html from file:// and checks
that the page raised no error, that the objects table has one row per estimated object (summary.json),
that the frames table has one row per frame, worst QA first, that the fused scenes' table has one row per
frame with its share within 2 cm, and that the 3D view drew the scene
(foreground pixels counted by the page); then frames named "a#b?c d", "%41" and "index.html": the page's links are
encoded, so their scene still loads. Leaves a screenshot in OUT/report.png to look at.
Usage: reconstruct_report_browser_test.py GCASP SOURCE_DIR OUT   (exit 77: skipped, no chromium)
"""
import html.parser
import json
import os
import shutil
import subprocess
import sys


class Page(html.parser.HTMLParser):
    """Rows of the three tables and the attributes of <body> and the 3D view."""

    def __init__(self):
        super().__init__()
        self.table = None
        self.rows = {"frames": [], "objects": [], "fused": []}
        self.cell = None
        self.body = {}
        self.view = {}

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "body":
            self.body = attrs
        elif tag == "div" and attrs.get("id") == "view-canvas":
            self.view = attrs
        elif tag == "table" and attrs.get("id") in self.rows:
            self.table = attrs["id"]
        elif tag == "tr" and self.table and ("data-frame" in attrs or "data-fused" in attrs):
            self.rows[self.table].append([])
        elif tag == "td" and self.table and self.rows[self.table]:
            self.cell = ""

    def handle_data(self, data):
        if self.cell is not None:
            self.cell += data

    def handle_endtag(self, tag):
        if tag == "table":
            self.table = None
        elif tag == "td" and self.cell is not None:
            self.rows[self.table][-1].append(self.cell.strip())
            self.cell = None


def chromium(*args):
    return subprocess.run(["chromium", "--headless=new", "--no-sandbox", "--enable-unsafe-swiftshader",
                           "--use-angle=swiftshader", "--virtual-time-budget=15000", *args],
                          capture_output=True, text=True, timeout=120)


def main():
    gcasp, source, out = sys.argv[1:4]
    if not shutil.which("chromium"):
        print("SKIP: chromium not installed (apt-get install chromium); the report is not checked in a browser")
        return 77
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run([gcasp, "reconstruct", "--data", os.path.join(source, "assets/examples/tabletop"), "--out", out,
                    "--fuse"], check=True, env=dict(os.environ, GCASP_ASSETS=os.path.join(source, "assets")))
    summary = json.load(open(os.path.join(out, "summary.json")))
    url = "file://" + os.path.abspath(os.path.join(out, "index.html"))
    dom = chromium("--dump-dom", url)
    page = Page()
    page.feed(dom.stdout)
    failures = []
    if page.body.get("data-errors"):
        failures.append("page errors: " + page.body["data-errors"])
    if len(page.rows["objects"]) != summary["num_objects"]:
        failures.append("%d object rows for %d objects" % (len(page.rows["objects"]), summary["num_objects"]))
    if len(page.rows["frames"]) != summary["num_frames"]:
        failures.append("%d frame rows for %d frames" % (len(page.rows["frames"]), summary["num_frames"]))
    ranks = [int(r[0]) for r in page.rows["frames"]]
    if ranks != sorted(ranks):
        failures.append("frames not in QA order: %s" % ranks)
    within_2cm = [float(r[8]) for r in page.rows["frames"] if r[8]]
    if within_2cm != sorted(within_2cm):
        failures.append("frames not worst first by the share within 2 cm: %s" % within_2cm)
    # The fused scene: one row per frame, the fused share within 2 cm given.
    if len(page.rows["fused"]) != summary["num_frames"]:
        failures.append("%d fused rows for %d frames" % (len(page.rows["fused"]), summary["num_frames"]))
    if not all(r[4] for r in page.rows["fused"]):
        failures.append("fused rows without their share within 2 cm: %s" % page.rows["fused"])
    pixels = int(page.view.get("data-foreground-pixels", "0"))
    if not page.view.get("data-loaded") or pixels < 5000:
        failures.append("3D view not drawn: %s" % page.view)
    chromium("--window-size=1400,1600", "--screenshot=" + os.path.join(out, "report.png"), url)
    print("%d frame rows, %d object rows, %d fused rows, 3D view of %s with %d foreground pixels; screenshot %s" %
          (len(page.rows["frames"]), len(page.rows["objects"]), len(page.rows["fused"]), page.view.get("data-loaded"), pixels,
           os.path.join(out, "report.png")))
    failures += check_odd_frame_names(gcasp, source, out + "_names")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


def check_odd_frame_names(gcasp, source, out):
    """Frames named like URL syntax and like the run's own files: the page still loads their scenes (its links are
    encoded) and raises no error."""
    names = ["a#b?c d", "%41", "index.html"]
    data = out + "_capture"
    shutil.rmtree(out, ignore_errors=True)
    shutil.rmtree(data, ignore_errors=True)
    shutil.copytree(os.path.join(source, "assets/examples/tabletop"), data)
    capture = json.load(open(os.path.join(data, "capture.json")))
    for frame, name in zip(capture["frames"], names):
        frame["name"] = name
    json.dump(capture, open(os.path.join(data, "capture.json"), "w"))
    subprocess.run([gcasp, "reconstruct", "--data", data, "--out", out, "--refine", "none", "--max-points", "500"],
                   check=True, env=dict(os.environ, GCASP_ASSETS=os.path.join(source, "assets")))
    page = Page()
    page.feed(chromium("--dump-dom", "file://" + os.path.abspath(os.path.join(out, "index.html"))).stdout)
    failures = []
    if page.body.get("data-errors"):
        failures.append("odd frame names: page errors: " + page.body["data-errors"])
    if len(page.rows["frames"]) != len(names):
        failures.append("odd frame names: %d frame rows for %d frames" % (len(page.rows["frames"]), len(names)))
    if page.view.get("data-loaded") not in names:
        failures.append("odd frame names: the 3D view did not load a frame's scene: %s" % page.view)
    print("odd frame names %s: %d frame rows, 3D view of %r" % (names, len(page.rows["frames"]),
                                                                page.view.get("data-loaded")))
    return failures


if __name__ == "__main__":
    sys.exit(main())
