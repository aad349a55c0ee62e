#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks the KG target mode (encode --kg) against the rate mode (encode --bpvf) of the same
tool, on the same sequence: a sweep of rates gives the rate mode's curve (KG error against rate);
each KG target's stream is placed on it, the rate the rate mode needs for the KG error achieved
interpolated linearly in rate against log KG between the two sweep points around it. Prints, per
target, the achieved KG error over the target (the promise: in [0.97, 1]) and the ratio of the
rates (the promise: at most 1.02). Python standard library only.

  kg_target_vs_rate.py --tool build/.../mesh_sequence_codec --mesh M.obj --frames A.pc2 [B.pc2]
                       --rates 0.5,0.7,1,1.4,2,2.8,4 --targets 0.5,0.2,0.1,0.05 [--threads 2]
"""

import argparse
import json
import math
import os
import subprocess
import tempfile


def encode(args, extra):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "s.msc")
        cmd = [args.tool, "encode", "--mesh", args.mesh, "--frames", *args.frames, "-o", out, "--json",
               "--threads", str(args.threads), *extra]
        r = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
        return r["bpvf"], r["kg_error"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tool", required=True)
    ap.add_argument("--mesh", required=True)
    ap.add_argument("--frames", nargs="+", required=True)
    ap.add_argument("--rates", required=True)
    ap.add_argument("--targets", required=True)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    curve = sorted(encode(args, ["--bpvf", r]) for r in args.rates.split(","))
    for b, k in curve:
        print("rate mode  %8.4f bpvf  KG %.5f %%" % (b, k))
    worst = 0
    for t in args.targets.split(","):
        b, k = encode(args, ["--kg", t])
        need = float("nan")
        for (b0, k0), (b1, k1) in zip(curve, curve[1:]):
            if min(k0, k1) <= k <= max(k0, k1) and k0 != k1:
                s = (math.log(k) - math.log(k0)) / (math.log(k1) - math.log(k0))
                need = b0 + s * (b1 - b0)
                break
        ratio = b / need
        worst = max(worst, ratio) if ratio == ratio else worst
        print("KG target %6s %%: %8.4f bpvf, KG %.5f %% (%.4f of the target); the rate mode needs %.4f bpvf: ratio %.4f"
              % (t, b, k, k / float(t), need, ratio))
    print("largest ratio: %.4f" % worst)


if __name__ == "__main__":
    main()
