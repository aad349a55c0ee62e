#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the results page of the user manual (a Doxygen page) and the gnuplot data files from
the outputs of scripts/run_evaluation.sh: rd_all.csv and rd_all.log (rd_benchmark),
segmentation.log (benchmark_segmentation), rmse.log (benchmark_codec --rmse), scaling.csv
(benchmark_scaling) and max_error.csv (benchmark_max_error, when it was built). Python standard library only."""

import argparse
import csv
import math
import os
import re

# The paper's published numbers (Hachani, Ouled-Zaid, Puech, DCC 2016).
PAPER_TABLE1 = {"dance": (0.0023, 19, 0.0012), "cow": (0.0028, 16, 0.0016)}
PAPER_FIG4 = {"cow": (7, 6.8, 9.4), "dance": (5, 5.7, 11.1)}  # bpvf, RMSE range in 1e-5
RD_PLOTS = ["cow", "chicken_crossing", "dance", "horse_gallop", "samba"]  # every shared sequence
STAGES = ["segmentation", "reference_frame", "key_vector", "transforms", "weights", "prediction",
          "rate_control", "writing"]


def read_rd(results):
    rows = list(csv.DictReader(open(os.path.join(results, "rd_all.csv"))))
    methods = []
    for r in rows:
        if r["method"] not in methods:
            methods.append(r["method"])
    return rows, methods


def write_rd_data(results, rows, methods, published):
    """one block per method (gnuplot index), sorted by rate, per plotted sequence: bpvf KG STED;
    the published figures (published, not re-run) in pub_<sequence>.dat: bpvf KG"""
    for seq in RD_PLOTS:
        with open(os.path.join(results, "rd_%s.dat" % seq), "w") as out:
            for m in methods:
                pts = sorted((num(r["bpvf"]), num(r["kg"]), num(r.get("sted", ""))) for r in rows
                             if r["sequence"] == seq and r["method"] == m)
                out.write("# %s\n" % m)
                for b, k, st in pts:
                    out.write("%g %g %g\n" % (b, k, st))
                if not pts:
                    out.write("nan nan nan\n")
                out.write("\n\n")
        with open(os.path.join(results, "pub_%s.dat" % seq), "w") as out:
            pts = [(num(p["bpvf"]), num(p["kg"])) for p in published if p["sequence"] == seq]
            pts = [(b, k) for b, k in pts if b == b and k == k]
            for b, k in pts:
                out.write("%g %g\n" % (b, k))
            if not pts:
                out.write("nan nan\n")
    with open(os.path.join(results, "rd_methods.txt"), "w") as out:
        out.write(" ".join(methods) + "\n")


def num(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return float("nan")


def read_csv(path):
    return list(csv.DictReader(open(path))) if os.path.exists(path) else []


def read_bd(results):
    """rd_all.bd.csv (every ordered pair) and rd_all.summary.csv of rd_benchmark"""
    return read_csv(os.path.join(results, "rd_all.bd.csv")), read_csv(os.path.join(results, "rd_all.summary.csv"))


def read_segmentation(results):
    rows = []
    # benchmark_segmentation: sequence V F C K | E(Reeb) E(Pi_0) E(conc.) E(Pi) | conc. Pi/Pi_0 |
    # paper drop | moved m.it | eigen geom motion geo-only
    pat = re.compile(r"^(\w+)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+) \|\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+) \|"
                     r"\s+\S+\s+\S+ \|\s+\S+\s+\S+ \|\s+(\d+)/(\d+)\s+(\d+) \|\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)")
    for line in open(os.path.join(results, "segmentation.log")):
        m = pat.match(line)
        if m:
            g = m.groups()
            rows.append({"sequence": g[0], "V": int(g[1]), "F": int(g[2]), "components": int(g[3]), "K": int(g[4]),
                         "Ereeb": float(g[5]), "E0": float(g[6]), "Ec": float(g[7]), "E": float(g[8]),
                         "boundaries_moved": int(g[9]), "boundaries": int(g[10]), "motion_iterations": int(g[11]),
                         "seconds_total": float(g[13]) + float(g[14])})
    with open(os.path.join(results, "segmentation.csv"), "w") as out:
        out.write("sequence,V,F,components,K,E_reeb_graph,E_unrefined,E_concavity_refined,E_refined,boundaries_moved,"
                  "boundaries,motion_iterations,seconds_total\n")
        for r in rows:
            out.write("%s,%d,%d,%d,%d,%.6g,%.6g,%.6g,%.6g,%d,%d,%d,%.4g\n" % (
                r["sequence"], r["V"], r["F"], r["components"], r["K"], r["Ereeb"], r["E0"], r["Ec"], r["E"],
                r["boundaries_moved"], r["boundaries"], r["motion_iterations"], r["seconds_total"]))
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


def read_scaling_exponents(results):
    """scaling_exponents.csv (benchmark_scaling --exponents scaling.csv), or [] when absent."""
    path = os.path.join(results, "scaling_exponents.csv")
    if not os.path.exists(path):
        return []
    return list(csv.DictReader(open(path)))


EXPONENT_NAMES = {"encode_seconds": "encode time", "segmentation": "segmentation time",
                  "rate_control": "rate-control time", "decode_seconds": "decode time", "peak_mib": "memory peak"}


# What every method's rate includes (the same connectivity for all, see rd_benchmark.cpp).
# columns: connectivity, vertex order, triangle order, frame 0, side information, description
METHOD_NOTES = {
    "ours": ("static coder", "kept", "not kept", "static coder (reference mesh)",
             "key vector, transforms, weights, residual basis, rate-control parameters",
             "this package's codec, `Mesh_sequence_encoder` with default settings (trajectory basis; K = 30 or 1, "
             "as the encoder chooses)"),
    "ours_no_connectivity": ("none (a 64-bit hash)", "none (the receiver's)", "not kept", "reference mesh section",
                             "key vector, transforms, weights, residual basis, rate-control parameters",
                             "the same with `omit_connectivity(true)`: for a receiver that has the mesh"),
    "ours_paper": ("static coder", "kept", "not kept", "static coder (reference mesh)",
                   "key vector, transforms, weights, rate-control parameters",
                   "the paper's scheme, `trajectory_basis(false)`, K = 30"),
    "ours_basis_k30": ("static coder", "kept", "not kept", "static coder (reference mesh)",
                       "key vector, transforms, weights, residual basis, rate-control parameters",
                       "ablation: the trajectory basis with K = 30, no one-cluster trial"),
    "grid_temporal": ("static coder", "kept", "not kept", "in its stream (parallelogram)", "header",
                      "global grid, second-order temporal prediction, range-coded residuals (the floor)"),
    "pca_alexa_mueller": ("static coder", "kept", "not kept", "in the basis and coefficients",
                          "basis, mean, per-frame motion", "PCA of the coordinate trajectories (Alexa and Müller 2000)"),
    "pca_plain": ("static coder", "kept", "not kept", "in the basis and coefficients", "basis, mean",
                  "plain PCA of the coordinate trajectories"),
    "pca_coddyac": ("static coder", "kept", "not kept", "in the basis and coefficients", "basis, mean",
                    "PCA of the coordinate trajectories about the mean shape, coefficients predicted over the mesh"),
    "coddyac": ("static coder", "kept", "not kept", "in the basis and coefficients", "basis, mean trajectory",
                "Coddyac (Váša and Skala 2007): PCA of the vertex trajectories, coefficients predicted by parallelogram"),
    "draco_per_frame": ("Draco, every frame", "coded map to Draco's order", "not kept", "Draco frame", "none",
                        "Draco on every frame, one global quantization grid"),
    "meshopt_delta": ("meshopt index buffer", "kept", "kept", "meshopt vertex buffer", "header",
                      "meshoptimizer's vertex codec on quantized frame deltas"),
    "meshopt_zstd": ("meshopt index buffer, in zstd", "permutation back to the input order, in zstd",
                     "not kept (cache-optimized)", "meshopt vertex buffer, in zstd", "header",
                     "meshoptimizer as its documentation recommends: vertex cache and fetch optimization, its"
                     " index and vertex codecs, then zstd -19 over the whole stream"),
}


def method_note(m, i):
    n = METHOD_NOTES.get(m)
    if n:
        return n[i]
    if m.startswith("dynapack"):
        kind = m.split("_", 1)[-1]
        return ("static coder", "kept", "not kept", "in its stream (parallelogram)",
                "header" + (", one predictor bit per frame" if kind == "adaptive" else ""),
                "Dynapack (Ibarria and Rossignac 2003), global grid, %s" % (
                    "ELP or Replica chosen per frame (our addition)" if kind == "adaptive" else kind.upper() + " predictor"
                    if kind == "elp" else "Replica predictor"))[i]
    return "?"


def peers_of(methods):
    """the other codecs (our own variants are not peers)"""
    return [m for m in methods if not m.startswith("ours")]


def summary_value(summary, seq, method, key):
    for r in summary:
        if r["sequence"] == seq and r["method"] == method:
            return num(r.get(key, ""))
    return float("nan")


def bd_row(bd, seq, ref, method):
    for r in bd:
        if r["sequence"] == seq and r["reference"] == ref and r["method"] == method:
            return r
    return None


def strongest_peer(summary, seq, methods):
    """the peer with the lowest rate at KG 0.5 % (else at 0.2 %, else the lowest KG reached)"""
    best = None
    for key in ("rate_at_kg_0.5", "rate_at_kg_0.2"):
        cands = [(summary_value(summary, seq, m, key), m) for m in peers_of(methods)]
        cands = [c for c in cands if c[0] == c[0]]
        if cands:
            best = min(cands)[1]
            return best, key
    return None, None


def minimum_rate(rd_rows, seq):
    vals = []
    for r in rd_rows:
        if r["sequence"] == seq and r["method"] == "ours":
            m = re.search(r"minimum_bpvf=([0-9.eE+-]+)", r.get("notes", ""))
            if m:
                vals.append(float(m.group(1)))
    return min(vals) if vals else float("nan")


def read_published(path):
    return read_csv(path)


def fmt(x, digits=3):
    if x != x:
        return "n/a"
    return "%.*g" % (digits, x)


def max_error_section(rows, note):
    """The section on rate against a guaranteed maximum vertex error (benchmark_max_error's CSV):
    per sequence and relative bound, ours, the best ZFP layout of the whole sequence and per
    frame, ZFP with its own tolerances in the input's order, and the lossless modes."""
    out = []
    w = out.append
    w("\\section msc_results_max_error Rate at a guaranteed maximum vertex error")
    w("")
    w("`benchmark_max_error` (%s): our `relative_max_vertex_error` mode against ZFP's fixed-accuracy" % note)
    w("mode (libzfp-dev) on the same float32 positions, every rate charged the connectivity (the static")
    w("mesh coder's bytes, as every peer). ZFP bounds each value, not each vertex, so its tolerance is")
    w("searched for the largest whose *measured* maximum Euclidean vertex error is within the bound: its")
    w("own power-of-two tolerances (\"plain\", the input's vertex order), then a bisection with the data")
    w("scaled, also in the static coder's traversal order; the best of the layouts is shown (whole")
    w("sequence: \\f$V \\times 3 \\times F\\f$ or three \\f$V \\times F\\f$ planes; per frame: \\f$V \\times 3\\f$ or three 1-D")
    w("arrays). The maximum error of every method is measured on its decoded frames; err/E is that over the bound.")
    w("")
    w("| sequence | bound / diagonal | ours bpvf (err/E) | best ZFP, whole sequence (err/E) | best ZFP, per frame | plain ZFP | ours / best ZFP | ours lossless |")
    w("|---|---|---|---|---|---|---|---|")
    seqs = []
    for r in rows:
        if r["sequence"] not in seqs:
            seqs.append(r["sequence"])
    for seq in seqs:
        rs = [r for r in rows if r["sequence"] == seq]
        lossless = [num(r["bpvf"]) for r in rs if r["method"] == "ours_lossless"]
        bounds = sorted({num(r["relative_error"]) for r in rs if r["relative_error"]}, reverse=True)
        for b in bounds:
            at = [r for r in rs if r["relative_error"] and num(r["relative_error"]) == b]
            ours = [r for r in at if r["method"] == "ours_max_error"]
            whole = [r for r in at if r["method"].startswith("zfp_seq")]
            frame = [r for r in at if r["method"].startswith("zfp_frame")]
            plain = [r for r in at if r["method"] in ("zfp_seq_3d", "zfp_seq_planes", "zfp_frame_2d", "zfp_frame_1d")]
            best = lambda xs: min(xs, key=lambda r: num(r["bpvf"])) if xs else None
            bw, bf, bp = best(whole), best(frame), best(plain)
            o = ours[0] if ours else None
            def cell(r):
                return "-" if r is None else "%s (%s)" % (fmt(num(r["bpvf"])), fmt(num(r["max_error_relative"]) / b, 5))
            zbest = min([num(r["bpvf"]) for r in (bw, bf) if r is not None] or [float("nan")])
            w("| %s | %g | %s | %s | %s | %s | %s | %s |" % (
                seq, b, cell(o), cell(bw), cell(bf), "-" if bp is None else fmt(num(bp["bpvf"])),
                fmt(num(o["bpvf"]) / zbest) if o is not None else "-", fmt(lossless[0]) if lossless else "-"))
    w("")
    return out


def page(args, rd_rows, methods, bd, seg, rmse, v_rows, f_rows, published, exponents=()):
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

    # the few numbers a user choosing a codec needs: the strongest peer first
    bd, summary = bd
    seqs = [s for s in RD_PLOTS if any(r["sequence"] == s for r in rd_rows)]
    w("\\section msc_results_summary In short")
    w("")
    w("Per sequence, the strongest peer (the one needing the least rate for a KG error of 0.5 %, else")
    w("0.2 %) against our codec at its default settings (rates interpolated on each method's curve as")
    w("BD-rate does; n/a where a curve does not reach that KG error):")
    w("")
    w("| sequence | strongest peer | its rate at KG 0.5 / 0.2 % | ours at KG 0.5 / 0.2 % | BD-rate of ours against it | shared KG range | curves cross at KG | our lowest rate (default settings) |")
    w("|---|---|---|---|---|---|---|---|")
    for s in seqs:
        peer, key = strongest_peer(summary, s, methods)
        if not peer:
            continue
        r = bd_row(bd, s, peer, "ours")
        w("| %s | `%s` | %s / %s | %s / %s | %s | %s | %s | %s bpvf |" % (
            s, peer, fmt(summary_value(summary, s, peer, "rate_at_kg_0.5")),
            fmt(summary_value(summary, s, peer, "rate_at_kg_0.2")),
            fmt(summary_value(summary, s, "ours", "rate_at_kg_0.5")), fmt(summary_value(summary, s, "ours", "rate_at_kg_0.2")),
            (fmt(num(r["bd_rate_percent"])) + " %") if r and r["bd_rate_percent"] else "n/a",
            ("[%s, %s]" % (fmt(num(r["kg_low"])), fmt(num(r["kg_high"])))) if r and r["kg_low"] else "none",
            (", ".join(fmt(num(x)) for x in r["crossings_kg"].split(";")) if r and r["crossings_kg"] else "none"),
            fmt(minimum_rate(rd_rows, s))))
    w("")
    w("A negative BD-rate means our codec needs less rate than the peer for the same KG error, over")
    w("the KG range both curves cover; where the curves cross, the sign differs on either side of the")
    w("crossing. Our lowest rate is the encoder's own `minimum_bpvf` (every residual zero) at the")
    w("default settings: below it the encoder refuses the target.")
    w("")
    shared = [r for r in v_rows if not r["case"].startswith("sample")]
    if shared:
        dec = [r["decode_mvf_per_s"] for r in shared]
        mov = [r["meshopt_mvf_per_s"] for r in shared]
        w("Speed: our decoder reconstructs %s to %s million vertex-frames per second on one core (every"
          " frame into one reused buffer), about %s times slower than meshoptimizer's vertex decoder on"
          " the same frames; encoding at 6 bpvf takes %s." % (
              fmt(min(dec), 2), fmt(max(dec), 2), fmt(sorted(m / d for m, d in zip(mov, dec))[len(dec) // 2], 2),
              ", ".join("%s s for %s" % (fmt(r["encode_seconds"], 2), r["case"]) for r in shared)))
        w("")

    # what the rates include
    ablation = [("the paper's scheme (`ours_paper`: frame by frame, K = 30)", "ours_paper"),
                ("+ residual trajectory basis (`ours_basis_k30`)", "ours_basis_k30"),
                ("+ one cluster tried, the better kept: the default (`ours`)", "ours"),
                ("+ receiver has the mesh (`ours_no_connectivity`)", "ours_no_connectivity")]
    present = [(t, m) for t, m in ablation if m in methods]
    if len(present) > 1:
        w("\\section msc_results_ablation Ablation: each mechanism added in turn")
        w("")
        w("Rate in bpvf (every bit counted) needed for a KG error of 0.5 % / 0.2 %, interpolated on each")
        w("variant's curve; n/a where a curve does not reach it.")
        w("")
        w("| variant | " + " | ".join(seqs) + " |")
        w("|---|" + "---|" * len(seqs))
        for t, m in present:
            w("| %s | %s |" % (t, " | ".join("%s / %s" % (fmt(summary_value(summary, s, m, "rate_at_kg_0.5")),
                                                         fmt(summary_value(summary, s, m, "rate_at_kg_0.2")))
                                             for s in seqs)))
        w("")
    w("\\section msc_results_accounting What every rate includes")
    w("")
    w("Every rate is the size of what the method wrote (its decoder decodes those bytes; no entropy")
    w("estimate), in bits per vertex per frame over all V F vertex-frames. Every method pays for the")
    w("connectivity and for the user's vertex order; the methods that code positions only pay the")
    w("package's static mesh coder for them (header, connectivity, vertex order: exactly what our")
    w("codec pays), and no method but `meshopt_delta` keeps the order of the triangles")
    w("(orientation is kept by all). `bpvf_without_frame0` in the CSV means the same for every method:")
    w("the rate for a receiver that already holds the connectivity, the vertex order and frame 0 (the")
    w("convention of the papers that leave the first frame out), over \\f$V(F-1)\\f$; it leaves out")
    w("the connectivity and the method's own coding of frame 0, and for the PCA coders, which code all")
    w("frames jointly (the mean shape serves every frame), the connectivity only. Errors are computed")
    w("by the benchmark on the decoded positions: KG (Karni and Gotsman, percent), STED (Váša and Skala")
    w("2011, see \\ref PkgMeshSequenceCompressionCodec), the maximum vertex error.")
    w("")
    w("| method | connectivity | vertex order | triangle order | frame 0 | side information | what it is |")
    w("|---|---|---|---|---|---|---|")
    for m in methods:
        w("| `%s` | %s |" % (m, " | ".join(method_note(m, i) for i in range(6))))
    w("")
    draco_notes = [r.get("notes", "") for r in rd_rows if r["method"] == "draco_per_frame"]
    unmatched = [int(x) for n in draco_notes for x in re.findall(r"unmatched_vertex_frames=(\d+)", n)]
    maps = [int(x) for n in draco_notes for x in re.findall(r"vertex_maps=(\d+)", n)]
    if draco_notes:
        w("Draco reorders the vertices: the benchmark finds which decoded point each vertex became and")
        w("charges the map a user needs to get their order back (range coded, about \\f$\\log_2 V!\\f$")
        w("bits; %s to %s maps per sequence: one, and one more for every frame whose decoded point order"
          " differs from the previous frame's, which happens at Draco's lower precisions and is why its"
          " rate rises there as its precision falls); %s vertex-frames in all were matched only through"
          " a neighbouring quantization level (float rounding at Draco's higher precisions), none was"
          " left unmatched." % (
              min(maps) if maps else "n/a", max(maps) if maps else "n/a", sum(unmatched)))
        w("")

    # the curves
    w("\\section msc_results_rd Rate-distortion")
    w("")
    w("The paper's Fig. 3 plots the KG error against bpvf for Cow, Chicken and Dance against WSP and")
    w("FAMC, without numbers; neither is available to us. The peers are those of `rd_benchmark`")
    w("(benchmark/Mesh_sequence_compression/baselines/), each swept widely (the PCA coders over the")
    w("number of components and the precisions of basis and coefficients, keeping the lower convex")
    w("hull).%s" % (" Published figures with a KG error on the same sequences (not re-run, see below) are"
                    " drawn as crosses." if any(p.get("kg") for p in published) else
                    " No published KG figure on these sequences was found (see below), so none is drawn."))
    w("")
    for s in seqs:
        w("\\image html results_rd_%s.png \"%s: KG error against bpvf\"" % (s, s))
        w("\\image html results_sted_%s.png \"%s: STED against bpvf\"" % (s, s))
    w("")
    w("Rate (bpvf) each method needs for a KG error of 0.5 % and 0.2 %:")
    w("")
    w("| method | " + " | ".join(seqs) + " |")
    w("|---|" + "---|" * len(seqs))
    for m in methods:
        w("| `%s` | %s |" % (m, " | ".join("%s / %s" % (fmt(summary_value(summary, s, m, "rate_at_kg_0.5")),
                                                      fmt(summary_value(summary, s, m, "rate_at_kg_0.2"))) for s in seqs)))
    w("")
    w("BD-rate of each peer against ours (PCHIP of log-rate against \\f$-20\\log_{10}\\f$ KG, over the")
    w("KG range both curves cover; negative: the peer needs less rate than ours), that range, and the")
    w("KG errors where the curves cross:")
    w("")
    w("| sequence | peer | BD-rate | shared KG range (%) | curves cross at KG (%) |")
    w("|---|---|---|---|---|")
    for s in seqs:
        for m in peers_of(methods):
            r = bd_row(bd, s, "ours", m)
            if not r:
                continue
            w("| %s | `%s` | %s | %s | %s |" % (
                s, m, (fmt(num(r["bd_rate_percent"])) + " %") if r["bd_rate_percent"] else "n/a (no overlap)",
                ("[%s, %s]" % (fmt(num(r["kg_low"])), fmt(num(r["kg_high"])))) if r["kg_low"] else "none",
                ", ".join(fmt(num(x)) for x in r["crossings_kg"].split(";")) if r["crossings_kg"] else "none"))
    w("")

    # published figures
    max_error_csv = os.path.join(args.results, "max_error.csv")
    if os.path.exists(max_error_csv):
        for line in max_error_section(read_csv(max_error_csv), "this run"):
            w(line)
    w("\\section msc_results_published Published figures (published, not re-run)")
    w("")
    if published:
        w("Figures that papers give for the same sequences, with their own implementations, data versions")
        w("and rate accounting (see the notes), from scripts/evaluation/published_figures.csv; what was")
        w("searched and not found is listed in scripts/evaluation/published_figures.md. Only figures read")
        w("in a stored text are recorded: the searchable copies of the other papers of the field (Karni and")
        w("Gotsman, Coddyac, Cobra, Váša et al. 2014, FAMC, Dynapack, ...) gave their abstracts and")
        w("introductions but no results table, so the table holds the paper this package implements only;")
        w("its figures are RMSE ranges, not KG errors, and are compared in the Fig. 4 section below.")
        w("")
        w("| sequence | method | source | bpvf | KG (%) | other error | frames × vertices | rate includes | notes |")
        w("|---|---|---|---|---|---|---|---|---|")
        for p in published:
            w("| %s | %s | %s | %s | %s | %s | %s × %s | %s | %s |" % (
                p["sequence"], p["method"], p["citation"], p["bpvf"], p["kg"] or "-", p.get("other_error", "") or "-",
                p.get("frames", "") or "?", p.get("vertices", "") or "?", p.get("rate_includes", "") or "not stated",
                p.get("notes", "")))
    else:
        w("None collected.")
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
          " diagonal the curve peaks at %s (1e-5)." % (
              s.capitalize(), fmt(lo * 1e5), fmt(hi * 1e5),
              "overlapping" if lo * 1e5 <= phi and hi * 1e5 >= plo else ("above" if lo * 1e5 > phi else "below"),
              plo, phi, fmt(rel_hi)))
    w("")
    w("Checked by arithmetic (measured once, not by this run: scripts/evaluation/table1_fig4_arithmetic.md")
    w("and the script that computes it): no unit of the error matches both sequences (in mesh units our RMSE is 16.5 times")
    w("the paper's on Cow and 5.8 to 8.7 times on Dance; divided by the diagonal, 7.1 and 2.5 to 3.8")
    w("times). Our codec reaches the paper's ranges at about three times the paper's rates on both")
    w("sequences (Cow at 20.9 bpvf: [8.31, 8.54]; Dance at 14.9 bpvf: [7.19, 7.33], 1e-5 mesh units).")
    w("This fits a reading of the paper's rate as bits per coordinate (its equations 7 to 9 compute")
    w("the residual rate as the mean entropy of one coordinate), 7 × 3 = 21 and 5 × 3 = 15; the paper")
    w("does not say so, and a codec three times more efficient than ours would give the same numbers,")
    w("so the gap is explained only under that assumption. Frame 0 and all side information together")
    w("are 1.1 bpvf (Cow) and 0.5 bpvf (Dance) of our rate: their accounting cannot explain it.")
    w("")

    # Table 1
    w("\\section msc_results_table1 Segmentation error (the paper's Table 1)")
    w("")
    w("\\f$E(\\Pi_0)\\f$ is the motion-compensation error of the unrefined segmentation and \\f$E(\\Pi)\\f$ the")
    w("one after refinement (\\f$K = 30\\f$, `benchmark_segmentation`); ours: boundaries moved by the concavity")
    w("step + motion-aware sweeps; the stage-by-stage table is in the segmentation chapter.")
    w("")
    w("| sequence | V | F | E(Π₀) ours | moved + sweeps ours | E(Π) ours | E(Π₀) paper | iterations paper | E(Π) paper | reduction ours | reduction paper |")
    w("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in seg:
        p = PAPER_TABLE1.get(r["sequence"])
        red = 100 * (1 - r["E"] / r["E0"]) if r["E0"] > 0 else float("nan")
        w("| %s | %d | %d | %s | %d + %d | %s | %s | %s | %s | %s %% | %s |" % (
            r["sequence"], r["V"], r["F"], fmt(r["E0"]), r["boundaries_moved"], r["motion_iterations"], fmt(r["E"]),
            p[0] if p else "-", p[1] if p else "-", p[2] if p else "-", fmt(red, 2),
            ("%.0f %%" % (100 * (1 - p[2] / p[0]))) if p else "-"))
    w("")
    ratios = [PAPER_TABLE1[r["sequence"]][2] / r["E"] for r in seg if r["sequence"] in PAPER_TABLE1 and r["E"] > 0]
    w("Our values are about %s times smaller than the paper's (E(Π), Cow and Dance), with the error of"
      % (" and ".join("%.0f" % x for x in ratios) if ratios else "n/a"))
    w("\\ref PkgMeshSequenceCompressionSegmentation defined as in the paper's formula (squared residual of")
    w("the per-cluster affine fit over \\f$V T D^2\\f$, \\f$D\\f$ the diagonal of frame 0; an independent")
    w("Python computation from our partitions gives the same values). The gap is unexplained: every")
    w("normalisation that depends only on the sequence (\\f$D\\f$ instead of \\f$D^2\\f$: 2.3 on both")
    w("sequences, whose diagonals are 2.317 and 2.300; no \\f$1/V\\f$: 2904 and 7061; no \\f$1/T\\f$: about")
    w("200; no \\f$1/3\\f$: 3; a sum over the 30 clusters: 30) gives nearly the same factor on Cow and")
    w("Dance or the wrong order of magnitude, while the observed factors differ fourfold (48 and 192;")
    w("39 and 126 before refinement). Root forms of the error come within a factor of two on all four")
    w("values but match neither sequence within 25 %. The paper's values lie between one affine map for")
    w("the whole mesh (E = 0.0064 on Cow, 0.0036 on Dance) and thirty affine clusters (a crude spatial")
    w("k-means already gives 52 and 99 times less than the paper's E(Π)). The candidates and their")
    w("factors are in scripts/evaluation/table1_fig4_arithmetic.md. The comparable figure is the")
    w("relative reduction by the refinement, in the last two columns. The paper's iteration counts")
    w("(16 to 25) are of its boundary refinement, which we do not know in detail; ours converge in the")
    w("counts shown.")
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
        if exponents:
            w("Growth exponents (`benchmark_scaling --exponents scaling.csv`: the least-squares slope of the")
            w("logarithm of each figure against that of V, over the sample rows from 10,000 vertices at one")
            w("frame count, or of F, over Dance's first F frames; 1 is linear):")
            w("")
            w("| figure | against | from | to | points | exponent |")
            w("|---|---|---|---|---|---|")
            for e in exponents:
                w("| %s | %s | %s | %s | %s | %s |" % (EXPONENT_NAMES.get(e["figure"], e["figure"]), e["over"],
                                                    e["from"], e["to"], e["points"], e["exponent"]))
            w("")
        w("The meshoptimizer full-decode figures vary by an order of magnitude between similar cases (we")
        w("did not investigate why; allocation of the output on a shared machine is a likely cause); its")
        w("vertex-decoder figures are the stable comparison.")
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
    published = read_published(os.path.join(os.path.dirname(os.path.abspath(__file__)), "published_figures.csv"))
    write_rd_data(args.results, rd_rows, methods, published)
    bd = read_bd(args.results)
    seg = read_segmentation(args.results)
    rmse = read_rmse(args.results)
    v_rows, f_rows = read_scaling(args.results)
    with open(args.page, "w") as out:
        out.write(page(args, rd_rows, methods, bd, seg, rmse, v_rows, f_rows, published,
                       read_scaling_exponents(args.results)))
    print("wrote", args.page)


if __name__ == "__main__":
    main()
