#!/bin/sh
# Runs the comparison of docs/gradient-learner.md: BPTT + Adam (noise-free model and one
# noisy rollout per iteration) against episodic REPS on tasks 1 and 2, seeds 1..5, one thread
# each, and writes one CSV per run into OUT (default build/gradient-learner); TASKS
# (default "1 2") picks the tasks.
#   docs/gradient-learner/compare.sh [BUILD_DIR] [OUT]
set -eu
build=${1:-build/default}
out=${2:-build/gradient-learner}
grad=$build/examples/arm2d/tltl_arm2d_grad
mkdir -p "$out"
for task in ${TASKS:-1 2}; do
  if [ "$task" = 1 ]; then bptt_it=300; reps_it=200; else bptt_it=1000; reps_it=200; fi
  for seed in 1 2 3 4 5; do
    "$grad" --task $task --method reps --iterations $reps_it --seed $seed --threads 1 \
      --eval-every 2 --csv "$out/reps_task${task}_seed$seed.csv" 2>/dev/null
    "$grad" --task $task --method bptt --rollouts 0 --iterations $bptt_it --seed $seed \
      --threads 1 --eval-every 5 --csv "$out/bptt0_task${task}_seed$seed.csv" 2>/dev/null
    "$grad" --task $task --method bptt --rollouts 1 --iterations $bptt_it --seed $seed \
      --threads 1 --eval-every 5 --csv "$out/bptt1_task${task}_seed$seed.csv" 2>/dev/null
  done
done
