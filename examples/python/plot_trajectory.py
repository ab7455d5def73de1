#!/usr/bin/env python3
"""Plots a trajectory's end-effector path (a CSV of state rows, as train_cem.py writes it)
against the regions of a spec, taken from spec.constants: each 2-vector constant is drawn as
a point, and as a circle when a radius constant goes with it (`NAME_r`, or `rK` for `oK`, or
--region NAME:RADIUS). Drives gnuplot (Debian: gnuplot-nox) through a subprocess; writes a
PNG (pngcairo) or an SVG, by the output's extension."""

import argparse
import pathlib
import re
import shutil
import subprocess
import sys

import numpy as np

import tltl

HERE = pathlib.Path(__file__).resolve().parent


def regions(spec, explicit):
    """[(name, center, radius or None)] for the spec's 2-vector constants."""
    pairs = dict(r.split(":", 1) for r in explicit)
    out = []
    for name, value in spec.constants.items():
        if np.ndim(value) != 1 or len(value) != 2:
            continue
        radius = pairs.get(name)
        if radius is None:
            m = re.fullmatch(r"[A-Za-z_]+?(\d+)", name)
            for candidate in [f"{name}_r"] + ([f"r{m.group(1)}"] if m else []):
                if np.ndim(spec.constants.get(candidate, [])) == 0:
                    radius = candidate
                    break
        if radius is not None and radius not in spec.constants:
            raise SystemExit(f"--region {name}:{radius}: the spec has no constant {radius}")
        out.append((name, value, spec.constants[radius] if radius else None))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--spec", default=str(HERE.parent / "arm2d/task1.tltl"))
    parser.add_argument("--trajectory", default="build/python_task1_trajectory.csv")
    parser.add_argument("--field", default="ee", help="the 2-D state field to draw (ee)")
    parser.add_argument("--region", action="append", default=[], metavar="NAME:RADIUS",
                        help="draw constant NAME as a circle of radius constant RADIUS")
    parser.add_argument("--out", default="build/python_task1_trajectory.png")
    args = parser.parse_args()

    gnuplot = shutil.which("gnuplot")
    if gnuplot is None:
        sys.exit("plot_trajectory.py: gnuplot not found; install it (apt-get install gnuplot-nox)")
    spec = tltl.interpret(args.spec)  # only the layout and constants are needed
    columns = spec.slice(args.field)
    if columns.stop - columns.start != 2:
        sys.exit(f"plot_trajectory.py: field {args.field} of {spec.layout} is not 2-D")
    states = np.loadtxt(args.trajectory, delimiter=",", skiprows=1, ndmin=2)
    if states.shape[1] != spec.state_dim:
        sys.exit(f"plot_trajectory.py: {args.trajectory} has {states.shape[1]} columns, "
                 f"{spec.layout} needs {spec.state_dim}")
    path = states[:, columns]

    svg = args.out.endswith(".svg")
    script = [f"set terminal {'svg' if svg else 'pngcairo'} size 700,650 font 'sans,11'",
              f"set output '{args.out}'", "set size ratio -1", "set grid",
              f"set title \"{spec.name}: {args.field} path, robustness "
              f"{spec[spec.formulas[0]](states):+.4f} ({spec.formulas[0]})\"",
              f"set xlabel '{args.field}[0]'", f"set ylabel '{args.field}[1]'"]
    plots = []
    for k, (name, center, radius) in enumerate(regions(spec, args.region)):
        if radius is not None:
            color = "#2e8b57" if "goal" in name else "#cc3333"
            script.append(f"set object {k + 1} circle at {center[0]},{center[1]} size {radius} "
                          f"fs transparent solid 0.3 border lc rgb '{color}'")
        script.append(f"set label {k + 1} '{name}' at {center[0]},{center[1]} center")
    plots.append("'-' using 1:2 with lines lw 2 title 'path'")
    plots.append("'-' using 1:2 with points pt 7 ps 1.5 title 'start'")
    data = "\n".join(f"{x!r} {y!r}" for x, y in path) + "\ne\n"
    data += f"{path[0, 0]!r} {path[0, 1]!r}\ne\n"
    script.append("plot " + ", ".join(plots))
    pathlib.Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    proc = subprocess.run([gnuplot], input="\n".join(script) + "\n" + data, text=True,
                          capture_output=True)
    if proc.returncode != 0:
        sys.exit(f"plot_trajectory.py: gnuplot failed:\n{proc.stderr}")
    print(f"plot: {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
