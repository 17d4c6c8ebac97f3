#!/usr/bin/python3
"""Writes the noisy frames of this folder and MANIFEST.tsv from silhouettes in the repository.

Each silhouette (object 255 on 0) is drawn as a dark part (grey 60) on a light table (grey
190), centred in a 640 x 480 frame, then one kind of noise is added: Gaussian of sigma 20 or 40
(clamped to 0..255), or salt and pepper on 10% of the pixels (half 0, half 255). Every file has
its own fixed seed, so the output is the same on every run. Standard library only:

    /usr/bin/python3 tests/data/noisy/make_noisy.py     (from the repository's root)
"""
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.dirname(HERE)
FRAME_W, FRAME_H = 640, 480
PART_GREY, TABLE_GREY = 60, 190

# (silhouette, gripper "max_opening finger_width finger_depth" in px, as in ../silhouettes)
SOURCES = [
    ("silhouettes/car-01.pgm", "160 24 12"),
    ("silhouettes/hammer-11.pgm", "160 24 12"),
    ("silhouettes/spoon-11.pgm", "160 24 12"),
    ("images/mpeg7/truck-01.pgm", "160 24 12"),
    ("silhouettes/airplane-01.pgm", "64 10 6"),
    ("silhouettes/human-10.pgm", "64 10 6"),
]
NOISES = ["gauss20", "gauss40", "saltpepper10"]


def read_pgm(path):
    with open(path, "rb") as f:
        data = f.read()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        fields.append(data[start:pos])
    assert fields[0] == b"P5" and fields[3] == b"255", path
    w, h = int(fields[1]), int(fields[2])
    return w, h, data[pos + 1:pos + 1 + w * h]


def clean_frame(silhouette):
    w, h, pixels = read_pgm(silhouette)
    x0, y0 = (FRAME_W - w) // 2, (FRAME_H - h) // 2
    frame = bytearray([TABLE_GREY]) * (FRAME_W * FRAME_H)
    for y in range(h):
        for x in range(w):
            if pixels[y * w + x]:
                frame[(y0 + y) * FRAME_W + x0 + x] = PART_GREY
    return frame, x0, y0


def add_noise(frame, noise, rng):
    out = bytearray(frame)
    if noise.startswith("gauss"):
        sigma = float(noise[len("gauss"):])
        for i, v in enumerate(frame):
            out[i] = min(255, max(0, math.floor(v + rng.gauss(0.0, sigma) + 0.5)))
    else:
        share = float(noise[len("saltpepper"):]) / 100.0
        for i in range(len(frame)):
            if rng.random() < share:
                out[i] = 255 if rng.random() < 0.5 else 0
    return out


def main():
    rows = ["file\tsource\tx0\ty0\tpart_grey\ttable_grey\tnoise\tseed\tgripper"]
    seed = 1000
    for source, gripper in SOURCES:
        frame, x0, y0 = clean_frame(os.path.join(DATA, source))
        stem = os.path.splitext(os.path.basename(source))[0]
        for noise in NOISES:
            seed += 1
            name = f"{stem}-{noise}.pgm"
            with open(os.path.join(HERE, name), "wb") as f:
                f.write(b"P5\n%d %d\n255\n" % (FRAME_W, FRAME_H))
                f.write(add_noise(frame, noise, random.Random(seed)))
            rows.append(f"{name}\t{source}\t{x0}\t{y0}\t{PART_GREY}\t{TABLE_GREY}\t{noise}\t"
                        f"{seed}\t{gripper}")
    with open(os.path.join(HERE, "MANIFEST.tsv"), "w") as f:
        f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
