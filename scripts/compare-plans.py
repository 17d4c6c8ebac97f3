#!/usr/bin/python3
"""Development aid: every image whose grasp differs between two `quadgrasp batch --jsonl`
files, as a TSV (image, before, after, why), e.g. before and after a change of the cost.

    /usr/bin/python3 scripts/compare-plans.py BEFORE.jsonl AFTER.jsonl > changes.tsv

A grasp is written p1x,p1y p2x,p2y offset S level L cost C, or "none (status)". `why` says
what moved it: a grasp where there was none (or the reverse), a grasp found at another
quadtree level, or another candidate of the same level ranked first.
"""
import json
import os
import sys


def plans(path):
    out = {}
    with open(path) as f:
        for line in f:
            if line.strip():
                r = json.loads(line)
                out[r["image"]["path"]] = r
    return out


def folder_and_name(path):
    """The path below the data folder (cornell/full/x.pgm), else folder/name."""
    marker = "/data/"
    if marker in path:
        return path[path.rindex(marker) + len(marker):]
    return os.path.join(os.path.basename(os.path.dirname(path)), os.path.basename(path))


def text(r):
    g = r.get("grasp")
    if not g:
        return f"none ({r['status']})"
    return (f"{g['p1'][0]:.1f},{g['p1'][1]:.1f} {g['p2'][0]:.1f},{g['p2'][1]:.1f} "
            f"offset {g['finger_offset_px']:g} level {g['level']} cost {g['cost']:.3f}")


def why(a, b):
    ga, gb = a.get("grasp"), b.get("grasp")
    if not ga:
        return "a grasp where there was none"
    if not gb:
        return "no grasp any more"
    if ga["level"] != gb["level"]:
        return f"found at level {gb['level']} instead of {ga['level']}"
    return "another candidate of the same level ranked first"


def same(a, b):
    ga, gb = a.get("grasp"), b.get("grasp")
    if not ga or not gb:
        return ga == gb
    return (ga["p1"], ga["p2"], ga["finger_offset_px"]) == (gb["p1"], gb["p2"],
                                                           gb["finger_offset_px"])


def main(argv):
    if len(argv) != 3:
        sys.stderr.write("usage: compare-plans.py BEFORE.jsonl AFTER.jsonl\n")
        return 2
    before, after = plans(argv[1]), plans(argv[2])
    print("image\tbefore\tafter\twhy")
    for path in sorted(before, key=folder_and_name):
        if path in after and not same(before[path], after[path]):
            print(f"{folder_and_name(path)}\t{text(before[path])}\t{text(after[path])}\t"
                  f"{why(before[path], after[path])}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
