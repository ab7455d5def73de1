"""Every bad input of the Python module gets its exception and message: shapes, dtypes, spec
errors (the same diagnostics as tltlc check), a vanished spec file, a failing or missing
compiler, the kernels that do not exist yet."""

import os

import numpy as np
import pytest

import tltl
from conftest import ROOT

TASK1 = ROOT / "examples/arm2d/task1.tltl"
LAYOUT = "task1 (q[3], dq[3], ee[2])"


@pytest.fixture(scope="module")
def task1(cache_dir):
    return tltl.compile(TASK1, cache_dir=cache_dir)


@pytest.mark.parametrize("shape", [(200, 5), (3, 200, 9), (1, 7)])
def test_wrong_last_dimension(task1, shape):
    with pytest.raises(ValueError) as e:
        task1.phi1(np.zeros(shape))
    assert str(e.value) == f"expected (..., 8) states for {LAYOUT}, got {shape}"


@pytest.mark.parametrize("shape,text", [((8,), "(8,)"), ((), "()"), ((2, 3, 4, 8), "(2, 3, 4, 8)")])
def test_wrong_rank(task1, shape, text):
    for call in (task1.phi1, task1.phi1.grad, lambda s: task1.phi1.smooth(s, 1.0)):
        with pytest.raises(ValueError) as e:
            call(np.zeros(shape))
        assert str(e.value) == (f"expected (n, 8) or (count, n, 8) states for {LAYOUT}, "
                                f"got {text}")


def test_not_numbers(task1):
    with pytest.raises(ValueError) as e:
        task1.phi1(np.full((4, 8), "a"))
    assert str(e.value) == f"states for {LAYOUT} must be real numbers, got dtype <U1"
    with pytest.raises(ValueError) as e:
        task1.phi1(np.zeros((4, 8), dtype=complex))
    assert str(e.value) == f"states for {LAYOUT} must be real numbers, got dtype complex128"
    with pytest.raises(ValueError) as e:
        task1.phi1([[0.0] * 8, [0.0] * 7])  # ragged
    assert str(e.value) == f"states for {LAYOUT} must be an array of numbers, got <class 'list'>"
    with pytest.raises(ValueError) as e:
        task1.phi1(None)
    assert str(e.value) == f"states for {LAYOUT} must be real numbers, got dtype object"


@pytest.mark.parametrize("beta,text", [(0.0, "0"), (-1.5, "-1.5"), (float("inf"), "inf"),
                                       (float("nan"), "nan")])
def test_bad_beta(task1, beta, text):
    with pytest.raises(ValueError) as e:
        task1.phi1.smooth(np.zeros((5, 8)), beta)
    assert str(e.value) == f"beta must be finite and positive, got {text}"
    with pytest.raises(ValueError):
        task1.phi1.smooth_grad(np.zeros((5, 8)), beta=beta)


def test_over_time_shapes_are_checked(task1):
    f = task1.phi1
    with pytest.raises(ValueError) as e:
        f.signal(np.zeros((5, 7)))
    assert str(e.value) == ("expected (..., 8) states for task1 (q[3], dq[3], ee[2]), "
                            "got (5, 7)")
    with pytest.raises(ValueError) as e:
        f.explain(np.zeros((2, 5, 8)))
    assert str(e.value) == ("explain takes one trajectory, (n, 8) states for task1 (q[3], dq[3], "
                            "ee[2]); call it per trajectory")
    m = f.monitor()
    for row in (np.zeros(7), np.zeros((1, 8)), [[0.0] * 8]):
        with pytest.raises(ValueError) as e:
            m.push(row)
        assert str(e.value).startswith("expected a (8,) state row for task1 (q[3], dq[3], ee[2])")
    with pytest.raises(ValueError) as e:
        m.push(["a"] * 8)
    assert "must be real numbers" in str(e.value)
    assert m.count == 0  # a refused row is not pushed


def test_interpreter_has_values_only():
    spec = tltl.interpret(TASK1)
    assert not spec.compiled and spec.library is None
    with pytest.raises(NotImplementedError) as e:
        spec.phi1.grad(np.zeros((3, 8)))
    assert str(e.value) == ("grad of phi1: the reference interpreter computes values only; "
                            "use tltl.compile(...) for the grad kernel")


