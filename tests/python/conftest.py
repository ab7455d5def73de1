"""Shared fixtures of the Python module's tests: the source root, a kernel cache for the
session, trajectories, and comparisons (bitwise, or within 1e-12 relative for the
interpreter)."""

import os
import pathlib

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]

# Every golden and example spec, relative to ROOT.
GOLDEN = sorted(str(p.relative_to(ROOT)) for p in
                list((ROOT / "tests/golden").glob("*.tltl")) + list((ROOT / "examples").rglob("*.tltl")))


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def cache_dir(tmp_path_factory):
    """A kernel cache shared by the session's tests (TLTL_TEST_CACHE keeps it across runs)."""
    keep = os.environ.get("TLTL_TEST_CACHE")
    if keep:
        os.makedirs(keep, exist_ok=True)
        return keep
    return str(tmp_path_factory.mktemp("cache"))


def trajectories(rng, spec, count, n, grid=False, nan=False):
    """(count, n, state_dim) states inside the fields' bounds (or [-1.5, 1.5]), on a coarse
    grid (ties) when `grid`, with a few NaN components when `nan`."""
    lo = np.full(spec.state_dim, -1.5)
    hi = np.full(spec.state_dim, 1.5)
    for f in spec.fields:
        if f.lo is not None:
            lo[f.offset:f.offset + f.size] = f.lo
            hi[f.offset:f.offset + f.size] = f.hi
    s = rng.uniform(lo, hi, size=(count, n, spec.state_dim))
    if grid:
        s = np.round(s * 4) / 4
    if nan:
        k = max(1, s.size // 50)
        s.reshape(-1)[rng.choice(s.size, size=k, replace=False)] = np.nan
    return s


def same_bits(a, b):
    """Equal bit patterns, NaN matching any NaN."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    if a.shape != b.shape:
        return False
    both_nan = np.isnan(a) & np.isnan(b)
    return bool(np.all(both_nan | (a.view(np.uint64) == b.view(np.uint64))))


def close(a, b, rel=1e-12):
    """Exact, or within `rel` relative (NaN with NaN, infinities exact)."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    both_nan = np.isnan(a) & np.isnan(b)
    with np.errstate(invalid="ignore"):
        ok = (a == b) | (np.abs(a - b) <= rel * np.maximum(np.abs(a), np.abs(b)))
    return bool(np.all(both_nan | ok))
