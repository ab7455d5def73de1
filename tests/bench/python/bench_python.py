#!/usr/bin/env python3
"""Benchmark of the Python module (issue 14, docs/python.md): the call overhead of
spec.phi1(states) on one task-1 trajectory of N = 200 steps over the C++ kernel, and the batch
of 1000 trajectories against the C++ batch kernel. The C++ side is kernel_timer.cc, built with
the compiler and flags tltl.compile uses. Run from the repository root:
    PYTHONPATH=build/default/python /usr/bin/python3 tests/bench/python/bench_python.py
"""

import argparse
import os
import pathlib
import subprocess
import sys
import tempfile
import timeit

import numpy as np

import tltl
from tltl import _compile, _spec

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[2]


def python_ns(call, calls, repeats):
    """(median, minimum) nanoseconds per call over `repeats` timings of `calls` calls."""
    times = sorted(timeit.Timer(call).repeat(repeat=repeats, number=calls))
    return times[len(times) // 2] / calls * 1e9, times[0] / calls * 1e9


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--spec", default=str(ROOT / "examples/arm2d/task1.tltl"))
    parser.add_argument("--formula", default="phi1")
    parser.add_argument("-n", type=int, default=200, help="steps per trajectory (200)")
    parser.add_argument("--count", type=int, default=1000, help="trajectories in the batch")
    parser.add_argument("--repeats", type=int, default=7, help="timings per round")
    parser.add_argument("--rounds", type=int, default=5, help="alternating C++/Python rounds")
    args = parser.parse_args()

    spec = tltl.compile(args.spec)
    f = spec[args.formula]
    rng = np.random.default_rng(1)
    lo = np.concatenate([np.full(fl.size, fl.lo if fl.lo is not None else -1.0)
                         for fl in spec.fields])
    hi = np.concatenate([np.full(fl.size, fl.hi if fl.hi is not None else 1.0)
                         for fl in spec.fields])
    states = rng.uniform(lo, hi, size=(args.count, args.n, spec.state_dim))
    one = np.ascontiguousarray(states[0])

    with tempfile.TemporaryDirectory() as tmp:
        checked = _spec.check(args.spec)
        header = os.path.join(tmp, f"{checked.name}.hpp")
        with open(header, "wb") as out:
            out.write(checked.header())
        cxx, flags = _compile.compiler_command()
        flags = [x for x in flags if x not in ("-shared", "-fPIC")]
        program = os.path.join(tmp, "kernel_timer")
        subprocess.run(cxx + flags + ["-include", header, f"-DTLTL_NS={checked.name}",
                                      f"-DTLTL_F={args.formula}", "-o", program,
                                      str(HERE / "kernel_timer.cc")], check=True)
        data = os.path.join(tmp, "states.bin")
        states.tofile(data)

        def timer(*extra):
            out = subprocess.run([program, str(args.n), str(args.count), data,
                                  str(args.repeats), *extra],
                                 check=True, capture_output=True, text=True).stdout.split()
            return [float(x) for x in out]  # single median, min; batch median, min

        # Rounds that alternate C++ and Python (a busy machine's load shifts slowly): the
        # figures are the median over rounds of each round's median, and the overall minimum.
        runs = {"own": [], "lib": [], "py": []}
        for _ in range(args.rounds):
            runs["own"].append(timer())
            runs["lib"].append(timer(spec.library))
            single = python_ns(lambda: f(one), 20000, args.repeats)
            batch = python_ns(lambda: f(states), 20, args.repeats)
            runs["py"].append([single[0], single[1], batch[0], batch[1]])

    def summary(rows):
        rows = np.array(rows)
        return [np.median(rows[:, 0]), rows[:, 1].min(), np.median(rows[:, 2]), rows[:, 3].min()]

    own, lib, py = summary(runs["own"]), summary(runs["lib"]), summary(runs["py"])
    py_single, py_batch = (py[0], py[1]), (py[2], py[3])
    print(f"spec {spec.name}.{args.formula}, N = {args.n}, batch of {args.count}, "
          f"compiler: {' '.join(cxx + flags)}")
    for name, cpp in (("C++ (own build)", own), ("C++ (module's library)", lib)):
        for k, stat in enumerate(("median", "min")):  # median of round medians; minimum
            overhead = py_single[k] - cpp[k]
            ratio = py_batch[k] / cpp[2 + k]
            print(f"{stat:6s} vs {name}: single C++ {cpp[k] / 1e3:.3f} us, Python "
                  f"{py_single[k] / 1e3:.3f} us, overhead {overhead / 1e3:+.3f} us "
                  f"(goal <= 2 us: {'ok' if overhead <= 2000 else 'MISSED'}); batch C++ "
                  f"{cpp[2 + k] / 1e6:.3f} ms, Python {py_batch[k] / 1e6:.3f} ms, ratio "
                  f"{ratio:.3f} (goal <= 1.2: {'ok' if ratio <= 1.2 else 'MISSED'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
