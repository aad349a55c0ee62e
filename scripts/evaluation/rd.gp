# SPDX-License-Identifier: GPL-3.0-or-later
# KG error against bpvf for Cow, Chicken and Dance, every method (the paper's Fig. 3).
# Run by scripts/run_evaluation.sh in the results folder with -e "figdir='...'".
set terminal pngcairo size 900,600 font "DejaVu Sans,11" noenhanced
methods = system("cat rd_methods.txt")
set logscale y
set grid
set xlabel "rate (bpvf, all bits)"
set ylabel "KG error (%)"
set key top right
set xrange [0:20]
do for [s in "cow chicken_crossing dance"] {
  set output sprintf("%s/results_rd_%s.png", figdir, s)
  set title sprintf("%s: rate-distortion", s)
  plot for [i=1:words(methods)] sprintf("rd_%s.dat", s) index (i-1) using 1:2 with linespoints lw 2 pt (i+4) title word(methods, i)
}
