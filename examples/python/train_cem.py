#!/usr/bin/env python3
"""Trains the 2-D arm on task 1 (examples/arm2d/task1.tltl) from Python: the cross-entropy
method over open-loop joint-velocity profiles (8 radial basis functions per joint), scored by
the compiled spec's batch kernel on every rollout of a generation. One progress line per
iteration; at the end the learned profile runs through tltl.RobustnessReward (per-step prefix
differences, which sum to the terminal robustness) and its trajectory is written as CSV for
plot_trajectory.py. A complete run takes a few seconds (plus one compile of the spec)."""

import argparse
import pathlib
import sys
import time

import numpy as np

import tltl
from arm2d import Arm2dEnv, rollouts

HERE = pathlib.Path(__file__).resolve().parent


def basis(horizon, k):
    """(horizon, k) normalized Gaussian bumps over the episode."""
    t = np.linspace(0, 1, horizon)[:, None]
    centers = np.linspace(0, 1, k)[None, :]
    b = np.exp(-0.5 * ((t - centers) / (1.0 / k)) ** 2)
    return b / b.sum(1, keepdims=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--spec", default=str(HERE.parent / "arm2d/task1.tltl"))
    parser.add_argument("--formula", default="phi1")
    parser.add_argument("--iterations", type=int, default=40)
    parser.add_argument("--population", type=int, default=200)
    parser.add_argument("--elite", type=float, default=0.1, help="fraction kept per iteration")
    parser.add_argument("--horizon", type=int, default=200)
    parser.add_argument("--basis", type=int, default=8, help="basis functions per joint")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", default="build/python_task1_trajectory.csv",
                        help="CSV of the learned trajectory (one state row per step)")
    args = parser.parse_args()

    start = time.time()
    spec = tltl.compile(args.spec)
    formula = spec[args.formula]
    print(f"compiled {spec.layout} ({'cache hit' if spec.cache_hit else 'built'}) "
          f"in {time.time() - start:.2f} s")
    rng = np.random.default_rng(args.seed)
    phi = basis(args.horizon, args.basis)
    dim = 3 * args.basis
    mean, std = np.zeros(dim), np.full(dim, 0.5)
    n_elite = max(2, int(args.elite * args.population))
    for it in range(args.iterations):
        theta = mean + std * rng.standard_normal((args.population, dim))
        commands = np.einsum("tk,pkj->ptj", phi, theta.reshape(-1, args.basis, 3))
        scores = formula(rollouts(commands, rng=rng))  # the batch kernel: (population,)
        scores = np.where(np.isnan(scores), -np.inf, scores)
        elite = theta[np.argsort(scores)[-n_elite:]]
        mean, std = elite.mean(0), elite.std(0) + 0.02
        print(f"iteration {it + 1:3d}: mean robustness {np.mean(scores):+.4f}, "
              f"best {np.max(scores):+.4f}, satisfied {np.mean(scores > 0):.0%}", flush=True)

    # The learned profile through the reward wrapper: per-step rewards sum to the robustness.
    env = tltl.RobustnessReward(Arm2dEnv(args.horizon), spec, formula, mode="prefix_difference")
    commands = phi @ mean.reshape(args.basis, 3)
    env.reset(seed=args.seed)
    total = 0.0
    for t in range(args.horizon):
        _, reward, terminated, truncated, _ = env.step(commands[t])
        total += reward
    rho = formula(env.states)
    print(f"learned policy: robustness {rho:+.4f} (sum of prefix-difference rewards "
          f"{total:+.4f}), {'satisfies' if rho > 0 else 'violates'} {args.formula}")
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    names = [f"{f.name}[{i}]" if f.is_vector else f.name for f in spec.fields for i in range(f.size)]
    np.savetxt(out, env.states, delimiter=",", header=",".join(names), comments="", fmt="%.17g")
    print(f"trajectory: {out} ({time.time() - start:.1f} s in all)")
    return 0 if rho > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
