#!/bin/sh
# Averages the evaluated rows of the runs in DATA (compare.sh's CSVs) over the seeds, per
# method, task and iteration: writes DEST/METHOD_taskT.dat with the columns
#   iteration env_steps mean_seconds mean_eval_robustness min max mean_satisfied
# and prints the final row of each, the first row where the mean evaluated robustness is
# positive, and the first where every evaluation run of every seed satisfies the task.   docs/gradient-learner/aggregate.sh [DATA] [DEST]
set -eu
data=${1:-build/gradient-learner}
dest=${2:-docs/gradient-learner}
for method in reps bptt0 bptt1; do
  for task in 1 2; do
    files=$(ls "$data"/${method}_task${task}_seed*.csv 2>/dev/null || true)
    [ -n "$files" ] || continue
    awk -F, 'FNR > 1 && $9 != "" {
        k = $3; it[k] = $3; steps[k] = $4; sec[k] += $5; rho[k] += $9; sat[k] += $10; n[k]++
        if (!(k in lo) || $9 < lo[k]) lo[k] = $9
        if (!(k in hi) || $9 > hi[k]) hi[k] = $9
      }
      END { for (k in it) printf "%d %d %.6g %.6g %.6g %.6g %.3g\n", it[k], steps[k],
              sec[k] / n[k], rho[k] / n[k], lo[k], hi[k], sat[k] / n[k] }' $files |
      sort -n > "$dest/${method}_task${task}.dat"
    printf '%s task %s: final  ' "$method" "$task"
    tail -1 "$dest/${method}_task${task}.dat"
    printf '%s task %s: first > 0  ' "$method" "$task"
    awk '$4 > 0 { print; found = 1; exit } END { if (!found) print "never" }' \
      "$dest/${method}_task${task}.dat"
    printf '%s task %s: first all satisfied  ' "$method" "$task"
    awk '$7 == 1 { print; found = 1; exit } END { if (!found) print "never" }' \
      "$dest/${method}_task${task}.dat"
  done
done
