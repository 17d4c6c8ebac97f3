#!/usr/bin/env python3
"""Writes the malformed-PGM corpus and its MANIFEST.tsv (name, expected message substring).

Each file is one way a PGM can be wrong; the tests feed every one to the reader and to
`quadgrasp plan` and expect that message, exit status 2, and no crash. Run from this folder
after adding a case; the files are committed, this script only documents how they were made.
"""

CASES = [
    # name, bytes, expected substring of the one-line error
    ("empty", b"", "empty file, not a PGM file"),
    ("one-byte", b"P", "not a PGM file (one byte long)"),
    ("png-signature", b"\x89PNG\r\n\x1a\n" + bytes(16), "not a PGM file (starts with bytes 0x89 0x50)"),
    ("text-file", b"hello world\n", "not a PGM file (starts with bytes 0x68 0x65)"),
    ("nul-bytes", bytes(8), "not a PGM file (starts with bytes 0x00 0x00)"),
    ("lowercase-magic", b"p5 2 1 255\n\x01\x02", "not a PGM file (starts with bytes 0x70 0x35)"),
    ("ppm-raw", b"P6 1 1 255\n\x01\x02\x03", "not a PGM file (magic P6, a PPM colour image)"),
    ("ppm-plain", b"P3 1 1 255\n1 2 3\n", "not a PGM file (magic P3, a PPM colour image)"),
    ("pbm-raw", b"P4 8 1\n\x0f", "not a PGM file (magic P4, a PBM bitmap)"),
    ("pbm-plain", b"P1 2 1\n0 1\n", "not a PGM file (magic P1, a PBM bitmap)"),
    ("pam", b"P7\nWIDTH 1\nHEIGHT 1\nDEPTH 1\nMAXVAL 255\nTUPLTYPE GRAYSCALE\nENDHDR\n\x00",
     "not a PGM file (magic P7, a PAM image)"),
    ("unknown-magic", b"P9 2 1 255\n\x01\x02", "not a PGM file (magic P9)"),
    ("only-magic", b"P5", "truncated header: the file ends before the width"),
    ("no-height", b"P5 10", "truncated header: the file ends before the height"),
    ("no-maxval", b"P5 10 10\n", "truncated header: the file ends before the maxval"),
    ("maxval-at-end", b"P5 2 1 255", "truncated header: the file ends after the maxval"),
    ("comment-without-end", b"P5 # a comment that never ends", "truncated header: the file ends before the width"),
    ("comment-hides-maxval", b"P5 2 1 # 255\n\x01\x02",
     "bad header: byte 0x01 where the maxval should be"),
    ("width-zero", b"P5 0 10 255\n", "width 0 is invalid"),
    ("height-zero", b"P5 10 0 255\n", "height 0 is invalid"),
    ("maxval-zero", b"P5 2 1 0\n\x00\x00", "maxval 0 is invalid"),
    ("maxval-70000", b"P5 2 1 70000\n\x00\x00\x00\x00", "maxval 70000 is invalid (PGM allows 1..65535)"),
    ("maxval-overflow", b"P5 2 1 99999999999\n\x00\x00", "maxval 99999999999 is invalid"),
    ("maxval-decimal", b"P5 2 1 2.5\n\x00\x00", "bad header: maxval is followed by '.'"),
    ("maxval-then-junk", b"P5 2 1 255x\x01\x02", "bad header: maxval is followed by 'x'"),
    ("width-70000", b"P5 70000 10 255\n", "width 70000 exceeds the frame capacity 1024x1024"),
    ("height-5000", b"P5 10 5000 255\n", "height 5000 exceeds the frame capacity 1024x1024"),
    ("both-too-large", b"P2 70000 70000 255\n", "width 70000 exceeds the frame capacity 1024x1024"),
    ("width-overflow", b"P5 4294967296 1 255\n", "width 4294967296 is too large"),
    ("negative-width", b"P5 -2 1 255\n\x01\x02", "bad header: '-' where the width should be"),
    ("plus-height", b"P5 2 +1 255\n\x01\x02", "bad header: '+' where the height should be"),
    ("vertical-tab", b"P5\x0b2 1 255\n\x01\x02", "bad header: byte 0x0b where the width should be"),
    ("form-feed", b"P5 2 \x0c1 255\n\x01\x02", "bad header: byte 0x0c where the height should be"),
    ("truncated-raster", b"P5\n640 480\n255\n" + bytes(1024),
     "truncated pixel data: expected 307200 bytes, got 1024"),
    ("no-raster", b"P5 1024 1024 255\n", "truncated pixel data: expected 1048576 bytes, got 0"),
    ("truncated-16bit", b"P5 4 4 65535\n" + bytes(31), "truncated pixel data: expected 32 bytes, got 31"),
    ("raw-over-maxval", b"P5 2 1 100\n\x01\xc8", "sample 200 at x=1 y=0 exceeds maxval 100"),
    ("raw16-over-maxval", b"P5 2 2 1000\n\x00\x01\x00\x02\x00\x03\xff\xff",
     "sample 65535 at x=1 y=1 exceeds maxval 1000"),
    ("plain-truncated", b"P2 3 1 255\n1 2", "truncated pixel data: expected 3 samples, got 2"),
    ("plain-junk", b"P2 2 1 255\n1 x\n", "bad plain sample: 'x' where sample 1 (x=1 y=0) should be"),
    ("plain-negative", b"P2 2 1 255\n1 -2\n", "bad plain sample: '-' where sample 1"),
    ("plain-over-maxval", b"P2 2 1 100\n1 200\n", "sample 200 at x=1 y=0 exceeds maxval 100"),
    ("plain-huge-sample", b"P2 2 1 255\n99999999999 0\n", "sample 99999999999 at x=0 y=0 exceeds maxval 255"),
    ("plain-binary-raster", b"P2 2 1 255\n\x01\x02", "bad plain sample: byte 0x01 where sample 0"),
]


def main():
    with open("MANIFEST.tsv", "w") as manifest:
        manifest.write("# file\texpected substring of the reader's one-line error\n")
        for name, data, expected in CASES:
            with open(name + ".pgm", "wb") as f:
                f.write(data)
            manifest.write(f"{name}.pgm\t{expected}\n")
    print(f"{len(CASES)} files")


if __name__ == "__main__":
    main()
