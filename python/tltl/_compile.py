"""Runs the C++ compiler on a spec's wrapper: the compiler and flags the build was configured
with (``TLTL_CXX`` and ``TLTL_CXXFLAGS`` override them), output renamed into the cache."""

import os
import shlex
import shutil
import subprocess

from . import _cache, _config
from ._errors import CompilerError, CompilerNotFoundError


def compiler_command():
    """The compiler (a path or a name on PATH) and its flags, as a list."""
    cxx = os.environ.get("TLTL_CXX") or _config.CXX
    flags = os.environ.get("TLTL_CXXFLAGS")
    return shlex.split(cxx), shlex.split(flags if flags is not None else _config.CXXFLAGS)


def _not_found(cxx):
    return CompilerNotFoundError(
        f"no C++ compiler to build the spec's kernels: {cxx!r} was not found (set TLTL_CXX "
        "to a C++17 compiler); tltl.interpret(...), the reference interpreter, works without "
        "one (exact values, no gradients, slow)",
        command=cxx,
    )


def build_library(source_path, output_path, cxx, flags):
    """Compiles ``source_path`` into the shared library ``output_path`` (atomically: a
    temporary file renamed over it). Raises CompilerNotFoundError or CompilerError."""
    if not cxx or shutil.which(cxx[0]) is None:
        raise _not_found(" ".join(cxx))
    directory = os.path.dirname(output_path)
    tmp = _cache.temp_path(directory, ".so")
    command = cxx + flags + ["-o", tmp, source_path]
    try:
        try:
            proc = subprocess.run(command, capture_output=True, text=True, errors="replace")
        except OSError as e:  # not executable, vanished between which() and run()
            raise CompilerNotFoundError(f"cannot run the C++ compiler {cxx[0]!r}: {e}; "
                                        "tltl.interpret(...) needs no compiler",
                                        command=command) from None
        if proc.returncode != 0:
            raise CompilerError(
                f"the C++ compiler failed (exit {proc.returncode}) on {source_path}:\n"
                f"{' '.join(shlex.quote(c) for c in command)}\n{proc.stderr}",
                command=command, stderr=proc.stderr)
        os.replace(tmp, output_path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