def test_unknown_formula(task1):
    with pytest.raises(KeyError) as e:
        task1["phi2"]
    assert e.value.args[0] == "spec task1 has no formula 'phi2' (its formulas: phi1)"


DIAGNOSTICS = sorted((ROOT / "tests/diagnostics").glob("*.tltl"))


@pytest.mark.parametrize("path", DIAGNOSTICS, ids=lambda p: p.stem)
def test_same_diagnostics_as_tltlc(path, monkeypatch, cache_dir):
    """tltlc check's exact stderr (tests/diagnostics/NAME.stderr), run from the root."""
    monkeypatch.chdir(ROOT)
    want = (ROOT / "tests/diagnostics" / (path.stem + ".stderr")).read_bytes().decode(
        "utf-8", "replace")
    relative = f"tests/diagnostics/{path.name}"
    if " error" not in want:  # warnings only: the spec compiles
        spec = tltl.interpret(relative)
        assert spec.warnings and all(d.severity in ("warning", "note") for d in spec.warnings)
        return
    with pytest.raises(tltl.SpecError) as e:
        tltl.interpret(relative)
    assert e.value.rendered == want
    with pytest.raises(tltl.SpecError):
        tltl.compile(relative, cache_dir=cache_dir)  # the front end fails before any compiler


def test_spec_error_lists_every_error():
    text = "spec t\nstate x\nformula f = x < y && z\n"
    with pytest.raises(tltl.SpecError) as e:
        tltl.compile(text)
    assert str(e.value) == ("<string>:3:17: error: unknown name `y`\n"
                            "    formula f = x < y && z\n"
                            "                    ^\n"
                            "<string>:3:22: error: unknown name `z`\n"
                            "    formula f = x < y && z\n"
                            "                         ^\n"
                            "2 errors generated.")
    assert [(d.file, d.line, d.column, d.severity, d.message) for d in e.value.diagnostics] == [
        ("<string>", 3, 17, "error", "unknown name `y`"),
        ("<string>", 3, 22, "error", "unknown name `z`")]
    assert isinstance(e.value, ValueError)


def test_spec_file_vanished(tmp_path, cache_dir):
    path = tmp_path / "gone.tltl"
    path.write_text("state x\nformula f = x < 1\n")
    assert tltl.compile(path, cache_dir=cache_dir).f(np.zeros((2, 1))) == 1.0
    path.unlink()
    with pytest.raises(FileNotFoundError) as e:
        tltl.compile(path, cache_dir=cache_dir)
    assert str(e.value) == f"[Errno 2] spec file not found: {path}: '{path}'"
    with pytest.raises(FileNotFoundError):
        tltl.interpret(str(path))
    with pytest.raises(TypeError) as e:
        tltl.compile(42)
    assert str(e.value) == "expected a spec path or text, got int"


def test_compiler_failure_has_its_stderr(monkeypatch, tmp_path):
    monkeypatch.setenv("TLTL_CXXFLAGS", "-std=c++17 -fPIC -shared -fno-such-flag-for-tltl")
    with pytest.raises(tltl.CompilerError) as e:
        tltl.compile("state x\nformula f = x < 1\n", cache_dir=tmp_path)
    assert "-fno-such-flag-for-tltl" in e.value.stderr
    assert e.value.stderr in str(e.value) and "the C++ compiler failed (exit 1)" in str(e.value)
    assert e.value.command[-1].endswith("spec_wrapper.cc")
    assert not [p for p in tmp_path.rglob("*") if p.name.startswith(".tmp-")]  # no leftovers
    assert not list(tmp_path.rglob("*.so"))


def test_no_compiler_names_the_interpreter(monkeypatch, tmp_path):
    monkeypatch.setenv("TLTL_CXX", "/nonexistent/bin/c++")
    with pytest.raises(tltl.CompilerNotFoundError) as e:
        tltl.compile(TASK1, cache_dir=tmp_path)
    assert str(e.value) == (
        "no C++ compiler to build the spec's kernels: '/nonexistent/bin/c++' was not found "
        "(set TLTL_CXX to a C++17 compiler); tltl.interpret(...), the reference interpreter, "
        "works without one (exact values, no gradients, slow)")
    assert isinstance(e.value, tltl.CompilerError)
    assert np.isfinite(tltl.interpret(TASK1).phi1(np.zeros((3, 8))))  # the fallback works
