"""Values of the Python module against the C++ kernels (bitwise: the same header built with
the same compiler and flags, in a separate program) and against the reference interpreter,
on every golden and example spec and on random formulas; batch against single."""

import numpy as np
import pytest

import tltl
from conftest import GOLDEN, ROOT, close, same_bits, trajectories
from oracle import Oracle
from random_specs import random_spec

BETA = 7.5


def check_spec(spec, interp, oracle, seed):
    rng = np.random.default_rng(seed)
    cases = [(9, 1, False, False), (9, 2, False, False), (11, 17, True, False),
             (9, int(rng.integers(3, 41)), False, False), (9, 25, False, True)]
    for count, n, grid, nan in cases:
        states = trajectories(rng, spec, count, n, grid=grid, nan=nan)
        for name in spec.formulas:
            f = spec[name]
            want = oracle.run(name, states, BETA)
            where = f"{spec.file}: {name} = {f.text}, n = {n}"
            single = np.array([f(states[j]) for j in range(count)])
            batch = f(states)
            assert same_bits(single, want["value"]), where
            assert same_bits(batch, want["batch"]), where
            assert close(batch, single), where  # batch = single
            assert close(single, interp[name](states)), where  # the interpreter
            g = [f.grad(states[j]) for j in range(count)]
            assert same_bits([v for v, _ in g], want["grad_value"]), where
            assert same_bits(np.stack([x for _, x in g]), want["grad"]), where
            gv, gb = f.grad(states)  # batch form of grad
            assert same_bits(gv, want["grad_value"]) and same_bits(gb, want["grad"]), where
            assert same_bits(f.smooth(states, BETA), want["smooth"]), where
            assert same_bits([f.smooth(states[j], beta=BETA) for j in range(count)],
                             want["smooth"]), where
            sv, sg = f.smooth_grad(states, BETA)
            assert same_bits(sv, want["smooth_grad_value"]), where
            assert same_bits(sg, want["smooth_grad"]), where


@pytest.mark.parametrize("path", GOLDEN)
def test_golden_spec(path, cache_dir, tmp_path):
    oracle = Oracle(ROOT / path, str(tmp_path), cache_dir=cache_dir)
    spec = tltl.compile(ROOT / path, cache_dir=cache_dir)
    assert spec.compiled and len(spec.formulas) >= 1
    check_spec(spec, tltl.interpret(ROOT / path), oracle, seed=len(path))


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_random_formulas(seed, cache_dir, tmp_path):
    text = random_spec(seed, 16)
    name = f"random{seed}"
    oracle = Oracle(text, str(tmp_path), name=name, cache_dir=cache_dir)
    spec = tltl.compile(text, name=name, cache_dir=cache_dir)
    assert spec.formulas == tuple(f"f{i}" for i in range(16))
    check_spec(spec, tltl.interpret(text, name=name), oracle, seed=seed)


def test_task1_long_trajectory(cache_dir, root):
    spec = tltl.compile(root / "examples/arm2d/task1.tltl", cache_dir=cache_dir)
    rng = np.random.default_rng(5)
    states = trajectories(rng, spec, 20, 200)
    values = spec.phi1(states)
    assert values.shape == (20,) and np.all(np.isfinite(values))
    assert close(values, tltl.interpret(root / "examples/arm2d/task1.tltl").phi1(states))


def test_spec_attributes(cache_dir, root):
    spec = tltl.compile(root / "examples/arm2d/task1.tltl", cache_dir=cache_dir)
    assert spec.name == "task1" and spec.state_dim == 8 and spec.formulas == ("phi1",)
    assert [(f.name, f.offset, f.size, f.lo, f.hi) for f in spec.fields] == [
        ("q", 0, 3, -3.1416, 3.1416), ("dq", 3, 3, -2.0, 2.0), ("ee", 6, 2, -1.5, 1.5)]
    assert [a.text for a in spec.atoms] == [
        "dist(ee, goal) < goal_r", "dist(ee, o1) > r1", "dist(ee, o2) > r2"]
    assert all(a.scale_kind == "normalized" and a.scale > 0 for a in spec.atoms)
    assert list(spec.constants) == ["goal", "goal_r", "o1", "r1", "o2", "r2"]
    assert spec.constants["goal"].tolist() == [0.6, 0.6] and spec.constants["r1"] == 0.2
    assert spec.slice("ee") == slice(6, 8)
    assert spec["phi1"] is spec.phi1 and spec.phi1.text == "F G at_goal && G clear"
    assert spec.layout == "task1 (q[3], dq[3], ee[2])"


def test_boolean_field(cache_dir):
    text = ("state z, closed : bool\noption rho_max = 2\n"
            "formula carry = G (z > 0.5 -> closed)\nformula open_once = F !closed\n")
    spec = tltl.compile(text, name="booleans", cache_dir=cache_dir)
    assert [(f.name, f.boolean) for f in spec.fields] == [("z", False), ("closed", True)]
    assert [(a.text, a.scale_kind) for a in spec.atoms if a.text == "closed"] == [
        ("closed", "boolean")]
    s = np.array([[0.2, 0.0], [0.7, 1.0], [0.9, 1.0]])
    # G min over max(0.5 - z, closed): 0.3 at step 0 (low), 2 where high and closed.
    assert close(spec.carry(s), 0.3) and spec.open_once(s) == 2.0
    s[2, 1] = 0.0  # high and open at the last step: max(-0.4, -2)
    assert close(spec.carry(s), -0.4)
    value, grad = spec.carry.grad(s)
    assert close(value, -0.4) and grad[2, 0] == -1.0
    assert not np.any(grad[:, 1])  # no gradient through a Boolean field
    s[:, 1] = 1.0  # never open: the flag decides the value, -rho_max
    value, grad = spec.open_once.grad(s)
    assert value == -2.0 and not np.any(grad)
    assert spec.carry(s) == tltl.interpret(text, name="booleans").carry(s)


def test_input_conversion(cache_dir, root):
    spec = tltl.compile(root / "examples/arm2d/task1.tltl", cache_dir=cache_dir)
    rng = np.random.default_rng(9)
    s = trajectories(rng, spec, 1, 30)[0]
    want = spec.phi1(s)
    assert spec.phi1(s.tolist()) == want  # lists
    assert spec.phi1(s.astype(np.float32)) == spec.phi1(s.astype(np.float32).astype(np.float64))
    assert spec.phi1(np.asfortranarray(s)) == want  # any layout
    big = np.zeros((30, 16))
    big[:, ::2] = s
    assert spec.phi1(big[:, ::2]) == want  # strided views
    assert spec.phi1(np.round(s * 100).astype(np.int64)) == spec.phi1(np.round(s * 100))


def test_nan_policy_and_empty(cache_dir, root):
    spec = tltl.compile(root / "examples/arm2d/task1.tltl", cache_dir=cache_dir)
    s = trajectories(np.random.default_rng(3), spec, 1, 10)[0]
    s[4, 7] = np.nan  # ee[1], read by every atom
    assert np.isnan(spec.phi1(s))
    value, grad = spec.phi1.grad(s)
    assert np.isnan(value) and np.isnan(grad).any()
    s[4, 7] = 0.0
    s[4, 0] = np.nan  # q[0]: no atom reads it
    assert not np.isnan(spec.phi1(s))
    assert np.isnan(spec.phi1(np.zeros((0, 8))))  # n == 0
    assert spec.phi1(np.zeros((0, 10, 8))).shape == (0,)
