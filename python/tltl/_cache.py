"""The kernel-library cache of tltl.compile: where it lives, the key of a spec's library, the
lock that lets one of several concurrent compiles of a spec run the compiler while the others
wait for its library, and writing files so that none ever sees a partial file."""

import contextlib
import hashlib
import os
import tempfile

try:
    import fcntl
except ImportError:  # not a POSIX system: no locks, every compile runs the compiler
    fcntl = None


def default_cache_dir():
    """``$TLTL_CACHE_DIR``, else ``$XDG_CACHE_HOME/tltl``, else ``~/.cache/tltl``."""
    explicit = os.environ.get("TLTL_CACHE_DIR")
    if explicit:
        return explicit
    xdg = os.environ.get("XDG_CACHE_HOME")
    base = xdg if xdg else os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "tltl")


def _cpu_identity():
    # -march=native compiles for this CPU: a cache shared between machines must not mix them.
    try:
        with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as f:
            lines = [l for l in f if l.startswith(("model name", "flags"))]
        return "".join(sorted(set(lines)))
    except OSError:
        return ""


def library_key(header, wrapper, version, compiler, flags, abi):
    """A hex digest of everything the library depends on: the emitted header (which holds the
    spec's text), the wrapper, the tltl version, the compiler and its flags."""
    h = hashlib.sha256()
    native = _cpu_identity() if "native" in " ".join(flags) else ""
    for part in (header, wrapper, version, compiler, "\0".join(flags), str(abi), native):
        h.update(part if isinstance(part, bytes) else part.encode("utf-8"))
        h.update(b"\0\1\0")
    return h.hexdigest()[:32]


def write_atomic(path, data):
    """Writes ``data`` (str or bytes) to ``path`` through a temporary file and a rename."""
    directory = os.path.dirname(path) or "."
    fd, tmp = tempfile.mkstemp(dir=directory, prefix=".tmp-", suffix=os.path.basename(path))
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data.encode("utf-8") if isinstance(data, str) else data)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def temp_path(directory, suffix):
    """A fresh file name in ``directory`` (created empty), for a compiler's output."""
    fd, tmp = tempfile.mkstemp(dir=directory, prefix=".tmp-", suffix=suffix)
    os.close(fd)
    return tmp


@contextlib.contextmanager
def entry_lock(directory):
    """Holds an exclusive lock on the cache entry ``directory`` (``flock`` on its ``.lock``
    file) while the body runs: of several threads or processes compiling one spec at once, one
    runs the compiler and the others wait, then load its library. The kernel releases the lock
    if its holder dies. Where the file system has no locks, nothing is held, and each compile
    runs the compiler (the atomic renames keep that safe)."""
    fd = None
    if fcntl is not None:
        try:
            fd = os.open(os.path.join(directory, ".lock"), os.O_RDWR | os.O_CREAT, 0o644)
            fcntl.flock(fd, fcntl.LOCK_EX)
        except OSError:  # read-only entry, or no locks on this file system (ENOLCK, ...)
            if fd is not None:
                os.close(fd)
            fd = None
    try:
        yield
    finally:
        if fd is not None:
            os.close(fd)  # releases the lock
