"""The kernel-library cache: a second compile is a hit without a compiler run, an edited spec
is a miss, and of several processes compiling one spec at once, one runs the compiler and all
succeed."""

import os
import subprocess
import sys
import textwrap

import numpy as np

import tltl

SPEC = "state x, y\nconst goal = [0.5, 0.5]\nformula reach = F (dist([x, y], goal) < 0.1)\n"


def libraries(cache):
    return sorted(p for p in cache.rglob("*.so"))


def test_hit_runs_no_compiler(tmp_path, monkeypatch):
    first = tltl.compile(SPEC, cache_dir=tmp_path)
    assert not first.cache_hit and len(libraries(tmp_path)) == 1
    # No compiler at all now (the compiler is part of the key: keep its name, break PATH).
    monkeypatch.setenv("PATH", str(tmp_path / "empty"))
    second = tltl.compile(SPEC, cache_dir=tmp_path)
    assert second.cache_hit and second.library == first.library
    s = np.array([[0.0, 0.0], [0.45, 0.5]])
    assert second.reach(s) == first.reach(s)


def test_default_cache_dir(tmp_path, monkeypatch):
    monkeypatch.delenv("TLTL_CACHE_DIR", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    spec = tltl.compile(SPEC)
    assert spec.library.startswith(str(tmp_path / "xdg" / "tltl") + os.sep)
    monkeypatch.setenv("TLTL_CACHE_DIR", str(tmp_path / "explicit"))
    assert tltl.compile(SPEC).library.startswith(str(tmp_path / "explicit") + os.sep)


def test_edit_invalidates(tmp_path):
    path = tmp_path / "reach.tltl"
    path.write_text(SPEC)
    cache = tmp_path / "cache"
    a = tltl.compile(path, cache_dir=cache)
    assert tltl.compile(path, cache_dir=cache).cache_hit
    path.write_text(SPEC.replace("0.1", "0.3"))
    b = tltl.compile(path, cache_dir=cache)
    assert not b.cache_hit and b.library != a.library and len(libraries(cache)) == 2
    s = np.array([[0.5, 0.7]])
    assert a.reach(s) < 0 < b.reach(s)  # each library has its own spec
    # The flags are part of the key too.
    os.environ["TLTL_CXXFLAGS"] = "-std=c++17 -O1 -fPIC -shared"
    try:
        c = tltl.compile(path, cache_dir=cache)
    finally:
        del os.environ["TLTL_CXXFLAGS"]
    assert not c.cache_hit and c.reach(s) == b.reach(s)


def test_damaged_entry_is_rebuilt(tmp_path):
    a = tltl.compile(SPEC, cache_dir=tmp_path)
    del a
    lib = libraries(tmp_path)[0]
    lib.write_bytes(b"not a library")
    b = tltl.compile(SPEC, cache_dir=tmp_path)
    assert not b.cache_hit and b.reach(np.array([[0.5, 0.5]])) > 0


def test_processes_compile_at_once(tmp_path):
    """Four processes compile the same new spec into one cache at the same moment (each waits
    for the end of its stdin, which the test closes once all are started; no sleeps): one runs
    the compiler while the others wait for its library (the entry's lock), all succeed with the
    same values, one library remains and no temporary file is left."""
    script = textwrap.dedent(f"""
        import sys, numpy as np, tltl
        sys.stdin.read()
        spec = tltl.compile({SPEC!r}, cache_dir={str(tmp_path / 'cache')!r})
        print(spec.cache_hit, repr(spec.reach(np.array([[0.0, 0.0], [0.45, 0.5]]))))
    """)
    procs = [subprocess.Popen([sys.executable, "-c", script], stdin=subprocess.PIPE,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(4)]
    for p in procs:
        p.stdin.close()  # releases them together
    outs = [(p.stdout.read(), p.stderr.read(), p.wait())[:2] for p in procs]
    assert [p.returncode for p in procs] == [0] * 4, [err for _, err in outs]
    hits = sorted(out.split()[0] for out, _ in outs)
    assert hits == ["False", "True", "True", "True"], outs  # one compiler run
    values = {out.split()[1] for out, _ in outs}
    assert len(values) == 1
    assert float(values.pop()) == tltl.interpret(SPEC).reach(np.array([[0.0, 0.0], [0.45, 0.5]]))
    cache = tmp_path / "cache"
    assert len(libraries(cache)) == 1
    assert not [p for p in cache.rglob("*") if p.name.startswith(".tmp-")]
