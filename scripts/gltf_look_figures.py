#!/usr/bin/env python3
"""Framing and brightness of every glTF sample as a gbr binary renders it by default.

Usage: scripts/gltf_look_figures.py GBR_BINARY SAMPLES_DIR [WxH] [extra gbr args...]

Renders each .gltf/.glb of SAMPLES_DIR to a linear EXR with GBR_BINARY (no --camera, no
lights added: what a new user sees), reads it back with `oiiotool --dumpdata` and prints, per
model, the figures that tests/gl/test_gltf_look.cpp bounds (same definitions):

  width, height  the covered pixels' bounding box (A > 0) as a share of the image width and
                 height; `fill` is the larger of the two (the model reaches that far across
                 the frame in its longer direction)
  centre         distance of that box's centre from the image centre, as a share of the
                 image's shorter side
  median         the median over covered pixels of sRGB(clamp(max(R, G, B))): the pixel's
                 value (HSV) as the PNG shows it (clamp tonemap, exposure 1), which does
                 not call a saturated red dark as luminance would
  darkest        the smallest such value over covered pixels (0 = a black pixel)

Used for docs/gltf.md's before/after table; needs oiiotool (openimageio-tools).
"""
import os
import re
import subprocess
import sys
import tempfile


def srgb(x):
    x = min(max(x, 0.0), 1.0)
    return 12.92 * x if x <= 0.0031308 else 1.055 * x ** (1 / 2.4) - 0.055


def figures(exr):
    text = subprocess.run(["oiiotool", "--dumpdata", exr], check=True, capture_output=True,
                          text=True).stdout
    header = re.search(r":\s+(\d+) x\s+(\d+)", text)
    w, h = int(header.group(1)), int(header.group(2))
    values, xs, ys = [], [], []
    for m in re.finditer(r"Pixel \((\d+), (\d+)\): (\S+) (\S+) (\S+) (\S+)", text):
        x, y = int(m.group(1)), int(m.group(2))
        r, g, b, a = (float(m.group(k)) for k in range(3, 7))
        if a <= 0.0:
            continue
        xs.append(x)
        ys.append(y)
        values.append(srgb(max(r, g, b)))
    if not values:
        return None
    values.sort()
    bw = (max(xs) - min(xs) + 1) / w
    bh = (max(ys) - min(ys) + 1) / h
    cx = (max(xs) + min(xs) + 1) / 2 - w / 2
    cy = (max(ys) + min(ys) + 1) / 2 - h / 2
    return {"width": bw, "height": bh, "fill": max(bw, bh),
            "centre": (cx * cx + cy * cy) ** 0.5 / min(w, h),
            "median": values[len(values) // 2], "darkest": values[0]}


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    gbr, samples = sys.argv[1], sys.argv[2]
    size = sys.argv[3] if len(sys.argv) > 3 else "320x180"
    extra = sys.argv[4:]
    files = []
    for folder in sorted(os.listdir(samples)):
        path = os.path.join(samples, folder)
        if os.path.isdir(path):
            files += [os.path.join(path, f) for f in sorted(os.listdir(path))
                      if f.endswith((".gltf", ".glb"))]
    print(f"{'model':32} {'width':>6} {'height':>6} {'fill':>6} {'centre':>6} "
          f"{'median':>6} {'darkest':>7}")
    with tempfile.TemporaryDirectory() as tmp:
        for f in files:
            out = os.path.join(tmp, "look.exr")
            subprocess.run([gbr, "render", f, "-o", out, "--size", size, "--quiet"] + extra,
                           check=True)
            v = figures(out)
            name = os.path.basename(f)
            if v is None:
                print(f"{name:32} nothing covered")
                continue
            print(f"{name:32} {v['width']:6.2f} {v['height']:6.2f} {v['fill']:6.2f} "
                  f"{v['centre']:6.3f} {v['median']:6.2f} {v['darkest']:7.3f}")


if __name__ == "__main__":
    main()
