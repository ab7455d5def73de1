# Plots the learning curve of a tltl_arm2d_train CSV log (the runtime's CSV format):
#   gnuplot -e "csv='build/task1.csv'; out='build/task1.png'" examples/arm2d/plot_train.gp
# The output format follows the file name: .png (pngcairo) or .svg.
if (!exists("csv")) csv = 'arm2d_task1.csv'
if (!exists("out")) out = 'arm2d_task1.png'
if (out[strlen(out)-3:] eq '.svg') {
  set terminal svg size 900,500 font 'sans,11' dynamic
} else {
  set terminal pngcairo size 900,500 font 'sans,11'
}
set output out
set datafile separator ','
set key bottom right
set grid
set xlabel 'iteration'
set ylabel 'TLTL robustness (= return)'
set y2label 'satisfied fraction of the samples'
set y2range [0:1.05]  # a little headroom, so that 100% stays visible
set ytics nomirror
set y2tics
set title sprintf('Learning curve: %s', csv) noenhanced
plot csv using 1:4:5 skip 1 with filledcurves fc rgb '#d62728' fs transparent solid 0.15 \
       noborder title 'min..max of the samples', \
     '' using 1:6 skip 1 with lines lw 2 lc rgb '#d62728' title 'mean robustness', \
     '' using 1:7 skip 1 axes x1y2 with lines lw 1 lc rgb '#1f77b4' title 'satisfied fraction'
