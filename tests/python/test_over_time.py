"""The robustness over time from Python: f.signal, f.prefix (single and batch), the online
monitor and f.explain, on every golden and example spec and on random formulas, compiled
(bit for bit against the value kernel on every suffix and prefix) and interpreted (against
the compiled values)."""

import numpy as np
import pytest

import tltl
from conftest import GOLDEN, ROOT, close, same_bits, trajectories
from random_specs import random_spec


def check_over_time(spec, interp, seed):
    rng = np.random.default_rng(seed)
    for count, n, grid, nan in [(3, 1, False, False), (3, 2, True, False), (4, 17, True, False),
                                (3, int(rng.integers(3, 41)), False, False),
                                (3, 25, False, True)]:
        states = trajectories(rng, spec, count, n, grid=grid, nan=nan)
        for name in spec.formulas:
            f, g = spec[name], interp[name]
            where = f"{spec.file}: {name} = {f.text}, n = {n}"
            signal, prefix = f.signal(states), f.prefix(states)  # the batch forms
            assert signal.shape == (count, n) and prefix.shape == (count, n), where
            for j in range(count):
                s = states[j]
                assert same_bits(f.signal(s), signal[j]), where
                assert same_bits(f.prefix(s), prefix[j]), where
                assert same_bits(signal[j], [f(s[t:]) for t in range(n)]), where
                assert same_bits(prefix[j], [f(s[: t + 1]) for t in range(n)]), where
                assert close(g.signal(s), signal[j]) and close(g.prefix(s), prefix[j]), where
                m = f.monitor()
                assert same_bits([m.push(row) for row in s], prefix[j]), where
                assert m.count == n
                m.reset()
                assert m.count == 0 and same_bits(m.push(s[0]), prefix[j][0]), where
                x = f.explain(s)
                assert same_bits(x.value, f(s)), where
                if x.found:
                    assert 0 <= x.step < n and x.atom_text == spec.atoms[x.atom].text, where
                else:
                    assert x.atom_text == "", where
                y = g.explain(s)
                assert close(y.value, x.value), where
            im = g.monitor()
            assert not im.constant_memory
            assert close([im.push(row) for row in states[0]], prefix[0]), where


@pytest.mark.parametrize("path", GOLDEN)
def test_golden_spec(path, cache_dir):
    spec = tltl.compile(ROOT / path, cache_dir=cache_dir)
    check_over_time(spec, tltl.interpret(ROOT / path), seed=len(path))


@pytest.mark.parametrize("seed", [4, 5])
def test_random_formulas(seed, cache_dir):
    text = random_spec(seed, 16)
    name = f"random{seed}"
    spec = tltl.compile(text, name=name, cache_dir=cache_dir)
    check_over_time(spec, tltl.interpret(text, name=name), seed=seed)


def test_task1_monitor_is_constant_memory_and_explains(cache_dir):
    spec = tltl.compile(ROOT / "examples/arm2d/task1.tltl", cache_dir=cache_dir)
    m = spec.phi1.monitor()
    assert m.constant_memory and repr(m) == "<tltl.Monitor of phi1 after 0 rows (constant memory)>"
    # Far from the goal and the obstacles at every step (no ties): F G at_goal is the goal
    # atom at the last step, and it decides.
    s = np.zeros((6, 8))
    s[:, 6] = [-1.0, -0.95, -0.8, -0.7, -0.75, -0.85]
    s[:, 7] = -1.0
    x = spec.phi1.explain(s)
    assert x.found and x.atom_text == "dist(ee, goal) < goal_r" and not x.negated
    assert x.step == 5 and x.value < 0
    assert repr(x).startswith("<tltl.Explanation value=-") and "at step 5" in repr(x)


def test_empty_trajectory_gives_empty_arrays(cache_dir):
    spec = tltl.compile(ROOT / "examples/arm2d/task1.tltl", cache_dir=cache_dir)
    assert spec.phi1.signal(np.zeros((0, 8))).shape == (0,)
    assert spec.phi1.prefix(np.zeros((2, 0, 8))).shape == (2, 0)
    assert np.isnan(spec.phi1.explain(np.zeros((0, 8))).value)
