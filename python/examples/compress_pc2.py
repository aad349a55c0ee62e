#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Compresses an animated mesh given as a reference mesh (OBJ/OFF/PLY) and PC2 point caches,
decompresses it, and prints the rate, the KG error and the times.

  compress_pc2.py --mesh REF.obj --frames A.pc2 [B.pc2 ...] (--bpvf R | --lossless)
                  [--clusters K] [-o OUT.msc] [--decoded OUT.pc2]

For example, on the shared data beside the repository:
  PYTHONPATH=build/tests/python python3 python/examples/compress_pc2.py \\
      --mesh ../shared/data/dance/dance_frame0000.obj \\
      --frames ../shared/data/dance/dance_part1.pc2 ../shared/data/dance/dance_part2.pc2 --bpvf 2
"""

import argparse
import sys
import time

import numpy as np

import mesh_sequence_compression as msc


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--mesh", required=True, help="reference mesh: connectivity and vertex order")
    parser.add_argument("--frames", required=True, nargs="+", help="PC2 caches, frame 0 first (concatenated)")
    rate = parser.add_mutually_exclusive_group(required=True)
    rate.add_argument("--bpvf", type=float, help="target rate in bits per vertex per frame, every bit counted")
    rate.add_argument("--lossless", action="store_true", help="float32 coordinates bit for bit")
    parser.add_argument("--clusters", type=int, help="clusters of the segmentation (default: 30, or 1 if better)")
    parser.add_argument("-o", "--output", help="write the compressed stream to this file")
    parser.add_argument("--decoded", help="write the decoded frames to this PC2 file")
    args = parser.parse_args()

    clock = time.perf_counter()
    _, triangles = msc.read_mesh(args.mesh)
    frames = msc.read_pc2(args.frames)
    read_seconds = time.perf_counter() - clock
    F, V, _ = frames.shape
    print(f"read {V} vertices, {len(triangles)} triangles, {F} frames in {read_seconds:.2f} s")

    clock = time.perf_counter()
    data, stats = msc.encode(triangles, frames, args.bpvf or 6.0, lossless=args.lossless, clusters=args.clusters,
                             return_statistics=True)
    encode_seconds = time.perf_counter() - clock
    if args.output:
        with open(args.output, "wb") as out:
            out.write(data)

    clock = time.perf_counter()
    decoded = msc.decode(data)
    decode_seconds = time.perf_counter() - clock
    if args.decoded:
        msc.write_pc2(args.decoded, decoded)

    target = "lossless" if args.lossless else f"target {args.bpvf}"
    print(f"encoded into {len(data)} bytes: {stats['bpvf']:.4f} bpvf ({target}), {stats['clusters']} clusters,"
          f" in {encode_seconds:.2f} s")
    print("  sections: " + ", ".join(f"{name} {size}" for name, size in stats["sections"].items()))
    print(f"decoded in {decode_seconds:.3f} s: KG error {msc.kg_error(frames, decoded):.6g} %"
          f" (the encoder's figure {stats['kg_error']:.6g} %), RMSE {msc.rmse(frames, decoded):.6g},"
          f" max vertex error {msc.max_vertex_error(frames, decoded):.6g}")
    if args.lossless and not np.array_equal(decoded.astype(np.float32), frames):
        print("error: the lossless stream did not decode to the input", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (ValueError, OSError) as e:  # the library's messages name the problem and the file
        print(f"compress_pc2: error: {e}", file=sys.stderr)
        sys.exit(1)
