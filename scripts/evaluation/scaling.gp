# SPDX-License-Identifier: GPL-3.0-or-later
# Encode time per stage, decode throughput (ours and meshoptimizer), memory peak, against V and F.
# scaling_V.dat columns: V F encode segmentation reference_frame key_vector transforms weights
# prediction rate_control writing decode_mvf meshopt_vertex_mvf meshopt_full_mvf peak_mib case
set terminal pngcairo size 1000,600 font "DejaVu Sans,11" noenhanced
set grid
set key outside right
set format xy "%g"
sample(c) = strstrt(strcol(16), "sample") > 0 ? column(c) : NaN
shared(c) = strstrt(strcol(16), "sample") > 0 ? NaN : column(c)
pos(x) = x > 0 ? x : NaN

set output sprintf("%s/results_encode_stages.png", figdir)
set title "Encode time per stage (sample creature, 120 frames; points: shared sequences, total)"
set logscale xy
set xlabel "vertices V"
set ylabel "seconds"
plot "scaling_V.dat" using (sample(1)):(sample(3)) with linespoints lw 3 pt 7 title "total", \
     for [c=4:11] "scaling_V.dat" using (sample(1)):(pos(sample(c))) with linespoints lw 2 title word("segmentation reference_frame key_vector transforms weights prediction rate_control writing", c-3), \
     "scaling_V.dat" using (shared(1)):(shared(3)) with points pt 9 ps 1.5 lc rgb "black" title "total, shared sequences (own F)"

set output sprintf("%s/results_decode_throughput.png", figdir)
set title "Decode throughput, same frames, same run"
set ylabel "million vertex-frames per second"
plot "scaling_V.dat" using 1:12 with linespoints lw 2 pt 7 title "ours, frame by frame into one buffer", \
     "" using 1:13 with linespoints lw 2 pt 5 title "meshoptimizer vertex decoder", \
     "" using 1:14 with linespoints lw 2 pt 9 title "meshoptimizer full decode"

set output sprintf("%s/results_frames.png", figdir)
set title "Dance (V = 7061): first F frames, 6 bpvf"
set logscale x
set xlabel "frames F"
set ylabel "encode seconds"
set y2label "decode Mvf/s"
set y2tics
set y2range [0:*]
set yrange [0.1:*]
set ytics nomirror
plot "scaling_F.dat" using 2:3 with linespoints lw 2 pt 7 axes x1y1 title "encode, total", \
     "" using 2:4 with linespoints lw 2 pt 5 axes x1y1 title "encode, segmentation", \
     "" using 2:12 with linespoints lw 2 pt 9 axes x1y2 title "decode throughput, Mvf/s (right)"
unset y2tics
set autoscale y
set y2range [0:*]
set yrange [0.1:*]
unset y2label
set ytics mirror

set output sprintf("%s/results_memory.png", figdir)
set title "Memory peak (VmHWM, one process per point)"
set logscale xy
set xlabel "V x F (vertex-frames)"
set ylabel "MiB"
plot "scaling_V.dat" using ($1*$2):15:16 with labels point pt 7 ps 1.2 offset 0,1 font ",9" title "V sweep", \
     "scaling_F.dat" using ($1*$2):15 with linespoints lw 2 pt 5 title "Dance, F sweep"
