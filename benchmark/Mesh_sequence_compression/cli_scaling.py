#!/usr/bin/env python3
# Copyright (c) 2026 Mesh_sequence_compression contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Peak resident memory and speed of the command-line tool, end to end, on the generated sample
# (make_sample_sequence): encode from the PC2 cache, then decode back to PC2 and to MDD.
#
#   cli_scaling.py --tools DIR [--level L] [--frames F] [--bpvf B] [--work DIR] [--header]
#
# DIR holds mesh_sequence_codec and make_sample_sequence (a build's examples folder and its
# mesh_sequence_codec subfolder are searched). One CSV line per step, each run in its own
# process so that its peak (the child's ru_maxrss, in MiB) is its own:
#   step,vertices,frames,input_mib,seconds,peak_mib,peak_bytes_per_vertex_frame,mvf_per_s
# Times are wall-clock on a machine that may be shared: compare ratios of one run.

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time


def find_tool(folder, name):
    for sub in ("", "mesh_sequence_codec", os.path.join("examples", "Mesh_sequence_compression"),
                os.path.join("examples", "Mesh_sequence_compression", "mesh_sequence_codec")):
        path = os.path.join(folder, sub, name)
        if os.path.isfile(path) and os.access(path, os.X_OK):
            return path
    sys.exit("cli_scaling: %s not found under %s" % (name, folder))


def measured(command):
    """Runs command in a child of its own; returns (seconds, peak MiB of that child)."""
    probe = [sys.executable, "-c",
             "import resource, subprocess, sys, time\n"
             "t = time.monotonic()\n"
             "rc = subprocess.call(sys.argv[1:], stdout=subprocess.DEVNULL)\n"
             "print(time.monotonic() - t, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss, rc)\n"] + command
    out = subprocess.run(probe, check=True, capture_output=True, text=True).stdout.split()
    seconds, peak_kib, rc = float(out[0]), int(out[1]), int(out[2])
    if rc != 0:
        sys.exit("cli_scaling: %s failed (exit code %d)" % (" ".join(command), rc))
    return seconds, peak_kib / 1024.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tools", required=False, default=".")
    ap.add_argument("--level", type=int, default=6)
    ap.add_argument("--frames", type=int, default=1000)
    ap.add_argument("--bpvf", type=float, default=2.0)
    ap.add_argument("--work", default=None)
    ap.add_argument("--header", action="store_true")
    a = ap.parse_args()
    columns = "step,vertices,frames,input_mib,seconds,peak_mib,peak_bytes_per_vertex_frame,mvf_per_s"
    if a.header:
        print(columns)
        return
    codec = find_tool(a.tools, "mesh_sequence_codec")
    make = find_tool(a.tools, "make_sample_sequence")
    with tempfile.TemporaryDirectory(dir=a.work) as work:
        subprocess.run([make, work, "--level", str(a.level), "--frames", str(a.frames)], check=True,
                       stdout=subprocess.DEVNULL)
        obj, pc2 = os.path.join(work, "creature.obj"), os.path.join(work, "creature.pc2")
        V = 10 * 4 ** a.level + 2
        F = a.frames
        input_mib = os.path.getsize(pc2) / 1048576.0
        stream = os.path.join(work, "c.msc")
        steps = [("encode", [codec, "encode", "--mesh", obj, "--frames", pc2, "--bpvf", str(a.bpvf), "-o", stream,
                             "--quiet"]),
                 ("decode_pc2", [codec, "decode", stream, "-o", os.path.join(work, "d.pc2"), "--quiet"]),
                 ("decode_mdd", [codec, "decode", stream, "-o", os.path.join(work, "d.mdd"), "--quiet"])]
        for name, command in steps:
            seconds, peak = measured(command)
            print("%s,%d,%d,%.1f,%.4g,%.1f,%.1f,%.4g" % (name, V, F, input_mib, seconds, peak,
                                                      peak * 1048576.0 / (V * F), V * F / seconds / 1e6))
            sys.stdout.flush()
            if name.startswith("decode"):
                os.remove(command[4])


if __name__ == "__main__":
    main()
