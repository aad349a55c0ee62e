#!/usr/bin/env python3
# Copyright (c) 2026 Mesh_sequence_compression contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Renders a coloured PLY (as written by `mesh_sequence_codec segment -o` or
`benchmark_segmentation --ply-dir`) to a PNG, with the Python standard library only.

    render_segmentation.py IN.ply OUT.png [--size 640] [--up y] [--azimuth 30] [--elevation 15]

Orthographic view, z-buffer, Lambert shading of each triangle's normal; each pixel takes the
colour of the triangle's vertex nearest to it, so cluster boundaries stay sharp.
"""
import argparse
import math
import struct
import zlib


def read_ascii_ply(path):
    with open(path, "r") as f:
        if f.readline().strip() != "ply":
            raise SystemExit(path + ": not a PLY file")
        nv = nf = 0
        props = []
        element = None
        while True:
            line = f.readline()
            if not line:
                raise SystemExit(path + ": truncated header")
            w = line.split()
            if not w:
                continue
            if w[0] == "format" and w[1] != "ascii":
                raise SystemExit(path + ": only ASCII PLY is supported")
            if w[0] == "element":
                element = w[1]
                if element == "vertex":
                    nv = int(w[2])
                elif element == "face":
                    nf = int(w[2])
            elif w[0] == "property" and element == "vertex":
                props.append(w[-1])
            elif w[0] == "end_header":
                break
        ix, iy, iz = props.index("x"), props.index("y"), props.index("z")
        ir, ig, ib = props.index("red"), props.index("green"), props.index("blue")
        pts, cols = [], []
        for _ in range(nv):
            w = f.readline().split()
            pts.append((float(w[ix]), float(w[iy]), float(w[iz])))
            cols.append((int(w[ir]), int(w[ig]), int(w[ib])))
        tris = []
        for _ in range(nf):
            w = f.readline().split()
            n = int(w[0])
            idx = [int(x) for x in w[1:1 + n]]
            for k in range(1, n - 1):
                tris.append((idx[0], idx[k], idx[k + 1]))
    return pts, cols, tris


def write_png(path, width, height, rgb):
    raw = bytearray()
    for y in range(height):
        raw.append(0)
        raw.extend(rgb[y * width * 3:(y + 1) * width * 3])

    def chunk(tag, data):
        c = struct.pack(">I", len(data)) + tag + data
        return c + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(bytes(raw), 9)))
        f.write(chunk(b"IEND", b""))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("ply")
    ap.add_argument("png")
    ap.add_argument("--size", type=int, default=640)
    ap.add_argument("--up", choices=["x", "y", "z"], default="y")
    ap.add_argument("--azimuth", type=float, default=30.0, help="degrees around the up axis")
    ap.add_argument("--elevation", type=float, default=15.0, help="degrees above the horizon")
    a = ap.parse_args()

    pts, cols, tris = read_ascii_ply(a.ply)
    # world -> (right, up, towards the viewer)
    up = {"x": 0, "y": 1, "z": 2}[a.up]
    others = [i for i in range(3) if i != up]
    az, el = math.radians(a.azimuth), math.radians(a.elevation)

    def view(p):
        u, s, t = p[up], p[others[0]], p[others[1]]
        x = s * math.cos(az) - t * math.sin(az)
        z = s * math.sin(az) + t * math.cos(az)
        y = u * math.cos(el) - z * math.sin(el)
        z = u * math.sin(el) + z * math.cos(el)
        return (x, y, z)

    vp = [view(p) for p in pts]
    xs, ys = [p[0] for p in vp], [p[1] for p in vp]
    W = H = a.size
    margin = 0.05 * W
    scale = (W - 2 * margin) / max(max(xs) - min(xs), max(ys) - min(ys), 1e-300)
    cx, cy = (max(xs) + min(xs)) / 2, (max(ys) + min(ys)) / 2
    sp = [((p[0] - cx) * scale + W / 2, H / 2 - (p[1] - cy) * scale, p[2]) for p in vp]
    zbuf = [-float("inf")] * (W * H)
    img = bytearray([255] * (W * H * 3))
    light = (0.35, 0.5, 0.8)
    ln = math.sqrt(sum(c * c for c in light))
    light = tuple(c / ln for c in light)
    for (i, j, k) in tris:
        a0, b0, c0 = vp[i], vp[j], vp[k]
        e1 = (b0[0] - a0[0], b0[1] - a0[1], b0[2] - a0[2])
        e2 = (c0[0] - a0[0], c0[1] - a0[1], c0[2] - a0[2])
        n = (e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0])
        nl = math.sqrt(n[0] ** 2 + n[1] ** 2 + n[2] ** 2)
        if nl == 0:
            continue
        shade = abs(sum(n[q] * light[q] for q in range(3)) / nl)
        shade = 0.25 + 0.75 * shade
        (x0, y0, z0), (x1, y1, z1), (x2, y2, z2) = sp[i], sp[j], sp[k]
        den = (y1 - y2) * (x0 - x2) + (x2 - x1) * (y0 - y2)
        if den == 0:
            continue
        for py in range(max(0, int(min(y0, y1, y2))), min(H - 1, int(max(y0, y1, y2)) + 1) + 1):
            for px in range(max(0, int(min(x0, x1, x2))), min(W - 1, int(max(x0, x1, x2)) + 1) + 1):
                fx, fy = px + 0.5, py + 0.5
                w0 = ((y1 - y2) * (fx - x2) + (x2 - x1) * (fy - y2)) / den
                w1 = ((y2 - y0) * (fx - x2) + (x0 - x2) * (fy - y2)) / den
                w2 = 1 - w0 - w1
                if w0 < 0 or w1 < 0 or w2 < 0:
                    continue
                z = w0 * z0 + w1 * z1 + w2 * z2
                o = py * W + px
                if z <= zbuf[o]:
                    continue
                zbuf[o] = z
                v = i if (w0 >= w1 and w0 >= w2) else (j if w1 >= w2 else k)
                col = cols[v]
                img[3 * o:3 * o + 3] = bytes(min(255, int(c * shade)) for c in col)
    write_png(a.png, W, H, img)


if __name__ == "__main__":
    main()
