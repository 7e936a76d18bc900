#!/usr/bin/env python3
"""A PNG reader in plain Python (zlib, the five row filters; 8-bit grey/RGB/RGBA, not
interlaced: what gbr writes), for the CLI tests on machines without numpy or Pillow.

  png_stats.py stats FILE
      prints "pixels N median M clipped C": over the pixels whose code differs from the top-left
      pixel's (the background, in the test scenes: the model's pixels), the median of max(R, G, B) / 255 (an sRGB value) and the share of
      pixels with a channel at 255
  png_stats.py ratio A B
      linear(A) / linear(B) per channel (sRGB decoded), over the channels of B in 60..240 whose A
      value is unclipped: prints "channels N median R worst W", W the largest distance of a
      ratio from R allowed for by one 8-bit step on each side (as a multiple of that allowance)
  png_stats.py maxdiff A B
      prints the largest difference of an 8-bit code between A and B and how many differ
Not a test itself.
"""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path + ": not a PNG"
    pos, idat, width = 8, b"", None
    while pos < len(data):
        length, tag = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if tag == b"IHDR":
            width, height, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and interlace == 0 and ctype in (0, 2, 6), path + ": unsupported PNG"
            channels = {0: 1, 2: 3, 6: 4}[ctype]
        elif tag == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, prev, at = [], bytearray(stride), 0
    for _ in range(height):
        kind, line = raw[at], bytearray(raw[at + 1:at + 1 + stride])
        at += 1 + stride
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    pixels = []
    for line in rows:
        for x in range(width):
            px = list(line[x * channels:(x + 1) * channels])
            pixels.append(px[:3] if channels >= 3 else px * 3)
    return width, height, pixels


def linear(code):
    c = code / 255.0
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def median(values):
    s = sorted(values)
    return s[len(s) // 2] if s else float("nan")


def main():
    mode = sys.argv[1]
    if mode == "stats":
        _, _, pixels = read_png(sys.argv[2])
        background = pixels[0]
        model = [p for p in pixels if p != background]
        clipped = sum(1 for p in model if max(p) == 255)
        print("pixels %d median %.3f clipped %.4f" % (len(model), median([max(p) / 255.0 for p in model]),
                                                     clipped / max(len(model), 1)))
    elif mode == "ratio":
        _, _, a = read_png(sys.argv[2])
        _, _, b = read_png(sys.argv[3])
        ratios, slack = [], []
        for pa, pb in zip(a, b):
            for ca, cb in zip(pa, pb):
                if 60 <= cb <= 240 and ca < 255:
                    ratios.append(linear(ca) / linear(cb))
                    # One 8-bit step on each side, as a ratio.
                    slack.append((linear(min(ca + 1, 255)) - linear(ca)) / linear(cb) +
                                 linear(ca) * (linear(cb + 1) - linear(cb)) / linear(cb) ** 2)
        r = median(ratios)
        worst = max((abs(x - r) / s for x, s in zip(ratios, slack)), default=float("nan"))
        print("channels %d median %.4f worst %.2f" % (len(ratios), r, worst))
    elif mode == "maxdiff":
        _, _, a = read_png(sys.argv[2])
        _, _, b = read_png(sys.argv[3])
        if len(a) != len(b):
            print("sizes differ")
            return
        diffs = [abs(x - y) for pa, pb in zip(a, b) for x, y in zip(pa, pb)]
        print("largest %d differing %d" % (max(diffs), sum(1 for d in diffs if d)))


if __name__ == "__main__":
    main()
