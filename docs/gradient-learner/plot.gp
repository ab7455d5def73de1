# Learning curves of docs/gradient-learner.md: the exact TLTL robustness of the mean policy
# (10 noisy runs, mean over 5 seeds) against environment steps and wall time, from the .dat
# files of aggregate.sh.   gnuplot docs/gradient-learner/plot.gp   (writes out.png, out.svg;
# override with -e "data='DIR'; out='PREFIX'")
if (!exists("data")) data = 'docs/gradient-learner'
if (!exists("out")) out = 'docs/gradient-learner/curves'
set key bottom right
set grid
set logscale x
set ylabel 'robustness of the mean policy'
do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 1200,900 font ',10' } else { set terminal svg size 1200,900 font 'sans,10' }
  set output out.'.'.fmt
  set multiplot layout 2,2
  do for [task=1:2] {
    # REPS's first evaluations (task 1: -0.07 at 12k steps; task 2: -0.31 at 30k) are cut off.
    if (task == 1) { set yrange [-0.08:0.02] } else { set yrange [-0.08:0.01] }
    set title sprintf('task %d: robustness vs environment steps', task)
    set xlabel 'environment steps'
    plot data.sprintf('/reps_task%d.dat', task) u 2:4 w l lw 2 t 'episodic REPS (30 samples)', \
         data.sprintf('/bptt0_task%d.dat', task) u 2:4 w l lw 2 t 'BPTT + Adam, noise-free model', \
         data.sprintf('/bptt1_task%d.dat', task) u 2:4 w l lw 2 t 'BPTT + Adam, 1 noisy rollout'
    set title sprintf('task %d: robustness vs wall time (1 thread)', task)
    set xlabel 'seconds'
    plot data.sprintf('/reps_task%d.dat', task) u 3:4 w l lw 2 t 'episodic REPS (30 samples)', \
         data.sprintf('/bptt0_task%d.dat', task) u 3:4 w l lw 2 t 'BPTT + Adam, noise-free model', \
         data.sprintf('/bptt1_task%d.dat', task) u 3:4 w l lw 2 t 'BPTT + Adam, 1 noisy rollout'
  }
  unset multiplot
}
