# SPDX-License-Identifier: GPL-3.0-or-later
# KG error and STED against bpvf for every shared sequence and every method; the published
# figures with a KG error (not re-run) as crosses. Run by scripts/run_evaluation.sh in the
# results folder with -e "figdir='...'".
set terminal pngcairo size 1000,650 font "DejaVu Sans,11" noenhanced
methods = system("cat rd_methods.txt")
sequences = "cow chicken_crossing dance horse_gallop samba"
# one colour per method (gnuplot's default cycle repeats after eight); ours in black, thick
colors = "#000000 #999999 #1f77b4 #17becf #2ca02c #d62728 #ff7f0e #9467bd #8c564b #e377c2 #bcbd22 #7f7f7f #aec7e8 #ffbb78 #98df8a #ff9896 #c5b0d5"
set logscale y
set grid
set xlabel "rate (bpvf, all bits)"
set key outside right top
set xrange [0:20]
do for [s in sequences] {
  pub = sprintf("pub_%s.dat", s)
  npub = int(system(sprintf("grep -vc nan %s || true", pub)))
  set output sprintf("%s/results_rd_%s.png", figdir, s)
  set title sprintf("%s: rate-distortion (KG)", s)
  set ylabel "KG error (%)"
  if(npub > 0) {
    plot for [i=1:words(methods)] sprintf("rd_%s.dat", s) index (i-1) using 1:2 with linespoints \
           lw (i == 1 ? 3 : 1.5) pt (i+4) lc rgb word(colors, i) title word(methods, i), \
         pub using 1:2 with points pt 2 ps 2 lc rgb "black" title "published, not re-run"
  } else {
    plot for [i=1:words(methods)] sprintf("rd_%s.dat", s) index (i-1) using 1:2 with linespoints \
           lw (i == 1 ? 3 : 1.5) pt (i+4) lc rgb word(colors, i) title word(methods, i)
  }
  set output sprintf("%s/results_sted_%s.png", figdir, s)
  set title sprintf("%s: rate-distortion (STED)", s)
  set ylabel "STED"
  plot for [i=1:words(methods)] sprintf("rd_%s.dat", s) index (i-1) using 1:3 with linespoints \
         lw (i == 1 ? 3 : 1.5) pt (i+4) lc rgb word(colors, i) title word(methods, i)
}
