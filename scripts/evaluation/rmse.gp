# SPDX-License-Identifier: GPL-3.0-or-later
# Per-frame RMSE, Cow at 7 bpvf and Dance at 5 bpvf, K = 30 (the paper's Fig. 4).
set terminal pngcairo size 1000,450 font "DejaVu Sans,11" noenhanced
set output sprintf("%s/results_rmse.png", figdir)
set multiplot layout 1,2
set grid
set xlabel "frame"
set ylabel "RMSE (1e-5 mesh units)"
set key bottom right box opaque
set yrange [0:*]
set xrange [0:*]
set title "Cow, 7 bpvf"
plot "rmse_cow.dat" using 1:2 with lines lw 2 title "ours", 6.8 with lines dt 2 lc rgb "gray40" title "paper's range (unit not stated)", 9.4 with lines dt 2 lc rgb "gray40" notitle
set title "Dance, 5 bpvf"
plot "rmse_dance.dat" using 1:2 with lines lw 2 title "ours", 5.7 with lines dt 2 lc rgb "gray40" title "paper's range (unit not stated)", 11.1 with lines dt 2 lc rgb "gray40" notitle
unset multiplot
