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
    """Median nanoseconds per call over `repeats` timings of `calls` calls."""
    times = timeit.Timer(call).repeat(repeat=repeats, number=calls)
    return sorted(times)[len(times) // 2] / calls * 1e9


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--spec", default=str(ROOT / "examples/arm2d/task1.tltl"))
    parser.add_argument("--formula", default="phi1")
    parser.add_argument("-n", type=int, default=200, help="steps per trajectory (200)")
    parser.add_argument("--count", type=int, default=1000, help="trajectories in the batch")
    parser.add_argument("--repeats", type=int, default=15, help="timings per figure (median)")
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
        out = subprocess.run([program, str(args.n), str(args.count), data, str(args.repeats)],
                             check=True, capture_output=True, text=True).stdout.split()
        cpp_single, cpp_batch = float(out[0]), float(out[1])

    py_single = python_ns(lambda: f(one), 20000, args.repeats)
    py_batch = python_ns(lambda: f(states), 20, args.repeats)
    overhead = py_single - cpp_single
    ratio = py_batch / cpp_batch
    print(f"spec {spec.name}.{args.formula}, N = {args.n}, compiler: {' '.join(cxx + flags)}")
    print(f"single: C++ {cpp_single / 1e3:.3f} us, Python {py_single / 1e3:.3f} us, "
          f"overhead {overhead / 1e3:.3f} us (goal <= 2 us): "
          f"{'ok' if overhead <= 2000 else 'MISSED'}")
    print(f"batch of {args.count}: C++ {cpp_batch / 1e6:.3f} ms, Python {py_batch / 1e6:.3f} ms, "
          f"ratio {ratio:.3f} (goal <= 1.2): {'ok' if ratio <= 1.2 else 'MISSED'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
