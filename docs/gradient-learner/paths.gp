# End-effector paths of the learned mean policies (3 noisy runs each, seed 1), from
# tltl_arm2d_grad --paths; goals green, obstacles red (radii as in task1/task2.tltl).
#   gnuplot -e "data='build/gradient-learner'" docs/gradient-learner/paths.gp
if (!exists("data")) data = 'build/gradient-learner'
if (!exists("out")) out = 'docs/gradient-learner/paths'
set size ratio -1
set xrange [-1.0:1.4]
set yrange [-0.6:1.4]
set grid
set key top left
do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 1200,1000 font ',10' } else { set terminal svg size 1200,1000 font 'sans,10' }
  set output out.'.'.fmt
  set multiplot layout 2,2
  do for [task=1:2] {
    unset object
    if (task == 1) {
      set object 1 circle at 0.6,0.6 size 0.2 fs transparent solid 0.3 fc rgb 'forest-green'
      set object 2 circle at 0.3,0.95 size 0.2 fs transparent solid 0.3 fc rgb 'red'
      set object 3 circle at 0.95,0.2 size 0.2 fs transparent solid 0.3 fc rgb 'red'
    } else {
      set object 1 circle at 0.9,0.3 size 0.2 fs transparent solid 0.3 fc rgb 'forest-green'
      set object 2 circle at 0.3,0.9 size 0.2 fs transparent solid 0.3 fc rgb 'forest-green'
      set object 3 circle at -0.5,0.7 size 0.2 fs transparent solid 0.3 fc rgb 'forest-green'
      set object 4 circle at 0.75,0.75 size 0.15 fs transparent solid 0.3 fc rgb 'red'
      set object 5 circle at -0.1,1.05 size 0.15 fs transparent solid 0.3 fc rgb 'red'
      set object 6 circle at 0.9,-0.35 size 0.15 fs transparent solid 0.3 fc rgb 'red'
    }
    do for [m in "bptt reps"] {
      set title sprintf('task %d, %s', task, m eq 'bptt' ? 'BPTT + Adam (noise-free gradient)' : 'episodic REPS')
      plot for [r=0:2] data.sprintf('/paths_%s_task%d.txt', m, task) index r u 2:3 w l lw 1.5 t sprintf('run %d', r)
    }
  }
  unset multiplot
}
