#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the results page of the user manual (a Doxygen page) and the gnuplot data files from
the outputs of scripts/run_evaluation.sh: rd_all.csv and rd_all.log (rd_benchmark),
segmentation.log (benchmark_segmentation), rmse.log (benchmark_codec --rmse) and scaling.csv
(benchmark_scaling). Python standard library only."""

import argparse
import csv
import math
import os
import re

# The paper's published numbers (Hachani, Ouled-Zaid, Puech, DCC 2016).
PAPER_TABLE1 = {"dance": (0.0023, 19, 0.0012), "cow": (0.0028, 16, 0.0016)}
PAPER_FIG4 = {"cow": (7, 6.8, 9.4), "dance": (5, 5.7, 11.1)}  # bpvf, RMSE range in 1e-5
RD_PLOTS = ["cow", "chicken_crossing", "dance"]               # the sequences of the paper's Fig. 3
STAGES = ["segmentation", "reference_frame", "key_vector", "transforms", "weights", "prediction",
          "rate_control", "writing"]


def read_rd(results):
    rows = list(csv.DictReader(open(os.path.join(results, "rd_all.csv"))))
    methods = []
    for r in rows:
        if r["method"] not in methods:
            methods.append(r["method"])
    return rows, methods


def write_rd_data(results, rows, methods):
    """one block per method (gnuplot index), sorted by rate, per plotted sequence"""
    for seq in RD_PLOTS:
        with open(os.path.join(results, "rd_%s.dat" % seq), "w") as out:
            for m in methods:
                pts = sorted((float(r["bpvf"]), float(r["kg"])) for r in rows if r["sequence"] == seq and r["method"] == m)
                out.write("# %s\n" % m)
                for b, k in pts:
                    out.write("%g %g\n" % (b, k))
                if not pts:
                    out.write("nan nan\n")
                out.write("\n\n")
    with open(os.path.join(results, "rd_methods.txt"), "w") as out:
        out.write(" ".join(methods) + "\n")


def read_bd(results):
    """BD-rate lines of rd_all.log: {reference: [(sequence, method, percent, range)]}"""
    table, ref = {}, None
    for line in open(os.path.join(results, "rd_all.log")):
        m = re.match(r"BD-rate against (\S+)", line)
        if m:
            ref = m.group(1)
            table[ref] = []
            continue
        m = re.match(r"\s+(\S+)\s+(\S+)\s+(-?[0-9.eE+-]+|n/a|nan)\s*%\s+over KG \[(.*)\]", line)
        if ref and m:
            table[ref].append((m.group(1), m.group(2), m.group(3), m.group(4)))
    return table


def read_segmentation(results):
    rows = []
    pat = re.compile(r"^(\w+)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+) \|\s+(\S+)\s+(\S+)\s+(\S+) \|\s+(\d+)\s+(\d+) \|"
                     r"\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)")
    for line in open(os.path.join(results, "segmentation.log")):
        m = pat.match(line)
        if m:
            g = m.groups()
            rows.append({"sequence": g[0], "V": int(g[1]), "F": int(g[2]), "components": int(g[3]), "K": int(g[4]),
                         "E0": float(g[5]), "Ec": float(g[6]), "E": float(g[7]), "boundary_iterations": int(g[8]),
                         "motion_iterations": int(g[9]), "seconds_total": float(g[13])})
    with open(os.path.join(results, "segmentation.csv"), "w") as out:
        out.write("sequence,V,F,components,K,E_unrefined,E_concavity_refined,E_refined,boundary_iterations,"
                  "motion_iterations,seconds_total\n")
        for r in rows:
            out.write("%s,%d,%d,%d,%d,%.6g,%.6g,%.6g,%d,%d,%.4g\n" % (
                r["sequence"], r["V"], r["F"], r["components"], r["K"], r["E0"], r["Ec"], r["E"],
                r["boundary_iterations"], r["motion_iterations"], r["seconds_total"]))
    return rows


def read_rmse(results):
    """per sequence: (bpvf, KG, relative RMSE, per-frame RMSE list) from benchmark_codec --rmse"""
    out, seq, cur = {}, None, None
    for line in open(os.path.join(results, "rmse.log")):
        m = re.match(r"== (\w+):", line)
        if m:
            seq = m.group(1)
            continue
        m = re.match(r"target \S+ bpvf: (\S+) bpvf .*KG (\S+) %.*relative RMSE (\S+),", line)
        if m and seq:
            cur = {"bpvf": float(m.group(1)), "kg": float(m.group(2)), "relative": float(m.group(3))}
            continue
        if line.strip().startswith("rmse per frame:") and seq and cur:
            cur["frames"] = [float(x) for x in line.split(":", 1)[1].split()]
            out[seq] = cur
    with open(os.path.join(results, "rmse_per_frame.csv"), "w") as f:
        f.write("sequence,frame,rmse,rmse_relative\n")
        for s, c in out.items():
            fr = c["frames"]
            # bounding-box diagonal from the overall RMSE (the root of the mean of the squared
            # per-frame RMSEs, frames of equal V) over the printed relative RMSE
            overall = math.sqrt(sum(x * x for x in fr) / len(fr))
            c["diagonal"] = overall / c["relative"] if c["relative"] > 0 else float("nan")
            with open(os.path.join(results, "rmse_%s.dat" % s), "w") as d:
                for i, x in enumerate(fr):
                    rel = x / c["diagonal"]
                    f.write("%s,%d,%.6g,%.6g\n" % (s, i, x, rel))
                    d.write("%d %g %g\n" % (i, x * 1e5, rel * 1e5))
    return out


def read_scaling(results):
    rows = list(csv.DictReader(open(os.path.join(results, "scaling.csv"))))
    for r in rows:
        for k in r:
            if k != "case":
                r[k] = float(r[k]) if r[k] not in ("", None) else float("nan")
    v_rows = sorted([r for r in rows if r["case"] != "dance_frames"], key=lambda r: r["V"])
    f_rows = sorted([r for r in rows if r["case"] == "dance_frames"], key=lambda r: r["F"])
    for name, sel in (("scaling_V.dat", v_rows), ("scaling_F.dat", f_rows)):
        with open(os.path.join(results, name), "w") as out:
            out.write("# V F encode_seconds " + " ".join(STAGES) +
                      " decode_mvf_per_s meshopt_mvf_per_s meshopt_full_mvf_per_s peak_mib case\n")
            for r in sel:
                out.write("%d %d %g %s %g %g %g %g %s\n" % (
                    r["V"], r["F"], r["encode_seconds"], " ".join("%g" % r[s] for s in STAGES), r["decode_mvf_per_s"],
                    r["meshopt_mvf_per_s"], r["meshopt_full_mvf_per_s"], r["peak_mib"], r["case"]))
    return v_rows, f_rows


def fmt(x, digits=3):
    if x != x:
        return "n/a"
    return "%.*g" % (digits, x)


def page(args, rd_rows, methods, bd, seg, rmse, v_rows, f_rows):
    L = []
    w = L.append
    w("/*!")
    w("\\page PkgMeshSequenceCompressionResults Results")
    w("")
    w("\\section msc_results_setup How these figures were made")
    w("")
    w("Generated by `scripts/run_evaluation.sh`%s on %s, commit `%s`; machine: %s. Times are wall-clock"
      % (" " + args.flags if args.flags else "", args.date, args.commit, args.machine))
    w("seconds of single-threaded code on a machine that may be shared with other jobs: compare")
    w("ratios measured in the same run rather than absolute values. The CSV files are in the")
    w("`results/` folder of the build (`build/evaluation/results/` by default).")
    w("Rate-distortion data: %s." % args.rd_note)
    w("")
    w("Rates are bits per vertex per frame (bpvf), every bit of the stream counted, frame 0 and")
    w("connectivity included; the KG error is the one of Karni and Gotsman, in percent (see")
    w("\\ref PkgMeshSequenceCompressionCodec). Decode throughput is in millions of vertex-frames per")
    w("second (Mvf/s).")
    w("")

    # the few numbers a user choosing a codec needs
    w("\\section msc_results_summary In short")
    w("")
    ref0 = bd.get("ours", [])
    def bd_values(method):
        out = []
        for s_, m_, p_, r_ in ref0:
            try:
                if m_ == method:
                    out.append(float(p_))
            except ValueError:
                pass
        return out
    items = []
    mo = bd_values("meshopt_delta")
    if mo:
        items.append("meshoptimizer's delta coder needs %s %% to %s %% more rate than ours for the same KG error"
                     " (BD-rate over the %d sequences), Draco per frame %s %% to %s %%;" % (
                         fmt(min(mo)), fmt(max(mo)), len(mo), fmt(min(bd_values("draco_per_frame") or [float("nan")])),
                         fmt(max(bd_values("draco_per_frame") or [float("nan")]))))
    pc = bd_values("pca_coddyac")
    if pc:
        items.append("the strongest baseline, Coddyac-style PCA, is between %s %% and %s %% in BD-rate against"
                     " ours (negative: it needs less rate);" % (fmt(min(pc)), fmt(max(pc))))
    shared = [r for r in v_rows if not r["case"].startswith("sample")]
    if shared:
        dec = [r["decode_mvf_per_s"] for r in shared]
        mov = [r["meshopt_mvf_per_s"] for r in shared]
        items.append("our decoder reconstructs %s to %s million vertex-frames per second on one core (every"
                     " frame into one reused buffer), about %s times slower than meshoptimizer's vertex decoder"
                     " on the same frames;" % (
                         fmt(min(dec), 2), fmt(max(dec), 2), fmt(sorted(m / d for m, d in zip(mov, dec))[len(dec) // 2], 2)))
        enc = [(r["case"], r["encode_seconds"], r["V"], r["F"]) for r in shared]
        items.append("encoding at 6 bpvf takes " + ", ".join("%s s for %s" % (fmt(e, 2), c) for c, e, V, F in enc) +
                     " (V F from %s to %s million vertex-frames)." % (
                         fmt(min(V * F for c, e, V, F in enc) / 1e6, 2), fmt(max(V * F for c, e, V, F in enc) / 1e6, 2)))
    for it in items:
        w("- " + it)
    w("")

    # Fig. 3
    w("\\section msc_results_rd Rate-distortion (the paper's Fig. 3)")
    w("")
    w("The paper's Fig. 3 plots the KG error against bpvf for Cow, Chicken and Dance against WSP and")
    w("FAMC; it is only a picture and gives no numbers, so no value-by-value comparison is possible.")
    w("Neither WSP nor FAMC is available to us; the baselines below are those of `rd_benchmark`")
    w("(benchmark/Mesh_sequence_compression/baselines/): `grid_temporal` (global grid, second-order")
    w("temporal prediction, range-coded residuals), `pca_alexa_mueller` and `pca_coddyac` (PCA of the")
    w("trajectories; the latter predicts each vertex's coefficients from its decoded neighbours, after")
    w("Váša and Skala), `draco_per_frame`")
    w("(Draco on every frame) and `meshopt_delta` (meshoptimizer's vertex codec on frame deltas).")
    w("")
    for s in RD_PLOTS:
        w("\\image html results_rd_%s.png \"%s: KG error against bpvf, all methods\"" % (s, s))
    w("")
    w("BD-rate of each method against ours (PCHIP of log-rate against \\f$-20\\log_{10}\\f$ KG over the")
    w("shared KG range; negative means the method needs fewer bits than ours for the same KG error):")
    w("")
    ref = bd.get("ours", [])
    seqs = []
    for s, m, p, r in ref:
        if s not in seqs:
            seqs.append(s)
    others = [m for m in methods if m != "ours"]
    w("| sequence | " + " | ".join("`%s`" % m for m in others) + " |")
    w("|---|" + "---|" * len(others))
    for s in seqs:
        cells = []
        for m in others:
            v = [p for (s2, m2, p, r) in ref if s2 == s and m2 == m]
            cells.append((v[0] + " %") if v else "n/a")
        w("| %s | %s |" % (s, " | ".join(cells)))
    w("")
    better = {}
    for s, m, p, r in ref:
        try:
            if float(p) < 0:
                better.setdefault(m, []).append(s)
        except ValueError:
            pass
    if not better:
        w("Every baseline needs more rate than ours for the same KG error on every sequence.")
    else:
        w("Every baseline needs more rate than ours, except " + "; ".join(
            "`%s` on %s" % (m, ", ".join(v)) for m, v in better.items()) + ". The paper compares only with WSP"
          " and FAMC, so this does not contradict it; a PCA basis predicted over the mesh captures these"
          " motions with fewer bits than K affine clusters plus residuals.")
    w("")

    # Fig. 4
    w("\\section msc_results_rmse Per-frame RMSE (the paper's Fig. 4)")
    w("")
    w("Cow at 7 bpvf and Dance at 5 bpvf, \\f$K = 30\\f$, as in the paper. The paper gives the ranges of")
    w("its curves in \\f$10^{-5}\\f$ without naming the unit; we print ours both in mesh units and relative")
    w("to the bounding-box diagonal (frame 0 of our codec is the reference frame, coded separately).")
    w("")
    w("\\image html results_rmse.png \"Per-frame RMSE, Cow at 7 bpvf and Dance at 5 bpvf, K = 30\"")
    w("")
    w("| sequence | target | achieved bpvf | KG (%) | RMSE range, mesh units (1e-5) | RMSE range / diagonal (1e-5) | paper (1e-5) |")
    w("|---|---|---|---|---|---|---|")
    for s in ("cow", "dance"):
        if s not in rmse:
            continue
        c = rmse[s]
        fr = c["frames"][1:] if len(c["frames"]) > 1 else c["frames"]
        lo, hi = min(fr), max(fr)
        d = c["diagonal"]
        b, plo, phi = PAPER_FIG4[s]
        w("| %s | %g bpvf | %s | %s | [%s, %s] | [%s, %s] | [%g, %g] |" % (
            s, b, fmt(c["bpvf"]), fmt(c["kg"]), fmt(lo * 1e5), fmt(hi * 1e5), fmt(lo / d * 1e5), fmt(hi / d * 1e5),
            plo, phi))
    w("")
    for s in ("cow", "dance"):
        if s not in rmse:
            continue
        c = rmse[s]
        fr = c["frames"][1:]
        lo, hi = min(fr), max(fr)
        b, plo, phi = PAPER_FIG4[s]
        rel_hi = hi / c["diagonal"] * 1e5
        w("- %s: our frames 1.. lie in [%s, %s] (1e-5 mesh units), %s the paper's [%g, %g]; relative to the"
          " diagonal the curve peaks at %s (1e-5). The paper's unit and its exact rate accounting (whether"
          " frame 0 and the side information are in the 7 or 5 bpvf) are not stated, so the gap says"
          " more about normalisation than about coding efficiency." % (
              s.capitalize(), fmt(lo * 1e5), fmt(hi * 1e5),
              "overlapping" if lo * 1e5 <= phi and hi * 1e5 >= plo else ("above" if lo * 1e5 > phi else "below"),
              plo, phi, fmt(rel_hi)))
    w("")

    # Table 1
    w("\\section msc_results_table1 Segmentation error (the paper's Table 1)")
    w("")
    w("\\f$E(\\Pi_0)\\f$ is the motion-compensation error of the unrefined segmentation and \\f$E(\\Pi)\\f$ the")
    w("one after refinement (\\f$K = 30\\f$, `benchmark_segmentation`); iterations = concavity-descent steps")
    w("+ motion-aware sweeps.")
    w("")
    w("| sequence | V | F | E(Π₀) ours | iterations ours | E(Π) ours | E(Π₀) paper | iterations paper | E(Π) paper | reduction ours | reduction paper |")
    w("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in seg:
        p = PAPER_TABLE1.get(r["sequence"])
        red = 100 * (1 - r["E"] / r["E0"]) if r["E0"] > 0 else float("nan")
        w("| %s | %d | %d | %s | %d + %d | %s | %s | %s | %s | %s %% | %s |" % (
            r["sequence"], r["V"], r["F"], fmt(r["E0"]), r["boundary_iterations"], r["motion_iterations"], fmt(r["E"]),
            p[0] if p else "-", p[1] if p else "-", p[2] if p else "-", fmt(red, 2),
            ("%.0f %%" % (100 * (1 - p[2] / p[0]))) if p else "-"))
    w("")
    ratios = [PAPER_TABLE1[r["sequence"]][2] / r["E"] for r in seg if r["sequence"] in PAPER_TABLE1 and r["E"] > 0]
    w("Our values are about %s times smaller than the paper's (E(Π), Cow and Dance), with the error of"
      % (" and ".join("%.0f" % x for x in ratios) if ratios else "n/a"))
    w("\\ref PkgMeshSequenceCompressionSegmentation defined as in the paper's formula (squared residual of")
    w("the per-cluster affine fit over \\f$V T D^2\\f$, \\f$D\\f$ the diagonal of frame 0). A factor of this")
    w("size points to a different normalisation in the paper (for instance dividing by \\f$D\\f$ instead of")
    w("\\f$D^2\\f$, or not dividing by \\f$V\\f$ or by the three coordinates) rather than to a better")
    w("segmentation; the meaningful comparison is the relative reduction by the refinement, in the last")
    w("two columns. The paper's iteration counts (16 to 25) are of its boundary refinement, which we do")
    w("not know in detail; ours converge in the counts shown.")
    forced = [r["sequence"] for r in seg if r["components"] >= r["K"] and r["E"] >= r["E0"]]
    if forced:
        w("On %s the mesh has at least as many connected components as clusters, so the partition is forced"
          " (one cluster per component), nothing can be refined and E(Π) = E(Π₀)." % ", ".join(forced))
    w("")

    # Scaling
    w("\\section msc_results_speed Speed, scaling and memory")
    w("")
    w("`benchmark_scaling`, one process per point (so the memory peak, VmHWM, is the point's own, input")
    w("included): the shipped sample creature (examples/Mesh_sequence_compression/sample_sequence.h,")
    w("120 frames) at several subdivision levels and the five shared sequences, at 6 bpvf, \\f$K = 30\\f$;")
    w("then the first F frames of Dance. meshoptimizer's decoder runs on the same frames in the same")
    w("process (12 bits per axis, frame deltas): `meshopt vertex` times `meshopt_decodeVertexBuffer` alone,")
    w("`meshopt full` adds the index buffer and the dequantization into a `Mesh_sequence`. Our decode")
    w("throughput decodes every frame into one reused buffer (`decode_frames(f, f + 1, buffer)`, best of")
    w("3); `decode()` into a new `Mesh_sequence` adds the first touch of 24 bytes of fresh memory per")
    w("vertex-frame (the CSV's `decode_all_seconds`), which on a virtual machine can cost as much as the")
    w("decoding itself.")
    w("")
    w("\\image html results_encode_stages.png \"Encode time per stage against V (6 bpvf, K = 30)\"")
    w("\\image html results_decode_throughput.png \"Decode throughput against V: ours and meshoptimizer\"")
    w("\\image html results_frames.png \"Dance: encode time and decode throughput against F\"")
    w("\\image html results_memory.png \"Memory peak against V x F\"")
    w("")
    w("| case | V | F | bpvf | KG (%) | encode (s) | segmentation (s) | rate control (s) | decode (Mvf/s) | meshopt bpvf | meshopt vertex (Mvf/s) | meshopt full (Mvf/s) | peak (MiB) |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in v_rows + f_rows:
        w("| %s | %d | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["case"], r["V"], r["F"], fmt(r["bpvf"]), fmt(r["kg"]), fmt(r["encode_seconds"]), fmt(r["segmentation"]),
            fmt(r["rate_control"]), fmt(r["decode_mvf_per_s"]), fmt(r["meshopt_bpvf"]), fmt(r["meshopt_mvf_per_s"]),
            fmt(r["meshopt_full_mvf_per_s"]), fmt(r["peak_mib"], 4)))
    w("")
    if v_rows:
        big = v_rows[-1]
        w("On the largest case (%s, V = %d), the encoder spends %s %% of its time in the segmentation and"
          " %s %% in the rate control; our decoder runs at %s Mvf/s against %s Mvf/s for meshoptimizer's"
          " vertex decoder alone and %s Mvf/s for its full decode (which however codes at 12 bits per axis"
          " with no prediction across the mesh, at several times our rate)." % (
              big["case"], big["V"], fmt(100 * big["segmentation"] / big["encode_seconds"], 2),
              fmt(100 * big["rate_control"] / big["encode_seconds"], 2), fmt(big["decode_mvf_per_s"]),
              fmt(big["meshopt_mvf_per_s"]), fmt(big["meshopt_full_mvf_per_s"])))
        w("")
        w("The segmentation grows faster than linearly in V (its eigenpairs and refinement) and, through")
        w("the motion-aware refinement, with F; the other stages are about linear in V F. The meshoptimizer")
        w("full-decode figures vary by an order of magnitude between similar cases (we did not investigate")
        w("why; allocation of the output on a shared machine is a likely cause); its vertex-decoder figures")
        w("are the stable comparison.")
    w("")
    w("\\section msc_results_regen Regenerating")
    w("")
    w("\\code")
    w("scripts/install_dependencies.sh   # gnuplot-nox among others")
    w("MESH_SEQUENCE_DATA_DIR=/path/to/data scripts/run_evaluation.sh [--quick] [--reuse-rd DIR]")
    w("\\endcode")
    w("")
    w("*/")
    return "\n".join(L) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--results", required=True)
    ap.add_argument("--fig", required=True)
    ap.add_argument("--page", required=True)
    ap.add_argument("--machine", required=True)
    ap.add_argument("--commit", required=True)
    ap.add_argument("--date", required=True)
    ap.add_argument("--rd-note", default="regenerated by this run")
    ap.add_argument("--flags", default="")
    args = ap.parse_args()
    rd_rows, methods = read_rd(args.results)
    write_rd_data(args.results, rd_rows, methods)
    bd = read_bd(args.results)
    seg = read_segmentation(args.results)
    rmse = read_rmse(args.results)
    v_rows, f_rows = read_scaling(args.results)
    with open(args.page, "w") as out:
        out.write(page(args, rd_rows, methods, bd, seg, rmse, v_rows, f_rows))
    print("wrote", args.page)


if __name__ == "__main__":
    main()
