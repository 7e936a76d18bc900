#!/usr/bin/env python3
"""Writes a small self-contained .gltf for the CLI tests (buffers as a data: URI).

A unit cube standing on a 6 x 6 ground plane (y = 0), one grey material.
  --light INTENSITY   a KHR_lights_punctual point light of that many candela at (0.6, 1.6, 0.8),
                      warm white: a bright lamp over the cube (issue 23's LightsPunctualLamp
                      stand-in)
  --camera X,Y,Z      a perspective camera (yfov 0.8 rad, aspect 16:9) at X,Y,Z looking at
                      (0, 0.5, 0)
Used by test_exposure.sh and test_gltf_camera_crop.sh; not a test itself.
"""
import argparse
import base64
import json
import math
import struct


def cube_and_plane():
    pos, nrm, idx = [], [], []

    def quad(corners, normal):
        base = len(pos)
        for c in corners:
            pos.append(c)
            nrm.append(normal)
        idx.extend([base, base + 1, base + 2, base, base + 2, base + 3])

    # The cube: x, z in [-0.5, 0.5], y in [0, 1], counter-clockwise seen from outside.
    for axis in range(3):
        for sign in (-1.0, 1.0):
            n = [0.0, 0.0, 0.0]
            n[axis] = sign
            u = [0.0, 0.0, 0.0]
            v = [0.0, 0.0, 0.0]
            u[(axis + 1) % 3] = 1.0
            v[(axis + 2) % 3] = 1.0
            if sign < 0:
                u, v = v, u
            centre = [0.0, 0.5, 0.0]
            centre[axis] += 0.5 * sign
            corners = []
            for a, b in ((-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)):
                corners.append([centre[k] + a * u[k] + b * v[k] for k in range(3)])
            quad(corners, n)
    # The ground plane, facing up.
    quad([[-3, 0, 3], [3, 0, 3], [3, 0, -3], [-3, 0, -3]], [0.0, 1.0, 0.0])
    return pos, nrm, idx


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--light", type=float)
    ap.add_argument("--camera")
    args = ap.parse_args()
    pos, nrm, idx = cube_and_plane()
    blob = b"".join(struct.pack("<3f", *p) for p in pos)
    blob += b"".join(struct.pack("<3f", *n) for n in nrm)
    blob += b"".join(struct.pack("<H", i) for i in idx)
    blob += b"\0" * (-len(blob) % 4)
    vcount = len(pos)
    doc = {
        "asset": {"version": "2.0", "generator": "gbr tests/cli/make_gltf.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": "model"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
        "materials": [{"name": "grey", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1],
                                                                "metallicFactor": 0.0, "roughnessFactor": 0.7}}],
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 12 * vcount},
            {"buffer": 0, "byteOffset": 12 * vcount, "byteLength": 12 * vcount},
            {"buffer": 0, "byteOffset": 24 * vcount, "byteLength": 2 * len(idx)},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": vcount, "type": "VEC3",
             "min": [min(p[k] for p in pos) for k in range(3)], "max": [max(p[k] for p in pos) for k in range(3)]},
            {"bufferView": 1, "componentType": 5126, "count": vcount, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5123, "count": len(idx), "type": "SCALAR"},
        ],
    }
    if args.light is not None:
        doc["extensionsUsed"] = ["KHR_lights_punctual"]
        doc["extensions"] = {"KHR_lights_punctual": {"lights": [
            {"type": "point", "color": [1.0, 0.9, 0.75], "intensity": args.light, "name": "lamp"}]}}
        doc["nodes"].append({"name": "lamp", "translation": [0.6, 1.6, 0.8],
                             "extensions": {"KHR_lights_punctual": {"light": 0}}})
        doc["scenes"][0]["nodes"].append(len(doc["nodes"]) - 1)
    if args.camera:
        eye = [float(v) for v in args.camera.split(",")]
        target = [0.0, 0.5, 0.0]
        f = [target[k] - eye[k] for k in range(3)]
        fl = math.sqrt(sum(c * c for c in f))
        f = [c / fl for c in f]
        # A rotation whose -Z is f and whose +Y is as close to world up as it can be.
        z = [-c for c in f]
        up = [0.0, 1.0, 0.0]
        x = [up[1] * z[2] - up[2] * z[1], up[2] * z[0] - up[0] * z[2], up[0] * z[1] - up[1] * z[0]]
        xl = math.sqrt(sum(c * c for c in x))
        x = [c / xl for c in x]
        y = [z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]]
        matrix = x + [0.0] + y + [0.0] + z + [0.0] + eye + [1.0]  # column-major
        doc["cameras"] = [{"type": "perspective", "name": "file-camera",
                           "perspective": {"yfov": 0.8, "aspectRatio": 16 / 9, "znear": 0.05, "zfar": 100}}]
        doc["nodes"].append({"name": "camera", "camera": 0, "matrix": matrix})
        doc["scenes"][0]["nodes"].append(len(doc["nodes"]) - 1)
    with open(args.out, "w") as f:
        json.dump(doc, f, indent=1)


if __name__ == "__main__":
    main()
